// SPDX-License-Identifier: MIT
#pragma once

#include "compile/compiled_data.hpp"
#include "eval/workspace_data.hpp"

#include <span>

namespace fuzzy::detail {

/// The rule-table evaluator (CompiledData::table): the general path's outputs, memberships and
/// rule degrees bit for bit, from only the input terms that are not 0 at the input and the rules
/// of their combinations. Writes no activated array (inspect.cpp rebuilds it from the rule
/// degrees, sparse_last). On a NaN input or membership it hands the evaluation, before writing
/// any output or previous value, to evaluate_table_fallback.
/// (The parameters in evaluate()'s order: its tail call moves no registers.)
void evaluate_table(const CompiledData& d, std::span<const double> inputs, std::span<double> outputs,
                    WorkspaceData& w) noexcept;

/// The general path after the rule-table evaluator gave up (evaluate.cpp): clears table_clean
/// and sparse_last, then evaluates.
[[gnu::noinline]] void evaluate_table_fallback(const CompiledData& d, WorkspaceData& w, std::span<const double> inputs,
                                               std::span<double> outputs) noexcept;

} // namespace fuzzy::detail
