// The case file (TOML) through parse_case, its checks across keys included.
#include "drpack/io/case_config.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    drpack::parse_case(text, "fuzz.toml", std::filesystem::temp_directory_path().string());
  } catch (const drpack::Error&) {
  }
  return 0;
}
