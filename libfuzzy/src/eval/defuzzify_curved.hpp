// SPDX-License-Identifier: MIT
#pragma once

// The exact centroid and bisector of MAX-accumulated, MIN- or PROD-activated outputs with curved
// terms, integrated term by term on the pieces of the upper envelope (docs/numerics.md,
// "Curved terms under MAX"). defuzzify() tries it first; everything it does not cover goes to
// the general breakpoint method.

#include "eval/defuzzify.hpp"

#include <span>

namespace fuzzy::eval::detail {

/// Defuzzifies as defuzzify() does when the fast path applies: accumulation MAX, activation MIN
/// or PROD, centroid or bisector, resolution 0, at least one curved activated term and only
/// shapes it knows. Returns false, touching nothing but `report`, when it does not apply; then
/// `result` is unspecified. Allocation-free; uses no scratch.
[[nodiscard]] bool defuzzify_curved(model::Defuzzifier defuzzifier, std::span<const Activated> terms,
                                    const Aggregation& aggregation, DefuzzifyReport* report,
                                    double& result) noexcept;

} // namespace fuzzy::eval::detail
