// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

namespace fuzzyc {

struct CheckOptions {
    std::vector<std::string> files;
    InputOptions input;
    WarningOptions warnings;
    std::string format = "text";
};

void setup_check_command(CLI::App& app, int& exit_code);
int run_check(const CheckOptions& options);

} // namespace fuzzyc
