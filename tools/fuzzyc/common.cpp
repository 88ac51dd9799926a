// SPDX-License-Identifier: MIT
#include "common.hpp"

#include <fuzzy/diagnostic_render.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fuzzyc {

void add_input_options(CLI::App& command, InputOptions& options) {
    command.add_option("--dialect", options.dialect,
                       "whose meaning applies where FCL dialects disagree (precedence, defaults, NSUM)")
        ->check(CLI::IsMember({"iec", "jfuzzylogic", "fuzzylite"}))
        ->capture_default_str();
    command.add_option("--resolution", options.resolution,
                       "sample integral defuzzifiers at N midpoints like fuzzylite (0 = exact)");
    command.add_option("--block", options.block, "the FUNCTION_BLOCK to use when the file has several");
    command.add_option("--from", options.from, "format of the rule file, overriding its extension (.fcl .json .fll .fis)")
        ->check(CLI::IsMember({"fcl", "json", "fll", "fis"}));
}

fuzzy::io::Format input_format(const InputOptions& options) {
    return options.from.empty() ? fuzzy::io::Format::by_extension
                                : fuzzy::io::parse_format(options.from).value_or(fuzzy::io::Format::fcl);
}

fuzzy::LoadOptions to_load_options(const InputOptions& options) {
    fuzzy::LoadOptions load;
    load.dialect = options.dialect == "jfuzzylogic" ? fuzzy::model::Dialect::jfuzzylogic
                   : options.dialect == "fuzzylite" ? fuzzy::model::Dialect::fuzzylite
                                                    : fuzzy::model::Dialect::iec;
    load.resolution = options.resolution;
    load.block = options.block;
    return load;
}

void add_warning_options(CLI::App& command, WarningOptions& options) {
    command.add_option("-W", options.flags, "-Wno-NAME silences warning NAME; -Werror makes warnings errors")
        ->type_name("FLAG")
        ->allow_extra_args(false);
    command.add_flag("--werror", options.werror, "treat warnings as errors");
}

bool apply_warning_options(const WarningOptions& options, std::vector<fuzzy::Diagnostic>& diagnostics) {
    bool werror = options.werror;
    std::vector<fuzzy::DiagId> disabled;
    for (const auto& flag : options.flags) {
        if (flag == "error") {
            werror = true;
            continue;
        }
        std::string_view name = flag;
        if (name.substr(0, 3) == "no-") name.remove_prefix(3);
        const auto id = fuzzy::diag_from_name(name);
        if (!id) {
            std::cerr << fmt::format("fuzzyc: error: unknown warning '-W{}'\n", flag);
            return false;
        }
        if (flag.rfind("no-", 0) == 0) disabled.push_back(*id);
    }
    std::erase_if(diagnostics, [&](const fuzzy::Diagnostic& d) {
        return d.severity == fuzzy::Severity::warning &&
               std::find(disabled.begin(), disabled.end(), d.id) != disabled.end();
    });
    if (werror) {
        for (auto& d : diagnostics)
            if (d.severity == fuzzy::Severity::warning) d.severity = fuzzy::Severity::error;
    }
    return true;
}

void print_diagnostics(const std::vector<fuzzy::Diagnostic>& diagnostics, const fuzzy::SourceManager& sources) {
    fuzzy::render_text(std::cerr, diagnostics, sources);
}

bool has_io_error(const std::vector<fuzzy::Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const fuzzy::Diagnostic& d) { return d.id == fuzzy::DiagId::file_unreadable; });
}

std::optional<fuzzy::CompiledEngine> load_engine(const std::string& path, const InputOptions& options,
                                                 fuzzy::SourceManager& sources, int& exit_code, bool quiet_warnings) {
    fuzzy::DiagnosticBag bag;
    auto load_options = to_load_options(options);
    load_options.lint = !quiet_warnings;
    std::optional<fuzzy::CompiledEngine> engine;
    if (auto library = fuzzy::io::load_any(path, sources, bag, input_format(options), load_options)) {
        const fuzzy::model::Engine* chosen = options.block.empty() ? (library->engines.empty() ? nullptr : &library->engines.front())
                                                                   : library->find(options.block);
        if (chosen == nullptr)
            bag.report(fuzzy::make_diagnostic(fuzzy::DiagId::unknown_variable, {},
                                              options.block.empty() ? fmt::format("'{}' has no function block", path)
                                                                    : fmt::format("'{}' has no function block named '{}'", path, options.block)));
        else
            engine = fuzzy::compile(*chosen, fuzzy::CompileOptions{options.resolution});
    }
    std::vector<fuzzy::Diagnostic> shown;
    for (const auto& d : bag.diagnostics())
        if (!quiet_warnings || d.severity == fuzzy::Severity::error) shown.push_back(d);
    print_diagnostics(shown, sources);
    if (!engine) exit_code = has_io_error(bag.diagnostics()) ? exit_io : exit_findings;
    return engine;
}

std::string format_number(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    return fmt::format("{:.12g}", value);
}

std::string format_value(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    std::string shortest = fmt::format("{}", value);
    // Significant digits of the shortest form: the mantissa's digits without its leading zeros.
    std::size_t digits = 0;
    bool leading = true;
    for (char c : shortest) {
        if (c == 'e' || c == 'E') break;
        if (c < '0' || c > '9') continue;
        if (leading && c == '0') continue;
        leading = false;
        ++digits;
    }
    // With 9 digits or fewer the value rounds to the same digits at 9, so padding loses nothing.
    if (digits <= 9) return fmt::format("{:#.9g}", value);
    return shortest;
}

} // namespace fuzzyc
