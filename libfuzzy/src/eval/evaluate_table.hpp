// SPDX-License-Identifier: MIT
#pragma once

#include "compile/compiled_data.hpp"
#include "eval/workspace_data.hpp"

#include <span>

namespace fuzzy::detail {

/// The rule-table evaluator (CompiledData::table): the general path's outputs, memberships and
/// rule degrees bit for bit, from only the input terms that are not 0 at the input and the rules
/// of their combinations. Writes no activated array (inspect.cpp rebuilds it from the rule
/// degrees, sparse_last). Returns false, before writing any output or previous value, on a NaN
/// input or membership: the caller then clears table_clean and sparse_last and runs the general
/// path.
[[nodiscard]] bool evaluate_table(const CompiledData& d, WorkspaceData& w, std::span<const double> inputs,
                                  std::span<double> outputs) noexcept;

} // namespace fuzzy::detail
