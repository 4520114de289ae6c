#pragma once
// A scratch folder per test program and process, so that parallel CTest runs never share files.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace drpack::test {

inline std::string scratch_path(const std::string& tag, const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("drpack-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace drpack::test
