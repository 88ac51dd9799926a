// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

namespace fuzzyc {

struct ConvertOptions {
    std::string file;
    std::string to;                ///< fcl, json, fll or fis
    std::string dialect = "iec";   ///< the FCL dialect written (--to fcl)
    std::string output;            ///< empty: stdout
    InputOptions input;            ///< how FILE is read (--from, --input-dialect, --block)
};

void setup_convert_command(CLI::App& app, int& exit_code);
int run_convert(const ConvertOptions& options);

} // namespace fuzzyc
