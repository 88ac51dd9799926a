// SPDX-License-Identifier: MIT
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/workspace.hpp>

#include "compile/compiled_data.hpp"
#include "eval/evaluate_table.hpp"
#include "eval/fast_exp.hpp"
#include "eval/fast_pow.hpp"
#include "eval/crisp.hpp"
#include "eval/kernels.hpp"
#include "eval/shapes.hpp"
#include "eval/workspace_data.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

namespace fuzzy {

using detail::no_index;

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

const model::Membership& shape_of(const detail::CompiledData& d, const detail::WorkspaceData& w, std::uint32_t slot) noexcept {
    const auto& term = d.terms[slot];
    return term.bound ? w.bound_shapes[term.bound_index] : term.shape;
}

void bind_parameters(const detail::CompiledData& d, detail::WorkspaceData& w) noexcept {
    for (std::size_t i = 0; i < d.bound_term_slot.size(); ++i) {
        for (std::uint32_t k = d.binding_begin[i]; k < d.binding_begin[i + 1]; ++k) {
            const auto& b = d.bindings[k];
            const double value = w.values[model::index(b.variable)];
            eval::set_parameter(w.bound_shapes[i], b.slot, b.negated ? -value : value);
        }
    }
}

/// μ(x) of a Bell or Gaussian term (Term::Kind::bell, gaussian) from the parameters in `p`:
/// shapes::evaluate's formulas. Out of line, so that slot_membership stays as small where it is
/// inlined as with the call to shapes::evaluate it has for the other curved kinds.
[[gnu::noinline]] double curved_membership(const detail::Term& term, double x) noexcept {
    if (std::isnan(x)) return nan_value;
    if (term.kind == detail::Term::Kind::bell)
        return eval::shapes::bell(x, term.p[0], term.p[1], term.p[2], static_cast<unsigned>(term.p[3]));
    return eval::shapes::gauss(x, term.p[0], term.p[1]);
}

/// height·μ(x) of one term, as every path of evaluate() computes it (shapes::evaluate is
/// eval::membership inline: one switch per term, no call).
[[gnu::always_inline]] inline double slot_membership(const detail::CompiledData& d, const detail::WorkspaceData& w,
                                                     std::uint32_t slot, double x, bool x_nan) noexcept {
    using Kind = detail::Term::Kind;
    const auto& term = d.terms[slot];
    double shape_mu;
    switch (term.kind) {
    case Kind::triangle:
        shape_mu = x_nan ? nan_value : eval::shapes::triangle(model::Triangle{term.p[0], term.p[1], term.p[2]}, x);
        break;
    case Kind::trapezoid:
        shape_mu = x_nan ? nan_value
                         : eval::shapes::trapezoid(model::Trapezoid{term.p[0], term.p[1], term.p[2], term.p[3]}, x);
        break;
    case Kind::constant: shape_mu = x_nan ? nan_value : term.p[0]; break;
    case Kind::points:
        shape_mu = x_nan ? nan_value : eval::shapes::points(*std::get_if<model::Points>(&term.shape), x);
        break;
    default:
        shape_mu = term.kind >= Kind::bell ? curved_membership(term, x)
                                           : eval::shapes::evaluate(shape_of(d, w, slot), x, w.values, {});
        break;
    }
    return term.height * shape_mu;
}

[[gnu::always_inline]] inline void fuzzify(const detail::CompiledData& d, detail::WorkspaceData& w, std::uint32_t variable) noexcept {
    const double x = w.values[variable];
    bool bad = false;
    const bool x_nan = std::isnan(x);
    for (std::uint32_t slot = d.term_base[variable]; slot < d.term_base[variable + 1]; ++slot) {
        const double mu = slot_membership(d, w, slot, x, x_nan);
        bad |= std::isnan(mu);
        w.memberships[slot] = mu;
    }
    w.nan_membership |= bad;
}

double output_degree(const detail::CompiledData& d, const detail::WorkspaceData& w, std::uint32_t output,
                     std::uint32_t term) noexcept {
    const auto& out = d.outputs[output];
    double degree = 0.0;
    for (std::uint32_t i = 0; i < w.activated_count[output]; ++i) {
        const auto slot = out.activated_begin + i;
        if (w.activated_term[slot] == term) degree = eval::s_norm(out.accumulation, degree, w.activated_degree[slot]);
    }
    return degree;
}

[[gnu::always_inline]] inline double run_rule(const detail::CompiledData& d, detail::WorkspaceData& w, const detail::Rule& rule) noexcept {
    using Form = detail::Rule::Form;
    if (rule.form != Form::nodes) {
        // Flat forms: the same values the nodes give (NaN anywhere makes the degree NaN).
        const std::uint32_t* leaf = d.rule_leaves.data() + rule.leaf_begin;
        const std::uint32_t* const end = d.rule_leaves.data() + rule.leaf_end;
        const double* m = w.memberships.data();
        double v = m[*leaf++];
        switch (rule.form) {
        case Form::minimum:
            for (; leaf != end; ++leaf) { const double x = m[*leaf]; v = x < v ? x : v; }
            break;
        case Form::maximum:
            for (; leaf != end; ++leaf) { const double x = m[*leaf]; v = x > v ? x : v; }
            break;
        case Form::product:
            for (; leaf != end; ++leaf) v *= m[*leaf];
            break;
        case Form::algebraic_sum:
            for (; leaf != end; ++leaf) v = eval::s_norm(model::SNorm::algebraic_sum, v, m[*leaf]);
            break;
        default: break;
        }
        if (w.nan_membership) {
            // Rare: a NaN input. MIN and MAX above may have dropped it; the nodes would not.
            for (leaf = d.rule_leaves.data() + rule.leaf_begin; leaf != end; ++leaf)
                if (std::isnan(m[*leaf])) return nan_value;
        }
        return v;
    }
    using Op = detail::Node::Op;
    for (std::uint32_t i = rule.node_begin; i < rule.node_end; ++i) {
        const auto& n = d.nodes[i];
        double v = 0.0;
        switch (n.op) {
        case Op::membership: v = w.memberships[n.a]; break;
        case Op::output_degree: v = output_degree(d, w, n.a, n.b); break;
        case Op::variable_degree: v = std::clamp(w.values[n.a], 0.0, 1.0); break;
        case Op::hedge: v = eval::hedge(static_cast<model::Hedge>(n.code), w.nodes[n.a]); break;
        case Op::negate: v = 1.0 - w.nodes[n.a]; break;
        case Op::t_norm: {
            const double a = w.nodes[n.a], b = w.nodes[n.b];
            v = (std::isnan(a) || std::isnan(b)) ? nan_value : eval::t_norm(static_cast<model::TNorm>(n.code), a, b);
            break;
        }
        case Op::s_norm: {
            const double a = w.nodes[n.a], b = w.nodes[n.b];
            v = (std::isnan(a) || std::isnan(b)) ? nan_value : eval::s_norm(static_cast<model::SNorm>(n.code), a, b);
            break;
        }
        }
        w.nodes[i] = v;
    }
    return w.nodes[rule.node_end - 1];
}

/// A block of simple flat rules (table-style rule bases): the same values as run_rule and the
/// consequent loop, in one tight loop over flat arrays.
void run_flat_block(const detail::CompiledData& d, detail::WorkspaceData& w, const detail::Block& block,
                    double threshold) noexcept {
    using Form = detail::Rule::Form;
    const double* const m = w.memberships.data();
    const std::uint32_t* const leaves = d.rule_leaves.data();
    const detail::FlatRule* const rules = d.flat_rules.data() + block.flat_begin;
    const std::uint32_t n = block.rule_end - block.rule_begin;
    double* const degrees = w.rule_degrees.data() + block.rule_begin;
    std::uint32_t* const count = w.activated_count.data();
    std::uint32_t* const active_term = w.activated_term.data();
    double* const active_degree = w.activated_degree.data();
    const bool nan_check = w.nan_membership;
    for (std::uint32_t k = 0; k < n; ++k) {
        const detail::FlatRule& f = rules[k];
        const std::uint32_t* leaf = leaves + f.leaf_begin;
        const std::uint32_t* const end = leaves + f.leaf_end;
        double v = m[*leaf++];
        if (f.form == Form::minimum && leaf + 1 == end) {
            // The common two-input table rule.
            const double x = m[*leaf];
            v = x < v ? x : v;
        } else if (f.form == Form::minimum) {
            for (; leaf != end; ++leaf) { const double x = m[*leaf]; v = x < v ? x : v; }
        } else if (f.form == Form::maximum) {
            for (; leaf != end; ++leaf) { const double x = m[*leaf]; v = x > v ? x : v; }
        } else if (f.form == Form::product) {
            for (; leaf != end; ++leaf) v *= m[*leaf];
        } else if (f.form == Form::algebraic_sum) {
            for (; leaf != end; ++leaf) v = eval::s_norm(model::SNorm::algebraic_sum, v, m[*leaf]);
        }
        if (nan_check) {
            for (leaf = leaves + f.leaf_begin; leaf != end; ++leaf)
                if (std::isnan(m[*leaf])) v = 0.0;
        }
        if (std::isnan(v)) v = 0.0;
        degrees[k] = v;
        // Written always, counted when it fires: no branch on the degree.
        const std::uint32_t slot = f.activated_begin + count[f.output];
        active_term[slot] = f.term;
        active_degree[slot] = v;
        count[f.output] += v > threshold ? 1u : 0u;
    }
}

/// eval::defuzzify over the first n entries of the output's activated array.
double defuzzify_activated(const detail::CompiledData& d, detail::WorkspaceData& w, std::uint32_t o, std::uint32_t n) noexcept {
    const auto& out = d.outputs[o];
    eval::Aggregation aggregation = detail::aggregation_of(out, d.model.nsum_mode);
    aggregation.variable_values = w.values;
    if (!out.curved.own.empty()) aggregation.curved = &out.curved;
    return eval::defuzzify(out.defuzzifier, std::span<const eval::Activated>(w.activated.data() + out.activated_begin, n),
                           aggregation, std::span<double>(w.scratch.data(), w.scratch.size()));
}

/// defuzzify_best's eval::pl::defuzzify of a pl_partition output, from the compiled closed forms
/// (out of line: inlined, it cost the other outputs of defuzzify_best registers).
[[gnu::noinline]] double partition_centroid(const detail::CompiledData& d, const detail::Output& out, const double* best) noexcept {
    eval::pl::Partition partition;
    const detail::Term* previous = nullptr;
    std::uint32_t previous_slot = no_index;
    double previous_degree = 0.0;
    for (std::uint32_t t = 0; t < out.term_end - out.term_begin; ++t) {
        const double degree = best[t];
        if (!(degree > 0.0)) continue;
        const std::uint32_t slot = out.term_begin + t;
        const auto& term = d.terms[slot];
        if (term.pl_count == 0) continue;
        if (term.pl_overlaps_previous && previous_slot + 1 == slot)
            partition.add_overlap(previous->pl_form, previous_degree, term.pl_form, degree, out.activation);
        partition.add(term.pl_form, degree, out.activation);
        previous = &term;
        previous_slot = slot;
        previous_degree = degree;
    }
    return previous == nullptr ? nan_value : partition.centroid();
}

/// A MAX-accumulated output from the largest degree of each of its terms (best[t] < 0: not
/// activated). MAX is idempotent: copies of one term activated by several rules aggregate to that
/// term activated once at the largest degree (ACT is monotonic in the degree), so the defuzzifier
/// sees each term at most once.
double defuzzify_best(const detail::CompiledData& d, detail::WorkspaceData& w, std::uint32_t o, const double* best) noexcept {
    const auto& out = d.outputs[o];
    if (out.piecewise_linear) {
        if (out.pl_partition) [[unlikely]] return partition_centroid(d, out, best);
        auto* inputs = w.pl_inputs.data();
        std::size_t m = 0;
        for (std::uint32_t t = 0; t < out.term_end - out.term_begin; ++t) {
            if (!(best[t] > 0.0)) continue;
            const auto& term = d.terms[out.term_begin + t];
            if (term.pl_count == 0) continue;
            inputs[m++] = {d.pl_vertices.data() + term.pl_begin, term.pl_count, 0, best[t], &term.pl_form};
        }
        // Nothing fired, or only terms without area.
        if (m == 0) return nan_value;
        bool overflow = false;
        const double value = eval::pl::defuzzify(out.defuzzifier, std::span<eval::pl::Input>(inputs, m),
                                                 out.activation, nullptr, &overflow);
        if (!overflow) return value;
    }
    auto* activated = w.activated.data() + out.activated_begin;
    std::uint32_t n = 0;
    for (std::uint32_t t = 0; t < out.term_end - out.term_begin; ++t) {
        if (best[t] < 0.0) continue;
        const auto term_slot = out.term_begin + t;
        activated[n++] = {&shape_of(d, w, term_slot), d.terms[term_slot].height, best[t],
                          d.terms[term_slot].bound ? eval::no_term : t};
    }
    return defuzzify_activated(d, w, o, n);
}

/// A checked Function term's value (eval::expression::run_steps over its compiled steps), out of
/// line so that its stack is not in the frames of the output loops that call it.
[[gnu::noinline]] double checked_function_value(const eval::expression::Step* steps, const double* values) noexcept {
    double stack[eval::expression::max_depth];
    return eval::expression::run_steps(steps, values, stack);
}

/// A Takagi-Sugeno output's value from its first `count` (not 0) activated slots: weighted
/// average or sum of degree·z (not Tsukamoto, no merged singletons). defuzzify_output's branch for
/// those outputs, and the weighted evaluator's for the outputs it finishes later (later_value).
[[gnu::always_inline]] inline double takagi_sugeno_value(const detail::CompiledData& d, const detail::WorkspaceData& w,
                                                         const detail::Output& out, std::uint32_t count) noexcept {
    // Takagi-Sugeno: eval::weighted's sums in its order, without the intermediate array.
    double sum = 0.0, weights = 0.0;
    bool any = false;
    for (std::uint32_t i = 0; i < count; ++i) {
        const auto slot = out.activated_begin + i;
        const double degree = w.activated_degree[slot];
        const auto term_slot = out.term_begin + w.activated_term[slot];
        const auto& term = d.terms[term_slot];
        // A Constant or Singleton term's z is p[0] (eval::crisp_value returns the same number).
        if ((term.kind == detail::Term::Kind::constant || term.kind == detail::Term::Kind::singleton) &&
            std::isfinite(term.p[0])) {
            // A zero degree adds exactly +0 to both sums when z is finite: no branch on it.
            any |= degree != 0.0;
            sum += degree * term.p[0];
            weights += degree;
            continue;
        }
        if (!(degree != 0.0)) continue;
        // crisp_value without its dispatch for the usual Linear term and a checked Function
        // (the same formulas).
        double z;
        if (term.kind == detail::Term::Kind::linear) {
            z = eval::shapes::linear(*std::get_if<model::Linear>(&term.shape), w.values);
        } else if (term.checked_function) {
            z = checked_function_value(d.tape_steps.data() + term.tape_begin, w.values.data());
        } else {
            z = eval::crisp_value(shape_of(d, w, term_slot), w.values);
        }
        any = true;
        sum += degree * z;
        weights += degree;
    }
    if (!any) return nan_value;
    if (out.defuzzifier == model::Defuzzifier::weighted_sum) return sum;
    return weights == 0.0 ? nan_value : sum / weights;
}

double defuzzify_output(const detail::CompiledData& d, detail::WorkspaceData& w, std::uint32_t o) noexcept {
    const auto& out = d.outputs[o];
    const std::uint32_t count = w.activated_count[o];
    if (count == 0 || !out.enabled) return nan_value;
    if (model::is_integral(out.defuzzifier)) {
        if (out.accumulation == model::SNorm::maximum) {
            double* best = w.term_degree.data() + out.term_begin;
            std::fill(best, best + (out.term_end - out.term_begin), -1.0);
            for (std::uint32_t i = 0; i < count; ++i) {
                const auto slot = out.activated_begin + i;
                double& b = best[w.activated_term[slot]];
                b = std::max(b, w.activated_degree[slot]);
            }
            return defuzzify_best(d, w, o, best);
        }
        auto* activated = w.activated.data() + out.activated_begin;
        for (std::uint32_t i = 0; i < count; ++i) {
            const auto slot = out.activated_begin + i;
            const auto term_slot = out.term_begin + w.activated_term[slot];
            activated[i] = {&shape_of(d, w, term_slot), d.terms[term_slot].height, w.activated_degree[slot],
                            d.terms[term_slot].bound ? eval::no_term : w.activated_term[slot]};
        }
        return defuzzify_activated(d, w, o, count);
    }
    if (!out.tsukamoto && !out.merge_singletons &&
        (out.defuzzifier == model::Defuzzifier::weighted_average || out.defuzzifier == model::Defuzzifier::weighted_sum))
        return takagi_sugeno_value(d, w, out, count);
    auto* items = w.weighted.data() + out.activated_begin;
    for (std::uint32_t i = 0; i < count; ++i) {
        const auto slot = out.activated_begin + i;
        const auto term_slot = out.term_begin + w.activated_term[slot];
        const double degree = w.activated_degree[slot];
        const auto& shape = shape_of(d, w, term_slot);
        const double z = out.tsukamoto ? eval::tsukamoto(shape, degree, out.low, out.high, d.terms[term_slot].height)
                                       : eval::crisp_value(shape, w.values);
        items[i] = {degree, z};
    }
    eval::WeightedOptions weighted_options;
    weighted_options.merge_equal_values = out.merge_singletons;
    weighted_options.accumulation = out.accumulation;
    return eval::weighted(out.defuzzifier, std::span<const eval::Weighted>(items, count), weighted_options);
}

/// A flat antecedent's degree from its membership slots [leaf, end) (not empty): MIN, MAX, or
/// PROD left to right, as the nodes compute it; one leaf is its membership. NaN memberships are
/// the caller's business.
[[gnu::always_inline]] inline double flat_degree(detail::Rule::Form form, const double* m, const std::uint32_t* leaf,
                                                 const std::uint32_t* end) noexcept {
    using Form = detail::Rule::Form;
    double v = m[*leaf++];
    if (leaf == end) return v; // one leaf (any form), without the form tests
    if (form == Form::minimum) {
        for (; leaf != end; ++leaf) { const double x = m[*leaf]; v = x < v ? x : v; }
    } else if (form == Form::product) {
        for (; leaf != end; ++leaf) v *= m[*leaf];
    } else if (form == Form::maximum) {
        for (; leaf != end; ++leaf) { const double x = m[*leaf]; v = x > v ? x : v; }
    }
    return v;
}

/// An output's crisp value after the defuzzifier: NaN (nothing fired, no area) becomes the
/// previous value under NC or DEFAULT, then LOCK-RANGE clamps it.
template <class Output> // detail::Output, CompiledData::SmallTsOutput
[[gnu::always_inline]] inline double settle(const Output& out, double value, double previous) noexcept {
    if (std::isnan(value)) value = (out.no_change && !std::isnan(previous)) ? previous : out.default_value;
    if (out.lock_range && !std::isnan(value)) value = std::clamp(value, out.low, out.high);
    return value;
}

/// The inputs into their variables, clamped by LOCK-RANGE, for the sparse and small
/// Takagi-Sugeno paths. False at a NaN input (the general path handles those).
[[gnu::always_inline]] inline bool store_inputs(const detail::CompiledData& d, double* values,
                                                std::span<const double> inputs) noexcept {
    const std::size_t input_count = d.input_variables.size();
    for (std::size_t i = 0; i < input_count; ++i) {
        double x = inputs[i];
        if (std::isnan(x)) return false;
        const auto& lock = d.input_locks[i];
        if (lock.on) x = std::clamp(x, lock.low, lock.high);
        values[d.input_variables[i]] = x;
    }
    return true;
}

[[gnu::always_inline]] inline void finish_output(const detail::CompiledData& d, detail::WorkspaceData& w, std::uint32_t o) noexcept {
    const auto& out = d.outputs[o];
    double value = defuzzify_output(d, w, o);
    value = settle(out, value, w.previous[o]);
    const auto v = model::index(out.variable);
    w.values[v] = value;
    if (out.fuzzify_after) fuzzify(d, w, v);
}

/// The interval of x among the sorted breaks: the number of breaks ≤ x.
[[gnu::always_inline]] inline std::uint32_t locate(const double* breaks, std::uint32_t count, double x) noexcept {
    if (count <= 16) {
        std::uint32_t k = 0;
        for (std::uint32_t j = 0; j < count; ++j) k += x >= breaks[j] ? 1u : 0u;
        return k;
    }
    return static_cast<std::uint32_t>(std::upper_bound(breaks, breaks + count, x) - breaks);
}

/// The sparse evaluator (CompiledData::sparse): memberships only for the terms that can be non-zero
/// at x, rules only where their pivot leaf is non-zero, the degrees accumulated straight into each
/// output's per-term maximum or Takagi-Sugeno sums. Every observable value is what the general path
/// gives (memberships and rule degrees of skipped terms and rules are 0, as they are there; the
/// activated list is recovered from the rule degrees, see inspect.cpp); Takagi-Sugeno sums are
/// added in pivot order instead of rule order. Returns false, before writing any output, when a
/// membership is NaN (a NaN input, or a shape that is NaN at x): the general path then runs.
[[gnu::always_inline]] inline bool evaluate_sparse(const detail::CompiledData& d, detail::WorkspaceData& w, std::span<const double> inputs,
                     std::span<double> outputs) noexcept {
    double* const values = w.values.data();
    if (!store_inputs(d, values, inputs)) return false;
    double* const m = w.memberships.data();
    const bool clean = w.sparse_clean;
    const std::uint32_t* const candidates = d.sparse_candidates.data();
    const std::size_t variable_count = d.sparse_variables.size();
    for (std::size_t i = 0; i < variable_count; ++i) {
        const auto& sv = d.sparse_variables[i];
        const double x = values[sv.variable];
        const std::uint32_t k = locate(d.sparse_breaks.data() + sv.break_begin, sv.break_count, x);
        const std::uint32_t* const offsets = d.sparse_intervals.data() + sv.interval_begin;
        if (!clean) {
            std::fill(m + sv.slot_begin, m + sv.slot_end, 0.0);
        } else if (const std::uint32_t previous = w.sparse_interval[i]; previous != k) {
            for (std::uint32_t c = offsets[previous]; c < offsets[previous + 1]; ++c) m[candidates[c]] = 0.0;
        }
        bool bad = false;
        for (std::uint32_t c = offsets[k]; c < offsets[k + 1]; ++c) {
            const std::uint32_t slot = candidates[c];
            const double mu = slot_membership(d, w, slot, x, false);
            bad |= std::isnan(mu);
            m[slot] = mu;
        }
        w.sparse_interval[i] = k;
        if (bad) {
            w.sparse_clean = false;
            return false;
        }
    }

    double* const degrees = w.rule_degrees.data();
    std::uint32_t* const written = w.sparse_written.data();
    detail::clear_rule_degrees(w.rule_degrees, clean, written, w.sparse_written_count);
    std::uint32_t written_count = 0;
    const double threshold = d.fire_threshold();
    const std::uint32_t* const leaves = d.rule_leaves.data();
    double* const best = w.sparse_best.data();
    double* const sums = w.sparse_sum.data();
    double* const weights = w.sparse_weights.data();
    std::uint32_t* const fired = w.sparse_fired.data();
    const detail::SparseConsequent* const consequents = d.sparse_consequents.data();
    const detail::Term* const terms = d.terms.data();
    // Everything read from the tables goes through locals first: the stores into the workspace
    // could alias them as far as the compiler knows, and it would reload them on every iteration.
    const auto run = [&](const detail::SparseRule& r) {
        const std::uint32_t rule = r.rule, c_begin = r.consequent_begin, c_end = r.consequent_end;
        // No NaN can be here: the same values as run_flat_block.
        const double v = flat_degree(r.form, m, leaves + r.leaf_begin, leaves + r.leaf_end);
        degrees[rule] = v;
        written[written_count++] = rule;
        if (!(v > threshold)) return;
        const auto accumulate = [&](std::uint32_t o, std::uint32_t slot, detail::SparseConsequent::Z z_kind, double z) {
            ++fired[o];
            if (z_kind == detail::SparseConsequent::Z::none) {
                double& b = best[slot];
                b = v > b ? v : b;
                return;
            }
            if (z_kind == detail::SparseConsequent::Z::linear)
                z = eval::shapes::linear(*std::get_if<model::Linear>(&terms[slot].shape), w.values);
            sums[o] += v * z;
            weights[o] += v;
        };
        // The first conclusion is stored in the rule itself (most rules have one).
        accumulate(r.first.output, r.first.term_slot, r.first.z_kind, r.first.z);
        for (std::uint32_t c = c_begin; c < c_end; ++c) {
            const detail::SparseConsequent& sc = consequents[c];
            accumulate(sc.output, sc.term_slot, sc.z_kind, sc.z);
        }
    };
    const detail::SparseRule* const rules = d.sparse_rules.data();
    const std::uint32_t* const pivot_begin = d.pivot_begin.data();
    const std::uint32_t* const intervals = d.sparse_intervals.data();
    const detail::SparseVariable* const variables = d.sparse_variables.data();
    for (const std::uint32_t p : d.pivot_variables) {
        const std::uint32_t* const offsets = intervals + variables[p].interval_begin;
        const std::uint32_t k = w.sparse_interval[p];
        const std::uint32_t c_end = offsets[k + 1];
        for (std::uint32_t c = offsets[k]; c < c_end; ++c) {
            const std::uint32_t slot = candidates[c];
            if (m[slot] == 0.0) continue;
            const std::uint32_t r_end = pivot_begin[slot + 1];
            for (std::uint32_t r = pivot_begin[slot]; r < r_end; ++r) run(rules[r]);
        }
    }
    const std::uint32_t always_end = d.sparse_rule_count;
    for (std::uint32_t r = d.sparse_always_begin; r < always_end; ++r) run(rules[r]);
    w.sparse_written_count = written_count;

    const std::size_t output_count = d.outputs.size();
    for (std::uint32_t o = 0; o < output_count; ++o) {
        const auto& out = d.outputs[o];
        double value = nan_value;
        if (d.sparse_outputs[o].kind == detail::SparseOutput::Kind::maximum) {
            if (fired[o] != 0) {
                double* const b = best + out.term_begin;
                if (out.enabled) value = defuzzify_best(d, w, o, b);
                std::fill(b, b + (out.term_end - out.term_begin), -1.0);
            }
        } else {
            if (fired[o] != 0 && out.enabled) {
                value = d.sparse_outputs[o].kind == detail::SparseOutput::Kind::weighted_sum
                            ? sums[o]
                            : (weights[o] == 0.0 ? nan_value : sums[o] / weights[o]);
            }
            sums[o] = 0.0;
            weights[o] = 0.0;
        }
        fired[o] = 0;
        value = settle(out, value, w.previous[o]);
        values[model::index(out.variable)] = value;
        outputs[o] = value;
        w.previous[o] = value;
    }
    w.sparse_clean = true;
    w.sparse_last = true;
    return true;
}

/// fast_exp_nonpositive lane by lane (a lane below −708: fast_exp_pair_nonpositive declined),
/// out of line and cold, so that the loop around it keeps its registers.
[[gnu::noinline, gnu::cold]] eval::Double2 exp_lanes(eval::Double2 q) noexcept {
    return eval::Double2{eval::fast_exp_nonpositive(q[0]), eval::fast_exp_nonpositive(q[1])};
}

/// fast_pow lane by lane (fast_pow_pair declined: a lane outside its inline branch), out of line
/// and cold, so that the loop around it keeps its registers.
[[gnu::noinline, gnu::cold]] eval::Double2 pow_lanes(eval::Double2 x, eval::Double2 y, eval::Double2 y_head) noexcept {
    return eval::Double2{eval::fast_pow(x[0], y[0], y_head[0]), eval::fast_pow(x[1], y[1], y_head[1])};
}

/// shapes::pi_left(x, e0, e1) for u = 0, s = 1 (an SShape), shapes::pi_right(x, e0, e1) for
/// u = 1, s = −1 (a ZShape), bit for bit: the same tests and pieces, 0 + 2t² being 2t² (t² ≥ +0)
/// and 1 + (−1)·2t² being 1 − 2t².
[[gnu::always_inline]] inline double s_or_z(double x, double e0, double e1, double u, double s) noexcept {
    if (x <= e0) return u;
    if (x <= 0.5 * (e0 + e1)) {
        const double t = (x - e0) / (e1 - e0);
        return u + s * (2.0 * t * t);
    }
    if (x < e1) {
        const double t = (x - e1) / (e1 - e0);
        return (1.0 - u) + -s * (2.0 * t * t);
    }
    return 1.0 - u;
}

/// height·μ at their inputs (not NaN) of a small Takagi-Sugeno engine's input terms of kind K,
/// into the memberships: slot_membership's formulas, picked at compile time. Returns the sum of
/// the memberships: NaN when one of them is (or, harmlessly, where +∞ meets −∞). calls = false
/// (the evaluators made for one combination, which then save fewer registers): a Gaussian's
/// exponential outside fast_exp's inline range returns NaN at once, for the caller to run the
/// general small evaluator instead of calling std::exp; a whole Bell has no fast_pow branch.
template <detail::SmallTsTerm::Kind K, bool calls = true>
[[gnu::always_inline]] inline double small_ts_fuzzify(const detail::SmallTsTerm* t, const detail::SmallTsTerm* const end,
                                                      const double* values, double* m,
                                                      const detail::WorkspaceData& w) noexcept {
    using Kind = detail::SmallTsTerm::Kind;
    namespace shapes = eval::shapes;
    double check = 0.0;
    if constexpr (K == Kind::gaussian) {
        // Two terms at a time, gauss_hoisted lane by lane (the same operations, so the same bits).
        eval::Double2 sums = {0.0, 0.0};
        for (; end - t >= 2; t += 2) {
            const eval::Double2 d = eval::Double2{values[t[0].variable], values[t[1].variable]} -
                                    eval::Double2{t[0].p[0], t[1].p[0]};
            const eval::Double2 q = -((d * d) / eval::Double2{t[0].p[1], t[1].p[1]});
            eval::Double2 e;
            if (!eval::fast_exp_pair_nonpositive(q, e)) [[unlikely]] {
                if constexpr (!calls) return nan_value;
                else e = exp_lanes(q);
            }
            const eval::Double2 mu = eval::Double2{t[0].height, t[1].height} * e;
            m[t[0].slot] = mu[0];
            m[t[1].slot] = mu[1];
            sums += mu;
        }
        check = sums[0] + sums[1];
        if constexpr (!calls) {
            if (t != end) {
                // the odd one: gauss_hoisted's operations, fast_exp_nonpositive's range test
                const double d = values[t->variable] - t->p[0];
                const double q = -((d * d) / t->p[1]);
                if (!(q >= -708.0)) [[unlikely]]
                    return nan_value;
                const double mu = t->height * eval::exp_detail::exp_in_range<double, std::uint64_t>(q);
                m[t->slot] = mu;
                check += mu;
            }
            return check;
        }
    }
    if constexpr (K == Kind::bell) {
        // Two terms at a time, bell_fractional lane by lane (the same operations, so the same
        // bits): the two powers' chains of dependent steps side by side.
        eval::Double2 sums = {0.0, 0.0};
        const eval::Double2 one = {1.0, 1.0};
        const eval::Bits2 magnitude = ~std::bit_cast<eval::Bits2>(eval::Double2{-0.0, -0.0});
        for (; end - t >= 2; t += 2) {
            const eval::Double2 q = (eval::Double2{values[t[0].variable], values[t[1].variable]} -
                                     eval::Double2{t[0].p[0], t[1].p[0]}) /
                                    eval::Double2{t[0].p[1], t[1].p[1]};
            const eval::Double2 a = std::bit_cast<eval::Double2>(std::bit_cast<eval::Bits2>(q) & magnitude); // std::abs
            const eval::Double2 e = {t[0].p[2], t[1].p[2]}, e_head = {t[0].p[3], t[1].p[3]};
            eval::Double2 power;
            if (!eval::fast_pow_pair(a, e, e_head, power)) [[unlikely]]
                power = pow_lanes(a, e, e_head);
            const eval::Double2 mu = eval::Double2{t[0].height, t[1].height} * (one / (one + power));
            m[t[0].slot] = mu[0];
            m[t[1].slot] = mu[1];
            sums += mu;
        }
        check = sums[0] + sums[1];
    }
#pragma GCC unroll 2
    for (; t != end; ++t) {
        const double x = values[t->variable];
        const double* const p = t->p;
        double mu;
        if constexpr (K == Kind::triangle) mu = shapes::triangle<true>(model::Triangle{p[0], p[1], p[2]}, x);
        else if constexpr (K == Kind::trapezoid) mu = shapes::trapezoid<true>(model::Trapezoid{p[0], p[1], p[2], p[3]}, x);
        else if constexpr (K == Kind::ramp) mu = shapes::ramp(model::Ramp{p[0], p[1]}, x);
        else if constexpr (K == Kind::gaussian) mu = shapes::gauss_hoisted(x, p[0], p[1]);
        else if constexpr (K == Kind::bell) mu = shapes::bell_fractional(x, p[0], p[1], p[2], p[3]);
        else if constexpr (K == Kind::bell_whole && !calls) {
            // shapes::bell for a whole exponent (compile(): not 0), without its fast_pow branch
            mu = 1.0 / (1.0 + shapes::whole_power(std::abs((x - p[0]) / p[1]), t->whole));
        }
        else if constexpr (K == Kind::bell_whole) mu = shapes::bell(x, p[0], p[1], p[2], t->whole);
        else if constexpr (K == Kind::pi_shape) {
            // Outside (a, d) one half is +0 and the other finite and ≥ 0 (compile()): the product
            // is +0, as on the general path, without computing it. Most terms of a partition are
            // 0 at x.
            mu = x <= p[0] || x >= p[3] ? 0.0 : shapes::pi_left(x, p[0], p[1]) * shapes::pi_right(x, p[2], p[3]);
        }
        else if constexpr (K == Kind::s_z) mu = s_or_z(x, p[0], p[1], p[2], p[3]);
        else mu = shapes::evaluate(*t->shape, x, w.values, {});
        mu = t->height * mu;
        m[t->slot] = mu;
        check += mu;
    }
    return check;
}

struct SmallTsSums {
    double sum = 0.0, weights = 0.0;
};

/// small_ts_fuzzify for one group of terms.
[[gnu::always_inline]] inline double small_ts_fuzzify_group(const detail::SmallTsGroup& g, const double* values, double* m,
                                                            const detail::WorkspaceData& w) noexcept {
    using Kind = detail::SmallTsTerm::Kind;
    const auto* const begin = g.begin;
    const auto* const end = g.end;
    switch (g.kind) {
    case Kind::triangle: return small_ts_fuzzify<Kind::triangle>(begin, end, values, m, w);
    case Kind::trapezoid: return small_ts_fuzzify<Kind::trapezoid>(begin, end, values, m, w);
    case Kind::ramp: return small_ts_fuzzify<Kind::ramp>(begin, end, values, m, w);
    case Kind::gaussian: return small_ts_fuzzify<Kind::gaussian>(begin, end, values, m, w);
    case Kind::bell: return small_ts_fuzzify<Kind::bell>(begin, end, values, m, w);
    case Kind::bell_whole: return small_ts_fuzzify<Kind::bell_whole>(begin, end, values, m, w);
    case Kind::pi_shape: return small_ts_fuzzify<Kind::pi_shape>(begin, end, values, m, w);
    case Kind::s_z: return small_ts_fuzzify<Kind::s_z>(begin, end, values, m, w);
    case Kind::other: return small_ts_fuzzify<Kind::other>(begin, end, values, m, w);
    default: __builtin_unreachable();
    }
}

/// The rules of a small Takagi-Sugeno engine whose rules all have form F and z kind Z:
/// run_flat_block's degrees (no NaN membership here; min(x, x) = x) and defuzzify_output's sums
/// of degree·z, in rule order.
template <detail::SmallTsForm F, detail::SmallTsZ Z>
[[gnu::always_inline]] inline SmallTsSums small_ts_rules(const detail::CompiledData& d, const double* m, const double* values,
                                             double* degrees, double threshold) noexcept {
    using TsForm = detail::SmallTsForm;
    const detail::SmallTsRule* rule = d.small_ts_rules.data();
    const detail::SmallTsRule* const rules_end = rule + d.small_ts_rules.size();
    const std::uint32_t* const leaves = d.rule_leaves.data();
    const bool nan_degrees = d.small_ts_nan_degrees;
    const std::uint32_t dense = d.small_ts_dense;
    double sum = 0.0, weights = 0.0;
#pragma GCC unroll 2
    for (; rule != rules_end; ++rule, ++degrees) {
        const detail::SmallTsRule& r = *rule;
        double v = m[r.leaf[0]];
        if constexpr (F == TsForm::min2) {
            const double x = m[r.leaf[1]];
            v = x < v ? x : v;
        } else if constexpr (F == TsForm::max2) {
            const double x = m[r.leaf[1]];
            v = x > v ? x : v;
        } else if constexpr (F == TsForm::product2 || F == TsForm::product3 || F == TsForm::product4) {
            v *= m[r.leaf[1]];
            if constexpr (F != TsForm::product2) v *= m[r.leaf[2]];
            if constexpr (F == TsForm::product4) v *= m[r.leaf[3]];
        } else if constexpr (F == TsForm::general) {
            v = flat_degree(r.form, m, leaves + r.leaf[0], leaves + r.leaf[1]);
        }
        if constexpr (F == TsForm::general) {
            if (nan_degrees && std::isnan(v)) v = 0.0; // a product of 0 and ∞ (compile() leaves it to this form)
        }
        *degrees = v;
        if (!(v > threshold)) continue;
        // z: the Constant's (finite) value, or shapes::linear's sum in its order.
        double z = r.z0;
        using ZKind = detail::SmallTsZ;
        if constexpr (Z >= ZKind::dense1 && Z <= ZKind::dense8) {
            // z += c[0]·values[0]; z += c[1]·values[1]; … in that order, unrolled
            const double* const c = r.dense;
            constexpr std::size_t count = static_cast<std::size_t>(Z) - static_cast<std::size_t>(ZKind::dense1) + 1;
            [&]<std::size_t... I>(std::index_sequence<I...>) {
                ((z += c[I] * values[I]), ...);
            }(std::make_index_sequence<count>{});
        } else if constexpr (Z == ZKind::dense) {
            const double* const c = r.dense;
            for (std::uint32_t i = 0; i < dense; ++i) z += c[i] * values[i];
        } else if constexpr (Z == detail::SmallTsZ::products) {
            for (const detail::SmallTsProduct* p = r.z_begin; p != r.z_end; ++p) z += p->coefficient * values[p->variable];
        }
        sum += v * z;
        weights += v;
    }
    return {sum, weights};
}

/// small_ts_rules for the engine's form and z kind (all inline: one switch).
[[gnu::always_inline]] inline SmallTsSums small_ts_run_rules(const detail::CompiledData& d, unsigned kernel,
                                                            const double* m, const double* values, double* degrees,
                                                            double threshold) noexcept {
    using F = detail::SmallTsForm;
    using Z = detail::SmallTsZ;
    constexpr unsigned zs = 11; // SmallTsZ values
    switch (kernel) { // form · zs + z
#define FUZZY_SMALL_TS_CASE(form, z)                                                                                    \
    case static_cast<unsigned>(F::form) * zs + static_cast<unsigned>(Z::z):                                            \
        return small_ts_rules<F::form, Z::z>(d, m, values, degrees, threshold);
#define FUZZY_SMALL_TS_CASES(form)                                                                                     \
    FUZZY_SMALL_TS_CASE(form, constant) FUZZY_SMALL_TS_CASE(form, dense1) FUZZY_SMALL_TS_CASE(form, dense2)              \
    FUZZY_SMALL_TS_CASE(form, dense3) FUZZY_SMALL_TS_CASE(form, dense4) FUZZY_SMALL_TS_CASE(form, dense5)              \
    FUZZY_SMALL_TS_CASE(form, dense6) FUZZY_SMALL_TS_CASE(form, dense7) FUZZY_SMALL_TS_CASE(form, dense8)              \
    FUZZY_SMALL_TS_CASE(form, dense) FUZZY_SMALL_TS_CASE(form, products)
        FUZZY_SMALL_TS_CASES(leaf)
        FUZZY_SMALL_TS_CASES(min2)
        FUZZY_SMALL_TS_CASES(max2)
        FUZZY_SMALL_TS_CASES(product2)
        FUZZY_SMALL_TS_CASES(product3)
        FUZZY_SMALL_TS_CASES(product4)
        FUZZY_SMALL_TS_CASES(general)
#undef FUZZY_SMALL_TS_CASES
#undef FUZZY_SMALL_TS_CASE
    default: __builtin_unreachable(); // compile() sets only the kernels above
    }
}

void evaluate_general(const detail::CompiledData& d, detail::WorkspaceData& w, std::span<const double> inputs,
                      std::span<double> outputs) noexcept;

/// A NaN input or membership on the small Takagi-Sugeno path: the general path instead.
[[gnu::noinline, gnu::cold]] void small_ts_fall_back(const detail::CompiledData& d, std::span<const double> inputs,
                                                     std::span<double> outputs, detail::WorkspaceData& w) noexcept {
    w.sparse_last = false;
    evaluate_general(d, w, inputs, outputs);
}

/// The input terms of a small Takagi-Sugeno engine of several kinds, group by group (out of line:
/// its loop would cost the usual engine of one kind registers).
[[gnu::noinline]] double small_ts_fuzzify_groups(const detail::CompiledData& d, const double* values, double* m,
                                                 const detail::WorkspaceData& w) noexcept {
    double check = 0.0;
    for (const auto& g : d.small_ts_groups) check += small_ts_fuzzify_group(g, values, m, w);
    return check;
}

/// The inputs of a small Takagi-Sugeno engine with plain inputs (small_ts_plain_inputs: input i
/// is variable i, no LOCK-RANGE, at least one) into the values. Returns their sum: NaN when an
/// input is (or, harmlessly, when +∞ meets −∞), finite only when all are.
[[gnu::always_inline]] inline double small_ts_copy_inputs(double* values, std::span<const double> inputs) noexcept {
    const double* const in = inputs.data();
    const std::size_t n = inputs.size();
    if (n == 1) {
        values[0] = in[0];
        return in[0];
    }
    // Two at a time: the last two, then from the first (overlapping the last two when n is odd:
    // an input counted twice does not change the tests on the sum).
    eval::Double2 sums;
    std::memcpy(&sums, in + n - 2, sizeof sums);
    std::memcpy(values + n - 2, &sums, sizeof sums);
    for (std::size_t i = 0; i + 2 < n; i += 2) {
        eval::Double2 x;
        std::memcpy(&x, in + i, sizeof x);
        std::memcpy(values + i, &x, sizeof x);
        sums += x;
    }
    return sums[0] + sums[1];
}

/// The output of a small Takagi-Sugeno engine from its sums: defuzzify_output's weighted
/// average or sum, then settle, into the output's variable, the outputs and previous.
[[gnu::always_inline]] inline void small_ts_finish(const detail::CompiledData& d, std::span<double> outputs,
                                                   detail::WorkspaceData& w, SmallTsSums sums) noexcept {
    const auto& out = d.small_ts_output;
    // Some rule fired exactly when weights > 0 (each adds a degree above the threshold ≥ 0).
    double value = nan_value;
    if (sums.weights > 0.0) value = d.small_ts_sum ? sums.sum : sums.sum / sums.weights;
    value = settle(out, value, w.previous[0]);
    w.values[out.variable] = value;
    outputs[0] = value;
    w.previous[0] = value;
    w.sparse_last = true;
}

/// The small Takagi-Sugeno evaluator (CompiledData::small_ts): the general path's values for one
/// flat block and one weighted output, with the rules' degree·z summed as they run, in rule order
/// (the order of the general path's activated array, so the sums are bit-identical). The input
/// terms are computed kind by kind, the rules by a loop made for their one form. Memberships and
/// rule degrees are written as there; the activated array is not (inspect.cpp rebuilds it from
/// the rule degrees, sparse_last). On a NaN input or membership it runs the general path instead,
/// before writing any output. (The parameters in evaluate()'s order: its tail call moves no
/// registers.)
[[gnu::noinline]] void evaluate_small_ts(const detail::CompiledData& d, std::span<const double> inputs,
                                         std::span<double> outputs, detail::WorkspaceData& w) noexcept {
    double* const values = w.values.data();
    unsigned kernel = d.small_ts_kernel;
    if (d.small_ts_plain_inputs) {
        const double check = small_ts_copy_inputs(values, inputs);
        if (std::isnan(check)) return small_ts_fall_back(d, inputs, outputs, w);
        if (d.small_ts_finite_kernel != kernel && std::isfinite(check)) kernel = d.small_ts_finite_kernel;
    } else if (!store_inputs(d, values, inputs)) {
        return small_ts_fall_back(d, inputs, outputs, w);
    }
    // As the general path leaves it while the rules run, when a Linear reads it.
    if (d.small_ts_reads_output) values[model::index(d.outputs[0].variable)] = nan_value;
    double* const m = w.memberships.data();
    // The usual engine: one kind of input term, one loop (no group loop around it).
    const double check = d.small_ts_one_group ? small_ts_fuzzify_group(d.small_ts_group, values, m, w)
                                              : small_ts_fuzzify_groups(d, values, m, w);
    if (std::isnan(check)) return small_ts_fall_back(d, inputs, outputs, w);
    small_ts_finish(d, outputs, w,
                    small_ts_run_rules(d, kernel, m, values, w.rule_degrees.data(), d.small_ts_threshold));
}

/// evaluate_small_ts made for the engines of combination small_ts_fixed_kernels[I]
/// (CompiledData::small_ts_fixed): plain inputs, an output that no term reads, the one or two
/// groups of input terms and the rule loop picked at compile time. The same operations in the
/// same order, so the same bits.
template <std::size_t I>
[[gnu::noinline]] void evaluate_small_ts_fixed(const detail::CompiledData& d, std::span<const double> inputs,
                                               std::span<double> outputs, detail::WorkspaceData& w) noexcept {
    constexpr detail::SmallTsFixed k = detail::small_ts_fixed_kernels[I];
    double* const values = w.values.data();
    const double inputs_check = small_ts_copy_inputs(values, inputs);
    if (std::isnan(inputs_check)) return small_ts_fall_back(d, inputs, outputs, w);
    double* const m = w.memberships.data();
    const detail::SmallTsGroup& first = d.small_ts_group;
    const detail::SmallTsGroup& second = d.small_ts_second_group;
    // (a group holds one term at least: no test for an empty loop)
    if (first.begin == first.end || (k.groups == 2 && second.begin == second.end)) __builtin_unreachable();
    double check = small_ts_fuzzify<k.first, false>(first.begin, first.end, values, m, w);
    if constexpr (k.groups == 2) check += small_ts_fuzzify<k.second, false>(second.begin, second.end, values, m, w);
    if (std::isnan(check)) {
        // A Gaussian's exponential outside the inline range (or a NaN membership): the general version.
        if constexpr (k.first == detail::SmallTsTerm::Kind::gaussian ||
                      (k.groups == 2 && k.second == detail::SmallTsTerm::Kind::gaussian))
            return evaluate_small_ts(d, inputs, outputs, w);
        return small_ts_fall_back(d, inputs, outputs, w);
    }
    double* const degrees = w.rule_degrees.data();
    const double threshold = d.small_ts_threshold;
    if constexpr (k.finite_z != k.z) {
        if (std::isfinite(inputs_check))
            return small_ts_finish(d, outputs, w, small_ts_rules<k.form, k.finite_z>(d, m, values, degrees, threshold));
    }
    small_ts_finish(d, outputs, w, small_ts_rules<k.form, k.z>(d, m, values, degrees, threshold));
}

/// By CompiledData::small_ts_fixed: evaluate_small_ts, then one evaluate_small_ts_fixed per
/// combination.
template <std::size_t... I>
constexpr auto small_ts_evaluator_table(std::index_sequence<I...>) noexcept {
    return std::array<detail::SmallTsEvaluator, sizeof...(I) + 1>{&evaluate_small_ts, &evaluate_small_ts_fixed<I>...};
}
constexpr auto small_ts_evaluators =
    small_ts_evaluator_table(std::make_index_sequence<std::size(detail::small_ts_fixed_kernels)>{});

/// The general path: every engine.
[[gnu::noinline]] void evaluate_general(const detail::CompiledData& d, detail::WorkspaceData& w, std::span<const double> inputs,
                                        std::span<double> outputs) noexcept {

    for (std::size_t i = 0; i < d.input_variables.size(); ++i) {
        double x = inputs[i];
        const auto& lock = d.input_locks[i];
        if (lock.on && !std::isnan(x)) x = std::clamp(x, lock.low, lock.high);
        w.values[d.input_variables[i]] = x;
    }
    for (const auto& out : d.outputs) w.values[model::index(out.variable)] = nan_value;
    if (!d.bound_term_slot.empty()) bind_parameters(d, w);
    w.nan_membership = false;
    for (const auto v : d.fuzzified_variables) fuzzify(d, w, v);
    // Usually one output: a store, not a memset call (which the loop compiled to).
    if (w.activated_count.size() == 1) w.activated_count[0] = 0;
    else std::fill(w.activated_count.begin(), w.activated_count.end(), 0u);

    const double threshold = d.fire_threshold();
    std::size_t rule_index = 0;
    for (const auto& block : d.blocks) {
        if (block.flat && block.enabled) {
            run_flat_block(d, w, block, threshold);
            rule_index += block.rule_end - block.rule_begin;
            for (const auto o : block.finished_outputs) finish_output(d, w, o);
            continue;
        }
        for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r, ++rule_index) {
            const auto& rule = d.rules[r];
            double degree = block.enabled ? run_rule(d, w, rule) : 0.0;
            if (std::isnan(degree)) degree = 0.0;
            w.rule_degrees[rule_index] = degree;
            if (rule.simple) {
                // Written always, counted when it fires: no branch on the degree.
                const auto& cons = d.consequents[rule.consequent_begin];
                const auto slot = d.outputs[cons.output].activated_begin + w.activated_count[cons.output];
                w.activated_term[slot] = cons.term;
                w.activated_degree[slot] = degree;
                w.activated_count[cons.output] += degree > threshold ? 1u : 0u;
                continue;
            }
            double fired = degree * rule.weight;
            if (rule.weight_variable != no_index) fired *= std::clamp(w.values[rule.weight_variable], 0.0, 1.0);
            if (!(fired > threshold)) continue;
            // fuzzylite applies each conclusion's hedges to the rule's running degree, so they carry
            // over to the conclusions after it (its corpus datasets depend on it); the other
            // dialects hedge each conclusion alone.
            double running = fired;
            for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
                const auto& cons = d.consequents[c];
                double hedged = d.fuzzylite_thresholds ? running : fired;
                for (std::uint32_t h = cons.hedge_end; h > cons.hedge_begin; --h)
                    hedged = eval::hedge(d.hedges[h - 1], hedged);
                running = hedged;
                double level = hedged * cons.weight;
                if (cons.weight_variable != no_index) level *= std::clamp(w.values[cons.weight_variable], 0.0, 1.0);
                const auto& out = d.outputs[cons.output];
                const auto slot = out.activated_begin + w.activated_count[cons.output]++;
                w.activated_term[slot] = cons.term;
                w.activated_degree[slot] = level;
            }
        }
        for (const auto o : block.finished_outputs) finish_output(d, w, o);
    }
    for (const auto o : d.unwritten_outputs) finish_output(d, w, o);
    for (std::uint32_t o = 0; o < d.outputs.size(); ++o) {
        outputs[o] = w.values[model::index(d.outputs[o].variable)];
        w.previous[o] = outputs[o];
    }
}

