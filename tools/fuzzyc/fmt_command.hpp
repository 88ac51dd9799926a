// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

#include <string>
#include <vector>

namespace fuzzyc {

struct FmtOptions {
    std::vector<std::string> files;
    bool check = false; ///< print a diff and exit 1 when a file is not formatted
    bool write = false; ///< rewrite the files in place
    std::string from;   ///< fcl, json, fll or fis; empty: by each file's extension
};

void setup_fmt_command(CLI::App& app, int& exit_code);
int run_fmt(const FmtOptions& options);

/// A unified diff (`--- a` / `+++ b` / `@@` hunks, 3 lines of context) between two texts, from a
/// longest-common-subsequence over lines; empty when they are equal.
std::string unified_diff(const std::string& before, const std::string& after, const std::string& old_name,
                         const std::string& new_name);

} // namespace fuzzyc
