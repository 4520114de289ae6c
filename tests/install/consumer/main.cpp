// Reads a case file with the installed library and prints what the CLI would measure it by:
//   consumer CASE.toml   ->   "<case name>: <n> grading points, commit <hash>"
#include <cstdio>

#include "drpack/core/error.hpp"
#include "drpack/core/version.hpp"
#include "drpack/io/case_config.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    const drpack::CaseConfig c = drpack::read_case_file(argv[1]);
    std::printf("%s: %zu grading points, commit %s\n", c.name.c_str(), c.grading_points.size(),
                drpack::build_commit());
  } catch (const drpack::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