[[gnu::noinline]] void evaluate_sparse_or_general(const detail::CompiledData& d, detail::WorkspaceData& w,
                                                  std::span<const double> inputs, std::span<double> outputs) noexcept {
    if (evaluate_sparse(d, w, inputs, outputs)) return;
    w.sparse_clean = false;
    w.sparse_last = false;
    evaluate_general(d, w, inputs, outputs);
}

#include "eval/evaluate_weighted.inc"

} // namespace

detail::SmallTsEvaluator detail::small_ts_evaluator(std::uint8_t fixed) noexcept {
    return fixed < small_ts_evaluators.size() ? small_ts_evaluators[fixed] : &evaluate_small_ts;
}

void detail::evaluate_table_fallback(const CompiledData& d, WorkspaceData& w, std::span<const double> inputs,
                                     std::span<double> outputs) noexcept {
    w.table_clean = false;
    w.sparse_last = false;
    evaluate_general(d, w, inputs, outputs);
}

void evaluate(const CompiledEngine& engine, std::span<const double> inputs, std::span<double> outputs,
              Workspace& workspace) noexcept {
    const auto& d = engine.data();
    auto& w = workspace.data();
    assert(w.owner == &d);
    assert(inputs.size() == d.input_variables.size() && outputs.size() == d.outputs.size());
    // Tail calls: no frame here. The fast paths fall back to the general path themselves.
    if (d.table) return detail::evaluate_table(d, inputs, outputs, w);
    if (d.small_ts) return d.small_ts_evaluate(d, inputs, outputs, w);
    if (d.sparse) return evaluate_sparse_or_general(d, w, inputs, outputs);
    if (d.weighted) {
        if (d.weighted_inverse) {
            if (!d.weighted_inverse_leaves.empty()) return evaluate_inverse_leaves(d, inputs, outputs, w);
            return evaluate_weighted<true>(d, inputs, outputs, w);
        }
        return evaluate_weighted<false>(d, inputs, outputs, w);
    }
    evaluate_general(d, w, inputs, outputs);
}

} // namespace fuzzy
