// SPDX-License-Identifier: MIT
#pragma once

// RULEBLOCK → model::RuleBlock: operator settings with the dialect's defaults and pairing,
// rules (precedence applied to the flat condition chains) and rule tables.

#include "semantic/context.hpp"

namespace fuzzy::semantic::detail {

/// Checks one rule block and appends it to `state.engine.blocks`.
void build_rule_block(Context& context, EngineState& state, const syntax::RuleBlock& block);

} // namespace fuzzy::semantic::detail
