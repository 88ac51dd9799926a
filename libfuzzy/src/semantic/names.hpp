// SPDX-License-Identifier: MIT
#pragma once

// The keyword tables of the three dialects: norms, defuzzifiers, hedges. Lookups are
// case-insensitive (FCL keywords are).

#include <fuzzy/model/engine.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::semantic::detail {

[[nodiscard]] std::optional<model::TNorm> tnorm_from_name(std::string_view name) noexcept;
[[nodiscard]] std::optional<model::SNorm> snorm_from_name(std::string_view name) noexcept;
[[nodiscard]] std::optional<model::Defuzzifier> defuzzifier_from_name(std::string_view name) noexcept;
[[nodiscard]] std::optional<model::Hedge> hedge_from_name(std::string_view name) noexcept;

[[nodiscard]] std::vector<std::string> tnorm_names();
[[nodiscard]] std::vector<std::string> snorm_names();
[[nodiscard]] std::vector<std::string> defuzzifier_names();
[[nodiscard]] std::vector<std::string> hedge_names();

/// The canonical FCL keyword (MIN, ASUM, COG, very, ...), for messages.
[[nodiscard]] std::string_view name_of(model::TNorm n) noexcept;
[[nodiscard]] std::string_view name_of(model::SNorm n) noexcept;
[[nodiscard]] std::string_view name_of(model::Defuzzifier d) noexcept;

/// The De Morgan dual under the model's formulas (MIN↔MAX, PROD↔ASUM, BDIF↔BSUM, DPROD↔DSUM,
/// EPROD↔ESUM, HPROD↔HSUM, NMIN↔NMAX).
[[nodiscard]] std::optional<model::SNorm> dual_of(model::TNorm n) noexcept;
[[nodiscard]] std::optional<model::TNorm> dual_of(model::SNorm n) noexcept;

/// jFuzzyLogic's pairing (jfuzzylogic-semantics item 5): as the model's, except that HAMACHER
/// pairs with EINSTEIN.
[[nodiscard]] std::optional<model::SNorm> jfl_pair(model::TNorm n) noexcept;
[[nodiscard]] std::optional<model::TNorm> jfl_pair(model::SNorm n) noexcept;

} // namespace fuzzy::semantic::detail
