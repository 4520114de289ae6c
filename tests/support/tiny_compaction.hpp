#pragma once
// A tiny case of tests/regression/data compacted at mu_c = 0.3 on one thread through the CLI, into
// a folder of the temp directory. The mould and the periodic cell's regression tests run it fresh;
// the peer-deck tests run the same command into the same folder, so the stage cache reuses what
// those tests left instead of computing it again.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace drpack::test {

struct TinyCompaction {
  std::string out;  // the run's folder; its log is out + ".log"
  int status = 0;   // the command's exit status
  std::string state() const { return out + "/compact/mu_0.300000/state.drpk"; }
  std::string result(const std::string& stage) const { return out + "/" + stage + "/result.json"; }
};

// `launcher`: a command the CLI runs under, such as "mpirun -np 2", or none.
inline TinyCompaction compact_tiny_case(const std::string& name, const std::string& folder, bool fresh,
                                        const std::string& launcher = "") {
  TinyCompaction c{(std::filesystem::temp_directory_path() / folder).string()};
  if (fresh) std::filesystem::remove_all(c.out);
  const std::string cmd = launcher + (launcher.empty() ? "" : " ") + std::string(DRPACK_BINARY) +
                          " compact " DRPACK_SOURCE_DIR "/tests/regression/data/" + name +
                          ".toml --mu 0.3 --threads 1 -o " + c.out + " >> " + c.out + ".log 2>&1";
  c.status = std::system(cmd.c_str());
  return c;
}

}  // namespace drpack::test
