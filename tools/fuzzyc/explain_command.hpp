// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

namespace fuzzyc {

struct ExplainOptions {
    std::string file;
    std::vector<std::string> sets;
    InputOptions input;
    std::string format = "text";
    int samples = 41; ///< points of the aggregated set shown per output
};

void setup_explain_command(CLI::App& app, int& exit_code);
int run_explain(const ExplainOptions& options);

/// Parses NAME=VALUE assignments against the engine's inputs; prints an error and returns
/// nullopt on a bad one or a missing input (when `require_all`).
std::optional<std::vector<double>> parse_assignments(const fuzzy::CompiledEngine& engine,
                                                     const std::vector<std::string>& sets, bool require_all,
                                                     std::vector<bool>* given = nullptr);

} // namespace fuzzyc
