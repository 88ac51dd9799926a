// SPDX-License-Identifier: MIT
#pragma once

#include "common.hpp"

namespace fuzzyc {

struct PlotOptions {
    std::string file;
    std::string variable;           ///< empty: every variable, one panel each
    std::vector<std::string> sets;
    InputOptions input;
    std::string out;
    int samples = 600;
};

struct SurfaceOptions {
    std::string file;
    std::string x, y, z;
    std::vector<std::string> sets;  ///< values of the other inputs
    InputOptions input;
    int grid = 60;
    std::string format = "svg";
    std::string out;
};

void setup_plot_command(CLI::App& app, int& exit_code);
void setup_surface_command(CLI::App& app, int& exit_code);
int run_plot(const PlotOptions& options);
int run_surface(const SurfaceOptions& options);

/// Writes text to a file, or to stdout when path is "-" or empty; false (and a message) on failure.
bool write_output(const std::string& path, const std::string& text);

} // namespace fuzzyc
