// SPDX-License-Identifier: MIT
#pragma once

// Evaluation of membership shapes, crisp (Takagi-Sugeno) values, expressions and Tsukamoto
// inverses. All functions are noexcept and allocate nothing.

#include <fuzzy/model/membership.hpp>

#include <cstddef>
#include <span>

namespace fuzzy::eval {

/// μ(x) of a shape, without the term's height (the caller multiplies). fuzzylite 6.0 formulas
/// with exact comparisons. NaN x gives NaN; ±inf gives the limit where it exists. Constant gives
/// its value; Linear gives NaN (it needs the inputs, use crisp_value); Function is evaluated with
/// `x` bound to the argument and no variables (use the overload below when it reads variables).
[[nodiscard]] double membership(const model::Membership& m, double x) noexcept;

/// μ(x) where Function shapes read `variable_values` and use `stack` (at least
/// stack_size(expr) doubles; a 64-entry local stack is used when `stack` is empty).
[[nodiscard]] double membership(const model::Membership& m, double x,
                                std::span<const double> variable_values,
                                std::span<double> stack) noexcept;

/// The crisp value of a Takagi-Sugeno output term: Constant, Linear (Σ cᵢ·x[inputᵢ] + constant),
/// Function (the expression, `x` = NaN), Singleton (its position). NaN for any other shape.
[[nodiscard]] double crisp_value(const model::Membership& m, std::span<const double> variable_values,
                                 std::span<double> stack = {}) noexcept;

/// Evaluates a postfix tape. `stack` must hold stack_size(e) doubles; returns NaN if it is too
/// small or the tape is malformed.
[[nodiscard]] double evaluate_expression(const model::Expression& e, std::span<const double> variable_values,
                                         double argument, std::span<double> stack) noexcept;

/// The maximum stack depth evaluate_expression needs for `e`.
[[nodiscard]] std::size_t stack_size(const model::Expression& e) noexcept;

/// Tsukamoto's inverse z(degree) of a monotonic term, as fuzzylite 6.0 computes it (Ramp, Sigmoid,
/// SShape, ZShape, Concave; NaN for any other shape). `height` is the term's height: fuzzylite
/// uses the height-scaled membership inside SShape, ZShape and Concave's inverse (Concave's 6.0
/// inverse evaluates its own membership at the degree, a fuzzylite quirk reproduced here).
[[nodiscard]] double tsukamoto(const model::Membership& m, double degree, double range_low,
                               double range_high, double height = 1.0) noexcept;

} // namespace fuzzy::eval
