// SPDX-License-Identifier: MIT
#pragma once

// Writing a model back to FCL, in the IEC canonical style or for another tool's reader.

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>

#include <string>

namespace fuzzy::io {

struct FclWriteOptions {
    /// iec: canonical IEC 61131-7 (upper-case keywords, one statement per line, aligned TERM
    /// lines, `;` everywhere, RANGE in FUZZIFY/DEFUZZIFY, ACCU in RULEBLOCK).
    /// fuzzylite: what fuzzylite 6.0's FclImporter loads. jfuzzylogic: what jFuzzyLogic's grammar
    /// accepts (RANGE after the VAR declaration, jFL term keywords, De Morgan pairs).
    model::Dialect dialect = model::Dialect::iec;
    /// Spaces per indentation level.
    int indent = 4;
};

/// Writes one function block. Constructs the target dialect cannot express are reported to
/// `sink` as `not-expressible` errors (located on the model element) and written as a comment,
/// never as something that would compute a different value; lossy details (an initial value,
/// the sampling resolution) are `lossy-conversion` warnings.
[[nodiscard]] std::string to_fcl(const model::Engine& engine, const FclWriteOptions& options, DiagnosticSink& sink);

/// Writes every function block of a library, separated by a blank line.
[[nodiscard]] std::string to_fcl(const model::Library& library, const FclWriteOptions& options, DiagnosticSink& sink);

} // namespace fuzzy::io
