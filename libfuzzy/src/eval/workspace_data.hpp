// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/eval/workspace.hpp>

#include "eval/defuzzify.hpp"
#include "eval/defuzzify_pl.hpp"

#include <cstdint>
#include <vector>

namespace fuzzy::detail {

struct WorkspaceData {
    const CompiledData* owner = nullptr;
    std::vector<double> values;           ///< by variable id
    std::vector<double> memberships;      ///< by term slot
    bool nan_membership = false;          ///< some membership of this evaluation is NaN
    std::vector<double> nodes;            ///< by node index
    std::vector<double> rule_degrees;     ///< by rule index
    std::vector<double> activated_degree; ///< by activated slot
    std::vector<std::uint32_t> activated_term;
    std::vector<std::uint32_t> activated_count; ///< by output
    std::vector<eval::Activated> activated;
    std::vector<double> term_degree;      ///< by term slot: largest degree of a MAX-accumulated term
    std::vector<eval::Weighted> weighted;
    std::vector<double> previous;         ///< by output
    std::vector<double> scratch;
    std::vector<eval::pl::Input> pl_inputs; ///< the active terms of a piecewise_linear output
    std::vector<model::Membership> bound_shapes; ///< copies of terms bound to variables
};

} // namespace fuzzy::detail
