// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/diagnostic.hpp>
#include <fuzzy/model/engine.hpp>
#include <fuzzy/syntax/ast.hpp>

#include <optional>
#include <string>
#include <vector>

namespace fuzzy::semantic {

struct CheckOptions {
    model::Dialect dialect = model::Dialect::iec;
    /// fuzzylite-compatible sampling for integral defuzzifiers; 0 = exact.
    std::uint32_t resolution = 0;
    /// Run the lint checks (warnings); errors are always reported.
    bool lint = true;
    std::uint32_t max_terms_per_variable = 10'000;
    std::uint32_t max_rules = 10'000'000;
    std::uint32_t max_points_per_term = 100'000;
    /// Depth of a rule's condition tree (operators and NOTs; an AND chain of n operands is n deep).
    std::uint32_t max_condition_depth = 1'000;
};

/// Resolves names, validates values, applies the dialect's defaults and runs the lint checks.
/// Returns nullopt if any error was reported; warnings do not prevent a result.
[[nodiscard]] std::optional<model::Library> check(const syntax::Document& document,
                                                  DiagnosticSink& sink,
                                                  const CheckOptions& options = {});

/// Runs the lint checks that are about a model (unused terms and inputs, unassigned outputs,
/// coverage gaps, rules that never fire, duplicate and conflicting rules, terms outside their
/// range, missing ranges, singletons under COG, non-dual AND/OR, names differing in case) on an
/// engine read without a syntax tree — JSON, FLL, FIS. Warnings are located at the spans the
/// reader recorded (invalid spans name only the file). Does nothing unless `options.lint`; the
/// engine's own dialect applies.
void lint(const model::Engine& engine, DiagnosticSink& sink, const CheckOptions& options = {});

} // namespace fuzzy::semantic
