// SPDX-License-Identifier: MIT
#pragma once

#include <fuzzy/compile/compiled_engine.hpp>

#include <memory>
#include <span>

namespace fuzzy {

namespace detail {
struct WorkspaceData;
} // namespace detail

/// Per-thread scratch memory for evaluate(), sized once from a CompiledEngine. After
/// construction, evaluate() allocates nothing. Also holds the previous outputs, for outputs
/// whose DEFAULT is NC (no change) or that LOCK : PREVIOUS.
class Workspace {
public:
    explicit Workspace(const CompiledEngine& engine);
    Workspace(Workspace&&) noexcept;
    Workspace& operator=(Workspace&&) noexcept;
    ~Workspace();

    /// Forgets the previous outputs (NC outputs start from their DEFAULT again).
    void reset() noexcept;

    // Views of the last evaluation, for explain-style tools.
    /// Value of every variable (inputs and defuzzified outputs), indexed by model VariableId.
    [[nodiscard]] std::span<const double> variable_values() const noexcept;
    /// Membership of term t of variable v in the last evaluation (inputs, and outputs that feed
    /// later rules); NaN when not computed.
    [[nodiscard]] double membership(model::VariableId v, model::TermId t) const noexcept;
    /// Firing degree (antecedent, before the weight) of every rule, flattened over blocks in order.
    [[nodiscard]] std::span<const double> rule_degrees() const noexcept;

    [[nodiscard]] detail::WorkspaceData& data() noexcept { return *data_; }
    [[nodiscard]] const detail::WorkspaceData& data() const noexcept { return *data_; }

private:
    std::unique_ptr<detail::WorkspaceData> data_;
};

} // namespace fuzzy
