// SPDX-License-Identifier: MIT
#pragma once

// The exact centroid and bisector of outputs with curved terms: under MAX (MIN or PROD
// activation) integrated term by term on the pieces of the upper envelope, under ASUM/SUM of
// Gaussians as sums of products of Gaussians, and under ESUM or the other sums (MIN, PROD, EPROD,
// HPROD) as one smooth aggregate per piece (docs/numerics.md, "Curved terms"). defuzzify() tries
// it first; everything it does not cover goes to the general breakpoint method.

#include "eval/defuzzify.hpp"

#include <span>

namespace fuzzy::eval::detail {

/// Defuzzifies as defuzzify() does when the fast path applies: centroid or bisector, resolution
/// 0, only shapes it knows, and either accumulation MAX with activation MIN or PROD and at least
/// one curved activated term, or ASUM/SUM/global NSUM of Gaussians under MIN or PROD, or ESUM,
/// ASUM, SUM or global NSUM under MIN, PROD, EPROD or HPROD (with a curved term, or EPROD, HPROD
/// or ESUM). Returns false, touching nothing but `report`, when it does not apply; then `result`
/// is unspecified. Allocation-free; uses no scratch.
[[nodiscard]] bool defuzzify_curved(model::Defuzzifier defuzzifier, std::span<const Activated> terms,
                                    const Aggregation& aggregation, DefuzzifyReport* report,
                                    double& result) noexcept;

} // namespace fuzzy::eval::detail
