// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/eval/workspace.hpp>

#include "eval/defuzzify.hpp"
#include "eval/defuzzify_pl.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fuzzy::detail {

struct TableCandidate;

struct WorkspaceData {
    const CompiledData* owner = nullptr;
    std::vector<double> values;           ///< by variable id
    std::vector<double> memberships;      ///< by term slot, and 1 after the last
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
    bool sparse_last = false;  ///< the last evaluation took the sparse, small Takagi-Sugeno or rule-table path (the activated arrays are stale)
    bool sparse_clean = false; ///< memberships and rule degrees are as the sparse path left them
    std::vector<std::uint32_t> sparse_interval;  ///< by sparse variable: its interval last time
    std::vector<std::uint32_t> sparse_written;   ///< rules whose degrees the last evaluation wrote
    std::uint32_t sparse_written_count = 0;
    std::vector<double> sparse_best;             ///< by term slot: largest degree, −1 when none
    std::vector<double> sparse_sum, sparse_weights; ///< by output: Takagi-Sugeno Σ degree·z, Σ degree
    std::vector<std::uint32_t> sparse_fired;     ///< by output: rules fired

    // The rule-table evaluator (CompiledData::table); sparse_last as above. Between its
    // evaluations only the memberships of the last intervals and the degrees of the rules it ran
    // are non-zero, table_best is 0 and table_touched is 0.
    bool table_clean = false;                    ///< memberships and rule degrees as the table path left them
    /// By table variable: the candidates (CompiledData::table_candidates) of the list it used
    /// last time, and that list.
    struct Range { const TableCandidate *begin, *end; std::uint32_t list; };
    std::vector<Range> table_range;
    std::vector<std::uint32_t> table_written;    ///< rules whose degrees the last evaluation wrote
    std::uint32_t table_written_count = 0;
    std::vector<double> table_best;              ///< by term slot (+ a sink): largest degree of the output term
    std::vector<std::uint64_t> table_touched;    ///< by output (+ a sink): bit t set when term t fired
    std::vector<double> table_sum, table_weights; ///< by output (+ a sink): Takagi-Sugeno Σ degree·z, Σ degree
    // The weighted evaluator (CompiledData::weighted): by output, Σ degree·z, Σ degree and whether
    // a non-zero degree was added.
    struct WeightedSum {
        double sum = 0.0, weights = 0.0;
        std::uint32_t count = 0; ///< the output's activated count while the rules run
        bool any = false;
    };
    std::vector<WeightedSum> weighted_sums;
    /// By 64 rules (CompiledData::weighted_all_rules' chunks): the rules whose degree may not be
    /// +0 (written by the last evaluation's rules that ran, or by the general path: all ones). A
    /// skipped rule's degree is written as +0 only when its bit is set.
    std::vector<std::uint64_t> weighted_written;
};

/// Rule degrees back to 0 before a sparse or rule-table evaluation: every one when the workspace
/// is not as that path left it (clean false), else only the `count` rules it wrote last time.
inline void clear_rule_degrees(std::vector<double>& degrees, bool clean, const std::uint32_t* written,
                               std::uint32_t count) noexcept {
    if (!clean) {
        std::fill(degrees.begin(), degrees.end(), 0.0);
        return;
    }
    double* const d = degrees.data();
    for (std::uint32_t j = 0; j < count; ++j) d[written[j]] = 0.0;
}

} // namespace fuzzy::detail
