// SPDX-License-Identifier: MIT
#pragma once

// The numeric kernels as the compiled evaluator calls them: a thin layer over membership.hpp,
// norms.hpp and defuzzify.hpp so the evaluator does not depend on their parameter bundling.

#include "eval/defuzzify.hpp"
#include "eval/membership.hpp"
#include "eval/norms.hpp"

#include <fuzzy/model/engine.hpp>

#include <span>
#include <vector>

namespace fuzzy::eval {

[[nodiscard]] std::size_t kernel_scratch_size(const std::vector<model::Term>& terms, std::size_t activated,
                                              std::uint32_t resolution);

} // namespace fuzzy::eval

namespace fuzzy::eval {

/// Sets parameter `slot` of a shape, counting its numeric fields in declaration order (Points and
/// Singletons: x0, y0, x1, y1, ...). Out-of-range slots are ignored. Allocation-free.
void set_parameter(model::Membership& shape, std::uint32_t slot, double value) noexcept;

} // namespace fuzzy::eval
