// SPDX-License-Identifier: MIT
#include "check_command.hpp"

#include <fuzzy/diagnostic_render.hpp>

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace fuzzyc {

void setup_check_command(CLI::App& app, int& exit_code) {
    const auto [command, options] =
        add_command<CheckOptions>(app, exit_code, "check", run_check, "parse and check rule files; report errors and lint warnings");
    command->footer("Example:\n  fuzzyc check rules/tipper.fcl -Wno-unused-term --werror\n\n"
                    "Exit status: 0 no errors (warnings allowed), 1 errors (or warnings with --werror),\n"
                    "2 usage error, 3 a file could not be read.");
    command->add_option("FILE", options->files, "rule files")->required();
    add_input_options(*command, options->input);
    add_warning_options(*command, options->warnings);
    command->add_option("--format", options->format, "text (GCC style, to stderr) or json (to stdout)")
        ->check(CLI::IsMember({"text", "json"}));
}

int run_check(const CheckOptions& options) {
    fuzzy::SourceManager sources;
    std::vector<fuzzy::Diagnostic> all;
    bool io_error = false;
    for (const auto& path : options.files) {
        fuzzy::DiagnosticBag bag;
        (void)fuzzy::io::load_any(path, sources, bag, input_format(options.input), to_load_options(options.input));
        io_error = io_error || has_io_error(bag.diagnostics());
        all.insert(all.end(), bag.diagnostics().begin(), bag.diagnostics().end());
    }
    if (!apply_warning_options(options.warnings, all)) return exit_usage;
    std::size_t errors = 0, warnings = 0;
    for (const auto& d : all) {
        if (d.severity == fuzzy::Severity::error) ++errors;
        if (d.severity == fuzzy::Severity::warning) ++warnings;
    }
    if (options.format == "json") {
        std::cout << fuzzy::render_json(all, sources) << '\n';
    } else {
        print_diagnostics(all, sources);
        if (errors + warnings > 0)
            std::cerr << fmt::format("{} error{}, {} warning{}\n", errors, errors == 1 ? "" : "s", warnings,
                                     warnings == 1 ? "" : "s");
    }
    if (io_error) return exit_io;
    return errors > 0 ? exit_findings : exit_ok;
}

} // namespace fuzzyc
