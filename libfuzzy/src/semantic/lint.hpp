// SPDX-License-Identifier: MIT
#pragma once

// Warnings about a checked engine (issue 3's list), run only when CheckOptions::lint is set.

#include "semantic/context.hpp"

namespace fuzzy::semantic::detail {

void lint_engine(Context& context, const EngineState& state);

} // namespace fuzzy::semantic::detail
