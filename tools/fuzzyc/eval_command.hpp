// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

namespace fuzzyc {

struct EvalOptions {
    std::string file;
    std::string data;                ///< a table file, or "-" for stdin
    std::vector<std::string> sets;   ///< NAME=VALUE
    InputOptions input;
    std::string format = "table";
    /// Keep running: reload FILE when it changes (fuzzy::ReloadingEngine) and evaluate rows read
    /// from stdin as they come, or re-evaluate the --set values / the --data file after every reload.
    bool watch = false;
};

void setup_eval_command(CLI::App& app, int& exit_code);
int run_eval(const EvalOptions& options);

/// A table of numbers with named columns (fuzzylite .fld files, CSV, blank- or tab-separated).
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

/// Reads a table; on a malformed file prints a located error and returns nullopt.
/// `io_error` is set when the file cannot be read.
std::optional<Table> read_table(const std::string& path, bool& io_error);

} // namespace fuzzyc
