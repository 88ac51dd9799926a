// SPDX-License-Identifier: MIT
// fuzzyc: check, evaluate and transform fuzzy rule files.
#include "bench_command.hpp"
#include "check_command.hpp"
#include "compile_command.hpp"
#include "convert_command.hpp"
#include "eval_command.hpp"
#include "explain_command.hpp"
#include "fmt_command.hpp"
#include "plot_command.hpp"

#include <fuzzy/version.hpp>

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"fuzzyc — fuzzy rule files: check, eval, fmt, convert, plot, explain, bench"};
    app.set_version_flag("--version", std::string(fuzzy::version_string));
    app.require_subcommand(1);
    int exit_code = fuzzyc::exit_ok;
    fuzzyc::setup_check_command(app, exit_code);
    fuzzyc::setup_eval_command(app, exit_code);
    fuzzyc::setup_fmt_command(app, exit_code);
    fuzzyc::setup_convert_command(app, exit_code);
    fuzzyc::setup_explain_command(app, exit_code);
    fuzzyc::setup_plot_command(app, exit_code);
    fuzzyc::setup_surface_command(app, exit_code);
    fuzzyc::setup_bench_command(app, exit_code);
    fuzzyc::setup_compile_command(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? fuzzyc::exit_ok : fuzzyc::exit_usage;
    } catch (const std::exception& e) {
        std::cerr << "fuzzyc: internal error: " << e.what() << '\n';
        return 4;
    }
    return exit_code;
}
