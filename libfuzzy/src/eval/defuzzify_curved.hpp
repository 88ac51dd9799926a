// SPDX-License-Identifier: MIT
#pragma once

// The exact centroid and bisector of MIN- or PROD-activated outputs with curved terms: under MAX
// integrated term by term on the pieces of the upper envelope, under ASUM/SUM of Gaussians as
// sums of products of Gaussians (docs/numerics.md, "Curved terms"). defuzzify() tries it first;
// everything it does not cover goes to the general breakpoint method.

#include "eval/defuzzify.hpp"

#include <span>

namespace fuzzy::eval::detail {

/// Defuzzifies as defuzzify() does when the fast path applies: activation MIN or PROD, centroid
/// or bisector, resolution 0, and either accumulation MAX with at least one curved activated
/// term and only shapes it knows, or ASUM/SUM/global NSUM of Gaussians. Returns false, touching
/// nothing but `report`, when it does not apply; then `result` is unspecified. Allocation-free;
/// uses no scratch.
[[nodiscard]] bool defuzzify_curved(model::Defuzzifier defuzzifier, std::span<const Activated> terms,
                                    const Aggregation& aggregation, DefuzzifyReport* report,
                                    double& result) noexcept;

} // namespace fuzzy::eval::detail
