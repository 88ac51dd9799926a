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

    // The sparse evaluator (CompiledData::sparse). Between its evaluations only the memberships
    // of the previous interval and the degrees of the rules it ran are non-zero; after an
    // evaluation on the general path everything is rewritten once.
    bool sparse_last = false;  ///< the last evaluation took the sparse or small Takagi-Sugeno path (the activated arrays are stale)
    bool sparse_clean = false; ///< memberships and rule degrees are as the sparse path left them
    std::vector<std::uint32_t> sparse_interval;  ///< by sparse variable: its interval last time
    std::vector<std::uint32_t> sparse_written;   ///< rules whose degrees the last evaluation wrote
    std::uint32_t sparse_written_count = 0;
    std::vector<double> sparse_best;             ///< by term slot: largest degree, −1 when none
    std::vector<double> sparse_sum, sparse_weights; ///< by output: Takagi-Sugeno Σ degree·z, Σ degree
    std::vector<std::uint32_t> sparse_fired;     ///< by output: rules fired

    // The weighted evaluator (CompiledData::weighted): by output, Σ degree·z, Σ degree and whether
    // a non-zero degree was added.
    struct WeightedSum {
        double sum = 0.0, weights = 0.0;
        bool any = false;
    };
    std::vector<WeightedSum> weighted_sums;
};

} // namespace fuzzy::detail
