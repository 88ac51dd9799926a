// SPDX-License-Identifier: MIT
#include <fuzzy/eval/workspace.hpp>

#include "compile/compiled_data.hpp"
#include "eval/workspace_data.hpp"

#include <limits>

namespace fuzzy {

Workspace::Workspace(const CompiledEngine& engine) : data_(std::make_unique<detail::WorkspaceData>()) {
    const auto& d = engine.data();
    auto& w = *data_;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    w.owner = &d;
    w.values.assign(d.model.variables.size(), nan);
    w.memberships.assign(d.terms.size(), nan);
    w.memberships.push_back(1.0); // slot terms.size(): the small Takagi-Sugeno evaluator's product with 1
    w.nodes.assign(d.nodes.size(), 0.0);
    w.rule_degrees.assign(d.rules.size(), 0.0);
    w.activated_degree.assign(d.activated_slots, 0.0);
    w.activated_term.assign(d.activated_slots, 0);
    w.activated_count.assign(d.outputs.size(), 0);
    w.activated.resize(d.activated_slots);
    w.term_degree.assign(d.terms.size(), 0.0);
    w.weighted.resize(d.activated_slots);
    w.previous.assign(d.outputs.size(), nan);
    w.scratch.assign(d.max_scratch, 0.0);
    w.pl_inputs.resize(d.max_pl_terms);
    for (const auto slot : d.bound_term_slot) w.bound_shapes.push_back(d.terms[slot].shape);
    if (d.sparse) {
        w.sparse_interval.assign(d.sparse_variables.size(), 0);
        w.sparse_written.assign(d.rules.size(), 0);
        w.sparse_best.assign(d.terms.size(), -1.0);
        w.sparse_sum.assign(d.outputs.size(), 0.0);
        w.sparse_weights.assign(d.outputs.size(), 0.0);
        w.sparse_fired.assign(d.outputs.size(), 0);
    }
    if (d.table) {
        w.table_range.assign(d.table_variables.size(), {nullptr, nullptr, 0});
        w.table_written.assign(d.rules.size(), 0);
        w.table_best.assign(d.terms.size() + 1, 0.0);
        w.table_touched.assign(d.outputs.size() + 1, 0);
        w.table_sum.assign(d.outputs.size() + 1, 0.0);
        w.table_weights.assign(d.outputs.size() + 1, 0.0);
    }
    if (d.weighted) {
        w.weighted_sums.assign(d.outputs.size(), {});
        w.weighted_written.assign(d.weighted_all_rules.size(), ~std::uint64_t{0});
        w.memberships.resize(d.weighted_hedged_base + d.weighted_hedged.size(), 0.0); // the hedged leaves
    }
}

Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;
Workspace::~Workspace() = default;

void Workspace::reset() noexcept {
    std::fill(data_->previous.begin(), data_->previous.end(), std::numeric_limits<double>::quiet_NaN());
}

std::span<const double> Workspace::variable_values() const noexcept { return data_->values; }
std::span<const double> Workspace::rule_degrees() const noexcept { return data_->rule_degrees; }

double Workspace::membership(model::VariableId v, model::TermId t) const noexcept {
    const auto& d = *data_->owner;
    const auto vi = model::index(v);
    if (vi + 1 >= d.term_base.size()) return std::numeric_limits<double>::quiet_NaN();
    const auto slot = d.term_base[vi] + model::index(t);
    return slot < d.term_base[vi + 1] ? data_->memberships[slot] : std::numeric_limits<double>::quiet_NaN();
}

} // namespace fuzzy
