// The specimen reader of format yade (io/exports.hpp).
#include "drpack/io/exports.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return drpack::fuzz::run_reader("yade", data, size, [](const std::string& path) {
    drpack::read_specimen(path, drpack::ExportFormat::yade);
  });
}
