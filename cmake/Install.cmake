# `cmake --install build --prefix P`: the CLI in bin/, the library with its headers and a CMake
# package (find_package(drpack) gives drpack::drpack), the Python module where a Python whose
# prefix is P finds it (a virtual environment's site-packages; another layout, such as Debian's
# /usr/local/lib/python3/dist-packages, with -DDRPACK_PYTHON_INSTALL_DIR), and the examples with
# the gradings they read under share/drpack.
include(CMakePackageConfigHelpers)
set(DRPACK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/drpack)

install(TARGETS drpack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS drpack_lib EXPORT drpackTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/drpack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT drpackTargets NAMESPACE drpack:: DESTINATION ${DRPACK_CMAKE_DIR})
configure_package_config_file(cmake/drpackConfig.cmake.in ${PROJECT_BINARY_DIR}/drpackConfig.cmake
  INSTALL_DESTINATION ${DRPACK_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/drpackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/drpackConfig.cmake ${PROJECT_BINARY_DIR}/drpackConfigVersion.cmake
              cmake/FindLAMMPSLibrary.cmake
        DESTINATION ${DRPACK_CMAKE_DIR})

if(DRPACK_PYTHON)
  set(DRPACK_PYTHON_INSTALL_DIR
      "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
      CACHE STRING "Where under the prefix the Python module goes")
  install(TARGETS drpack_python LIBRARY DESTINATION ${DRPACK_PYTHON_INSTALL_DIR})
endif()

install(DIRECTORY examples DESTINATION ${CMAKE_INSTALL_DATADIR}/drpack)
install(DIRECTORY data DESTINATION ${CMAKE_INSTALL_DATADIR}/drpack)
