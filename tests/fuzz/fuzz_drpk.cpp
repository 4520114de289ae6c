// drpack's state file. It ends with an FNV-1a 64 of all bytes before it (io/checkpoint.cpp), which
// nearly every mutation breaks: an input whose checksum's first byte is odd is resealed first (the
// flag is overwritten by the seal), so that the parser behind the checksum is reached too.
#include <cstring>
#include <vector>

#include "drpack/io/checkpoint.hpp"
#include "fuzz_target.hpp"

namespace {
std::vector<std::uint8_t> resealed(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> s(data, data + size);
  std::uint64_t h = 14695981039346656037ULL;
  for (std::size_t i = 0; i + 8 < s.size(); ++i) h = (h ^ s[i]) * 1099511628211ULL;
  std::memcpy(s.data() + s.size() - 8, &h, 8);
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto read = [](const std::string& path) { drpack::read_checkpoint(path); };
  if (size >= 16 && (data[size - 8] & 1)) {
    const auto s = resealed(data, size);
    return drpack::fuzz::run_reader("drpk", s.data(), s.size(), read);
  }
  return drpack::fuzz::run_reader("drpk", data, size, read);
}
