# Writes OUTPUT, a C++ source defining drpack::build_commit(): the commit the build was made from
# (git's short hash, "-dirty" when tracked files differ from it), read from SOURCE_DIR's .git
# without git where git is not installed, "unknown" outside a clone (a source archive). Run at
# every build; OUTPUT is rewritten only when the commit changes, so nothing else recompiles.
set(commit "unknown")
find_program(GIT git)
if(GIT AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
  if(NOT failed)
    set(commit "${head}")
    execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(changes)
      string(APPEND commit "-dirty")
    endif()
  endif()
elseif(EXISTS "${SOURCE_DIR}/.git/HEAD")
  # No git (a minimal machine): HEAD names a ref, whose hash is a loose file or in packed-refs.
  file(STRINGS "${SOURCE_DIR}/.git/HEAD" head LIMIT_COUNT 1)
  if(head MATCHES "^ref: (.+)$")
    set(ref "${CMAKE_MATCH_1}")
    if(EXISTS "${SOURCE_DIR}/.git/${ref}")
      file(STRINGS "${SOURCE_DIR}/.git/${ref}" head LIMIT_COUNT 1)
    elseif(EXISTS "${SOURCE_DIR}/.git/packed-refs")
      file(STRINGS "${SOURCE_DIR}/.git/packed-refs" head REGEX " ${ref}$" LIMIT_COUNT 1)
    endif()
  endif()
  if(head MATCHES "^([0-9a-f]+)")
    string(SUBSTRING "${CMAKE_MATCH_1}" 0 12 commit)
  endif()
endif()
file(WRITE "${OUTPUT}.new"
     "// Written by cmake/WriteCommit.cmake at build time.\n"
     "#include \"drpack/core/version.hpp\"\n"
     "const char* drpack::build_commit() { return \"${commit}\"; }\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${OUTPUT}.new" "${OUTPUT}")
file(REMOVE "${OUTPUT}.new")
