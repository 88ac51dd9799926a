// SPDX-License-Identifier: MIT
#pragma once

// Read-only views for explain, plot and other tools: what the last evaluation did, and the
// membership functions evaluated outside the hot path. Not for the real-time loop.

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/eval/workspace.hpp>
#include <fuzzy/model/engine.hpp>

#include <cstddef>
#include <utility>
#include <vector>

namespace fuzzy {

/// μ(x) of a term, its height applied. Parameters bound to variables use their declared values.
[[nodiscard]] double term_membership(const model::Term& term, double x) noexcept;

struct ActivatedTerm {
    model::TermId term = model::TermId::none;
    double degree = 0.0; ///< firing degree × weights, consequent hedges applied
};

/// The terms the last evaluation activated for output `output` (CompiledEngine output index).
[[nodiscard]] std::vector<ActivatedTerm> activated_terms(const CompiledEngine& engine, const Workspace& workspace,
                                                         std::size_t output);

/// The aggregated output set of the last evaluation at x: ACCU over the activated terms of
/// ACT(degree, μ(x)) (pointwise; an IEC global NSUM is normalised by its maximum over the range).
[[nodiscard]] double aggregated_membership(const CompiledEngine& engine, const Workspace& workspace,
                                           std::size_t output, double x);

/// The rules of the engine in evaluation order, as (block index, rule index in block), matching
/// Workspace::rule_degrees().
struct RuleRef {
    std::size_t block = 0;
    std::size_t rule = 0;
};
[[nodiscard]] std::vector<RuleRef> rule_order(const CompiledEngine& engine);

} // namespace fuzzy

namespace fuzzy {

/// A finite interval that shows the variable's terms: its RANGE when given, else the span of
/// its terms' parameters (widened a little), else [0, 1].
[[nodiscard]] std::pair<double, double> display_range(const model::Variable& variable);

} // namespace fuzzy
