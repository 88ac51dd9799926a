// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/eval/workspace.hpp>

#include <span>

namespace fuzzy {

/// Evaluates the engine: `inputs` in CompiledEngine input order, `outputs` in output order.
/// Never throws and allocates nothing; thread-safe for distinct Workspaces.
/// An output whose rules do not fire gets its DEFAULT (NaN unless given), or its previous value
/// for DEFAULT := NC. A NaN input gives membership NaN → treated as not firing.
/// Precondition (checked by assertion in debug builds): the spans have input_count() and
/// output_count() elements and the workspace was made for this engine.
void evaluate(const CompiledEngine& engine, std::span<const double> inputs, std::span<double> outputs,
              Workspace& workspace) noexcept;

} // namespace fuzzy
