// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

namespace fuzzyc {

struct BenchOptions {
    std::string file;
    std::string data;      ///< a table of inputs; empty: random inputs in range
    double seconds = 1.0;
    InputOptions input;
    std::string format = "text";
    bool vs_fuzzylite = false;
    std::uint64_t seed = 1;
};

void setup_bench_command(CLI::App& app, int& exit_code);
int run_bench(const BenchOptions& options);

/// "AMD EPYC 7B13, 2 threads" — from /proc/cpuinfo, for benchmark reports.
[[nodiscard]] std::string machine_name();

} // namespace fuzzyc
