#pragma once
// The libFuzzer targets of the readers of user files (one per reader, tests/fuzz/*.cpp). A reader
// may refuse an input only with drpack::Error, the named error the CLI prints; any other
// exception escapes to libFuzzer as a crash, and so do a sanitizer's report, a hang beyond
// -timeout and memory beyond -rss_limit_mb. Built with clang by scripts/dev/fuzz.sh.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "drpack/core/error.hpp"

namespace drpack::fuzz {

// The reader's input as a file (the readers take paths), one per process.
inline std::string input_file(const char* kind) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("drpack-fuzz-" + std::to_string(::getpid()) + "." + kind))
          .string();
  return path;
}

inline std::string write_input(const char* kind, const std::uint8_t* data, std::size_t size) {
  const std::string path = input_file(kind);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Runs read(path) on the input; drpack::Error is a refusal, which is fine.
template <class Read>
int run_reader(const char* kind, const std::uint8_t* data, std::size_t size, Read read) {
  const std::string path = write_input(kind, data, size);
  try {
    read(path);
  } catch (const drpack::Error&) {
  }
  return 0;
}

}  // namespace drpack::fuzz
