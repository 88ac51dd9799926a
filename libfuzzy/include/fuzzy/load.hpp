// SPDX-License-Identifier: MIT
#pragma once

// The short path from a rule file to a CompiledEngine: parse, check, compile.
//
//     fuzzy::SourceManager sources;
//     fuzzy::DiagnosticBag diags;
//     auto engine = fuzzy::load_file("rules/tipper.fcl", sources, diags);
//     if (!engine) { fuzzy::render_text(std::cerr, diags.diagnostics(), sources); return 1; }
//     fuzzy::Workspace ws{*engine};
//     double in[] = {3.0, 7.0}, out[1];
//     fuzzy::evaluate(*engine, in, out, ws);

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/source.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fuzzy {

struct LoadOptions {
    model::Dialect dialect = model::Dialect::iec;
    /// fuzzylite-compatible sampling of integral defuzzifiers; 0 = exact.
    std::uint32_t resolution = 0;
    /// Run the lint checks (warnings are reported but never stop loading).
    bool lint = true;
    /// Which FUNCTION_BLOCK to compile when the file has several; empty = the first.
    std::string block;
};

/// Parses, checks and compiles a file; diagnostics go to `sink`; nullopt on any error.
[[nodiscard]] std::optional<CompiledEngine> load_file(const std::string& path, SourceManager& sources,
                                                      DiagnosticSink& sink, const LoadOptions& options = {});
/// Same, from text in memory; `name` names it in diagnostics.
[[nodiscard]] std::optional<CompiledEngine> load_string(std::string text, std::string name, SourceManager& sources,
                                                        DiagnosticSink& sink, const LoadOptions& options = {});
/// Parses and checks only (every function block).
[[nodiscard]] std::optional<model::Library> load_model(const SourceFile& file, DiagnosticSink& sink,
                                                       const LoadOptions& options = {});

/// Thrown by load_or_throw: carries the rendered diagnostics.
class LoadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Loads a file or throws LoadError whose what() is the rendered diagnostics.
[[nodiscard]] CompiledEngine load_or_throw(const std::string& path, const LoadOptions& options = {});

} // namespace fuzzy
