#pragma once
// Every output is written to a temporary file beside its target and renamed over it when
// complete, so an interrupted or failed run never leaves a partial or clobbered file.
#include <functional>
#include <ostream>
#include <string>

namespace drpack {

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      bool binary = false);

}  // namespace drpack
