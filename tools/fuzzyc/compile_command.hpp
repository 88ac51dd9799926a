// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

namespace fuzzyc {

struct CompileCommandOptions {
    std::string file;
    InputOptions input;
    std::uint32_t table = 0;
    std::string format = "text";
};

void setup_compile_command(CLI::App& app, int& exit_code);
int run_compile(const CompileCommandOptions& options);

} // namespace fuzzyc
