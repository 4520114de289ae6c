#pragma once
#include <CLI/CLI.hpp>

namespace drpack::cli {

void register_commands(CLI::App& app);
void dispatch(const CLI::App& app);

}  // namespace drpack::cli
