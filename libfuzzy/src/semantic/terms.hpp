// SPDX-License-Identifier: MIT
#pragma once

// TERM bodies → model::Term: shape keywords of the three dialects (and MATLAB's), their
// parameter orders, and the validation of every value.

#include "semantic/context.hpp"

#include <optional>
#include <utility>

namespace fuzzy::semantic::detail {

/// Checks one TERM and builds its model value; nullopt after reporting errors. `owner` is the
/// variable the term belongs to (named in messages).
[[nodiscard]] std::optional<model::Term> build_term(Context& context, EngineState& state,
                                                    const syntax::TermDecl& decl,
                                                    const model::Variable& owner);

/// The interval outside which the shape is negligible, as jFuzzyLogic estimates a universe
/// (jfuzzylogic-semantics item 12); nullopt for crisp-valued terms, bound parameters or
/// non-finite values.
[[nodiscard]] std::optional<std::pair<double, double>> term_universe(const model::Term& term);

/// The expression as text (for ExpressionBody terms, which keep no text).
[[nodiscard]] std::string expression_text(const syntax::Expr& expr);

} // namespace fuzzy::semantic::detail
