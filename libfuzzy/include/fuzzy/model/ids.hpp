// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace fuzzy::model {

/// Index into Engine::variables.
enum class VariableId : std::uint32_t { none = 0xffffffffu };
/// Index into Variable::terms of the variable it belongs to.
enum class TermId : std::uint32_t { none = 0xffffffffu };

[[nodiscard]] constexpr std::uint32_t index(VariableId id) noexcept { return static_cast<std::uint32_t>(id); }
[[nodiscard]] constexpr std::uint32_t index(TermId id) noexcept { return static_cast<std::uint32_t>(id); }

} // namespace fuzzy::model
