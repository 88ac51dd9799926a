// SPDX-License-Identifier: MIT
#pragma once

// T-norms, S-norms and hedges on degrees in [0, 1]. Exact comparisons (no epsilon): the
// formulas of operators.hpp, which are fuzzylite 6.0's and jFuzzyLogic's.

#include <fuzzy/model/operators.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace fuzzy::eval {

// min/max that propagate NaN from either side (std::min/max are asymmetric on NaN).
[[nodiscard]] inline double nan_min(double a, double b) noexcept { return a < b || std::isnan(a) ? a : b; }
[[nodiscard]] inline double nan_max(double a, double b) noexcept { return a > b || std::isnan(a) ? a : b; }

/// NaN in gives NaN out for every norm (a missing input stays visible).
[[nodiscard]] inline double t_norm(model::TNorm n, double a, double b) noexcept {
    using model::TNorm;
    switch (n) {
    case TNorm::minimum: return nan_min(a, b);
    case TNorm::product: return a * b;
    case TNorm::bounded_difference: return nan_max(0.0, a + b - 1.0);
    case TNorm::drastic_product:
        if (std::isnan(a) || std::isnan(b)) return a + b;
        if (a == 1.0) return b;
        if (b == 1.0) return a;
        return 0.0;
    case TNorm::einstein_product: return a * b / (2.0 - (a + b - a * b));
    case TNorm::hamacher_product: {
        const double den = a + b - a * b;
        return den == 0.0 ? 0.0 : a * b / den;
    }
    case TNorm::nilpotent_minimum: return a + b > 1.0 || std::isnan(a + b) ? nan_min(a, b) : 0.0;
    }
    return std::nan("");
}

[[nodiscard]] inline double s_norm(model::SNorm n, double a, double b) noexcept {
    using model::SNorm;
    switch (n) {
    case SNorm::maximum: return nan_max(a, b);
    case SNorm::algebraic_sum: return a + b - a * b;
    case SNorm::bounded_sum: return nan_min(1.0, a + b);
    case SNorm::drastic_sum:
        if (std::isnan(a) || std::isnan(b)) return a + b;
        if (a == 0.0) return b;
        if (b == 0.0) return a;
        return 1.0;
    case SNorm::einstein_sum: return (a + b) / (1.0 + a * b);
    case SNorm::hamacher_sum: {
        // (a + b − 2ab)/(1 − ab) cancels catastrophically as ab → 1: HSUM(1 − 2⁻⁵³, 1) evaluates
        // to 2 or 0, and HSUM(1, 0.19) to 1 + 2⁻⁵², after which HSUM(·, 1) is garbage. With one
        // operand ≥ 0.5 the equal form 1 − ā·b̄/(ā + a·b̄), ā = 1 − a and b̄ = 1 − b (ā exact
        // there), has no cancellation and stays in [0, 1].
        if (a >= 0.0 && b >= 0.0 && a <= 1.0 && b <= 1.0 && (a >= 0.5 || b >= 0.5)) {
            if (b > a) std::swap(a, b);
            const double na = 1.0 - a, nb = 1.0 - b;
            const double den = na + a * nb;
            return den > 0.0 ? 1.0 - na * nb / den : 1.0;
        }
        const double ab = a * b;
        return ab == 1.0 ? 1.0 : (a + b - 2.0 * ab) / (1.0 - ab);
    }
    case SNorm::nilpotent_maximum: return a + b < 1.0 || std::isnan(a + b) ? nan_max(a, b) : 1.0;
    // Pointwise (jFuzzyLogic, fuzzylite): (a+b)/max(1, a+b). The IEC global form is handled by
    // the defuzzifier, where it reduces to the unbounded sum (every defuzzifier is scale-free).
    case SNorm::normalized_sum: return (a + b) / nan_max(1.0, a + b);
    case SNorm::unbounded_sum: return a + b;
    }
    return std::nan("");
}

[[nodiscard]] inline double hedge(model::Hedge h, double mu) noexcept {
    using model::Hedge;
    switch (h) {
    case Hedge::negation: return 1.0 - mu;
    case Hedge::very: return mu * mu;
    case Hedge::somewhat: return std::sqrt(mu);
    case Hedge::extremely: return mu <= 0.5 ? 2.0 * mu * mu : 1.0 - 2.0 * (1.0 - mu) * (1.0 - mu);
    case Hedge::seldom: return mu <= 0.5 ? std::sqrt(0.5 * mu) : 1.0 - std::sqrt(0.5 * (1.0 - mu));
    case Hedge::any: return 1.0;
    }
    return std::nan("");
}

} // namespace fuzzy::eval
