// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic.hpp>
#include <fuzzy/io/load_any.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/source.hpp>

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fuzzyc {

/// Exit codes shared by every subcommand.
enum ExitCode : int { exit_ok = 0, exit_findings = 1, exit_usage = 2, exit_io = 3 };

/// Adds the subcommand `name`. Its options live in the returned shared Options, which CLI11 fills
/// in; when the subcommand is chosen, `run(options)` becomes the exit code.
template <class Options>
std::pair<CLI::App*, std::shared_ptr<Options>> add_command(CLI::App& app, int& exit_code, const std::string& name,
                                                            int (*run)(const Options&),
                                                            const std::string& description) {
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(name, description);
    command->callback([options, run, &exit_code] { exit_code = run(*options); });
    return {command, std::move(options)};
}

/// Options every subcommand that reads a rule file shares.
struct InputOptions {
    std::string dialect = "iec";
    std::uint32_t resolution = 0;
    std::string block;
    std::string from; ///< fcl, json, fll or fis; empty: by the file's extension
};

void add_input_options(CLI::App& command, InputOptions& options);
[[nodiscard]] fuzzy::LoadOptions to_load_options(const InputOptions& options);
/// The format named by --from, or by the file's extension when --from is empty.
[[nodiscard]] fuzzy::io::Format input_format(const InputOptions& options);

/// How warnings are filtered and promoted (-Wno-NAME, -Werror / --werror).
struct WarningOptions {
    std::vector<std::string> flags; ///< values of -W: "no-unused-term", "error"
    bool werror = false;
};

void add_warning_options(CLI::App& command, WarningOptions& options);
/// Applies the warning options: drops disabled warnings, promotes the rest under --werror.
/// Returns false (and prints an error) when a -W flag names no known diagnostic.
bool apply_warning_options(const WarningOptions& options, std::vector<fuzzy::Diagnostic>& diagnostics);

/// Prints diagnostics to stderr in GCC form.
void print_diagnostics(const std::vector<fuzzy::Diagnostic>& diagnostics, const fuzzy::SourceManager& sources);

/// True when one of the diagnostics says the file could not be read (exit code 3).
[[nodiscard]] bool has_io_error(const std::vector<fuzzy::Diagnostic>& diagnostics);

/// Loads one rule file for a subcommand; prints the diagnostics (errors, and warnings unless
/// `quiet_warnings`). Sets `exit_code` on failure.
std::optional<fuzzy::CompiledEngine> load_engine(const std::string& path, const InputOptions& options,
                                                 fuzzy::SourceManager& sources, int& exit_code,
                                                 bool quiet_warnings = true);

/// Formats a number for people (explain, plot labels): up to 12 significant digits, trailing zeros
/// dropped, `nan`, `inf`, `-inf`.
[[nodiscard]] std::string format_number(double value);

/// Formats a number as data (eval rows, surface CSV): the shortest text that reads back to the
/// same double, padded with zeros to at least 9 significant digits (`3.00000000`,
/// `11.701570680628272`, `1.00000000e-05`); `nan`, `inf`, `-inf`.
[[nodiscard]] std::string format_value(double value);

} // namespace fuzzyc
