// SPDX-License-Identifier: MIT
#include "eval/evaluate_table.hpp"

#include "eval/defuzzify_pl.hpp"
#include "eval/shapes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace fuzzy::detail {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

constexpr std::uint32_t max_dims = table_max_dims;

/// The number of breaks ≤ x: a branch-free binary search over the 2^levels − 1 entries (the
/// breaks, then NaN, which no x is ≥).
[[gnu::always_inline]] inline std::uint32_t locate(const double* breaks, std::uint32_t levels, double x) noexcept {
    std::uint32_t k = 0;
    for (std::uint32_t step = (std::uint32_t{1} << levels) >> 1; step != 0; step >>= 1)
        k += x >= breaks[k + step - 1] ? step : 0u;
    return k;
}

/// A MAX rule's degree: MAX of its leaves, in order (flat_degree of evaluate.cpp).
[[gnu::always_inline]] inline double maximum_degree(const double* m, const std::uint32_t* leaf, const std::uint32_t* end) noexcept {
    double v = m[*leaf++];
    for (; leaf != end; ++leaf) {
        const double x = m[*leaf];
        v = x > v ? x : v;
    }
    return v;
}

/// μ(x) of an evaluated piece (x not NaN): a Gaussian's or Bell's formula from the piece
/// (curved_membership's of evaluate.cpp, bit for bit), else shapes::evaluate of the term.
[[gnu::always_inline]] inline double curved_or_other(const TablePiece& p, const Term* terms, double x,
                                                     const WorkspaceData& w) noexcept {
    using Kind = TablePiece::Kind;
    if (p.kind == Kind::gaussian) return eval::shapes::gauss_hoisted(x, p.x0, p.dx);
    if (p.kind == Kind::bell) return eval::shapes::bell_fractional(x, p.x0, p.dx, p.dy, p.value);
    if (p.kind == Kind::bell_whole) return eval::shapes::bell(x, p.x0, p.dx, p.dy, static_cast<unsigned>(p.value));
    return eval::shapes::evaluate(terms[p.slot].shape, x, w.values, {});
}

/// The exponent shapes::gauss_hoisted passes to fast_exp_nonpositive, for a Gaussian piece.
[[gnu::always_inline]] inline double gauss_exponent(const TablePiece& p, double x) noexcept {
    const double d = x - p.x0;
    return -((d * d) / p.dx);
}

/// height·μ of a linear piece (finite: finite parameters, x inside a bounded interval).
[[gnu::always_inline]] inline double linear_piece(const TablePiece& p, double x) noexcept {
    return p.height * (p.value + (p.dy * (x - p.x0)) / p.dx);
}

/// The memberships of the pieces [piece, last) of an input, the first not constant or linear.
/// False when one is NaN or ∞ (a degree could become NaN): then the general path, which
/// rewrites every membership.
[[gnu::noinline]] bool curved_pieces(const TablePiece* piece, const TablePiece* last, const Term* terms, double x,
                                     const WorkspaceData& w, double* m) noexcept {
    for (; piece != last; ++piece) {
        const TablePiece& p = *piece;
        switch (p.kind) {
        case TablePiece::Kind::constant: m[p.slot] = p.value; break;
        case TablePiece::Kind::linear: m[p.slot] = linear_piece(p, x); break;
        default:
            const double mu = p.height * curved_or_other(p, terms, x, w);
            if (!(std::abs(mu) <= std::numeric_limits<double>::max())) return false;
            m[p.slot] = mu;
        }
    }
    return true;
}

} // namespace

namespace {

/// The evaluator; with_sums: the engine has Takagi-Sugeno outputs (kept out of the Mamdani-only
/// code, where the branch alone cost 5 % on the pitch controller); gaussians: it has Gaussian
/// pieces, computed in the loop over the pieces (else out of line, as the other curved ones).
template <bool with_sums, bool gaussians>
void run_table(const CompiledData& d, std::span<const double> inputs, std::span<double> outputs, WorkspaceData& w) noexcept {
    double* const values = w.values.data();
    // Per input: clamp (LOCK-RANGE), then the memberships of the terms of its interval; those of
    // the last interval cleared. A NaN input returns before any output is written.
    double* const m = w.memberships.data();
    const bool clean = w.table_clean;
    const TablePiece* const pieces = d.table_pieces.data();
    const TableCandidate* const candidates = d.table_candidates.data();
    const std::uint32_t* const lists = d.table_lists.data();
    WorkspaceData::Range* const ranges = w.table_range.data();
    const Term* const terms = d.terms.data();
    WorkspaceData::Range* range = ranges;
    for (const TableVariable& tv : d.table_variables) {
        double x = inputs[tv.input];
        if (std::isnan(x)) return evaluate_table_fallback(d, w, inputs, outputs);
        if (tv.lock_on) x = std::clamp(x, tv.lock_low, tv.lock_high);
        values[tv.variable] = x;
        const double* const breaks = d.table_breaks.data() + tv.break_begin;
        std::uint32_t k = locate(breaks, tv.levels, x);
        if (x == (breaks - 1)[k]) k = tv.break_count + 1; // at a break: every term (breaks[-1] is NaN)
        const std::uint32_t* const offsets = lists + tv.list_begin;
        if (!clean) {
            std::fill(m + tv.slot_begin, m + tv.slot_end, 0.0);
        } else if (const std::uint32_t previous = range->list; previous != k) {
            for (const TableCandidate* c = range->begin; c != range->end; ++c) m[c->slot] = 0.0;
        }
        const std::uint32_t begin = offsets[k], end = offsets[k + 1];
        range->begin = candidates + begin;
        range->end = candidates + end;
        range->list = k;
        ++range;
        for (const TablePiece *piece = pieces + begin, *const last = pieces + end; piece != last; ++piece) {
            const TablePiece& p = *piece;
            double mu;
            if (p.kind == TablePiece::Kind::constant) {
                mu = p.value;
            } else if (p.kind == TablePiece::Kind::linear) {
                mu = linear_piece(p, x);
            } else if (double e; gaussians && p.kind == TablePiece::Kind::gaussian &&
                                 eval::fast_exp_nonpositive_inline(gauss_exponent(p, x), e) &&
                                 std::abs(p.height * e) <= std::numeric_limits<double>::max()) {
                // shapes::gauss_hoisted when it needs no call; else (and for a height of ∞) below.
                mu = p.height * e;
            } else {
                // The rest of the list out of line: no call in this loop, no registers moved
                // around it.
                if (!curved_pieces(piece, last, terms, x, w, m)) return evaluate_table_fallback(d, w, inputs, outputs);
                break;
            }
            m[p.slot] = mu;
        }
    }

    // Rule degrees: the last evaluation's back to 0, then the rules of the non-zero combinations.
    double* const degrees = w.rule_degrees.data();
    std::uint32_t* const written = w.table_written.data();
    clear_rule_degrees(w.rule_degrees, clean, written, w.table_written_count);
    std::uint32_t written_count = 0;
    const double threshold = d.table_threshold;
    double* const best = w.table_best.data();
    std::uint64_t* const touched = w.table_touched.data();
    double* const sums = w.table_sum.data();
    double* const weights = w.table_weights.data();
    const TableRule* const rules = d.table_rules.data();
    const TableConclusion* const conclusions = d.table_conclusions.data();
    // v is finite (finite memberships: MIN and MAX are, a product may overflow to ∞ but a NaN
    // needs an ∞ factor).
    const auto fire = [&](std::uint32_t rule, double v) {
        degrees[rule] = v;
        if (!(v > threshold)) return;
        const TableRule& r = rules[rule];
        const auto accumulate = [&](const TableConclusion& tc) {
            touched[tc.output] |= tc.bit;
            if (!with_sums || tc.z_kind == SparseConsequent::Z::none) {
                // best is 0 at rest and v > 0: MAX from 0 is the general path's MAX from −1.
                double& b = best[tc.term_slot];
                b = v > b ? v : b;
                return;
            }
            // defuzzify_output's Takagi-Sugeno sums, in rule order (compile.cpp checks the order).
            const double z = tc.z_kind == SparseConsequent::Z::linear
                                 ? eval::shapes::linear(*std::get_if<model::Linear>(&terms[tc.term_slot].shape), w.values)
                                 : tc.z;
            sums[tc.output] += v * z;
            weights[tc.output] += v;
        };
        accumulate(r.first);
        for (std::uint32_t c = r.extra_begin; c < r.extra_end; ++c) accumulate(conclusions[c]);
    };
    const std::uint32_t* const cells = d.table_cells.data();
    const TableDim* const all_dims = d.table_dims.data();
    for (const TableGroup& g : d.table_groups) {
        const std::uint32_t* const group_cells = cells + g.cell_begin;
        if (g.dim_count == 1) {
            const WorkspaceData::Range r0 = ranges[g.variable0];
            for (const TableCandidate* c = r0.begin; c != r0.end; ++c) {
                const TableCandidate& p = *c;
                const std::uint32_t rule = group_cells[p.term]; // the last stride is 1
                if (rule == no_index) continue;
                written[written_count++] = rule;
                fire(rule, m[p.slot]);
            }
            continue;
        }
        if (g.dim_count == 2) {
            const WorkspaceData::Range r0 = ranges[g.variable0], r1 = ranges[g.variable1];
            const std::uint32_t stride0 = g.stride0;
            // One loop per form: the test out of the loop, a register freed in it.
            const auto walk = [&](auto product) {
                for (const TableCandidate* p0 = r0.begin; p0 != r0.end; ++p0) {
                    const double m0 = m[p0->slot];
                    const std::uint32_t* const row = group_cells + p0->term * stride0;
                    for (const TableCandidate* p1 = r1.begin; p1 != r1.end; ++p1) {
                        const std::uint32_t rule = row[p1->term];
                        if (rule == no_index) continue;
                        // flat_degree's MIN and PROD of two leaves, in leaf order.
                        const double x = m[p1->slot];
                        const double v = product ? m0 * x : (x < m0 ? x : m0);
                        written[written_count++] = rule;
                        fire(rule, v);
                    }
                }
            };
            if (g.form == Rule::Form::product) walk(std::true_type{});
            else walk(std::false_type{});
            continue;
        }
        // More inputs: an odometer over the lists, the degree built up leaf by leaf.
        const TableDim* const dims = all_dims + g.dim_begin;
        const std::uint32_t n = g.dim_count;
        const TableCandidate *begin[max_dims], *end[max_dims], *pos[max_dims];
        std::uint32_t offset[max_dims];
        double prefix[max_dims];
        bool empty = false;
        for (std::uint32_t j = 0; j < n; ++j) {
            begin[j] = ranges[dims[j].variable].begin;
            end[j] = ranges[dims[j].variable].end;
            pos[j] = begin[j];
            empty |= begin[j] == end[j];
        }
        if (empty) continue;
        const bool product = g.form == Rule::Form::product;
        std::uint32_t j = 0;
        for (;;) {
            for (; j < n; ++j) {
                const TableCandidate& p = *pos[j];
                const double x = m[p.slot];
                const std::uint32_t off = p.term * dims[j].stride;
                if (j == 0) {
                    prefix[0] = x;
                    offset[0] = off;
                } else {
                    const double v = prefix[j - 1];
                    prefix[j] = product ? v * x : (x < v ? x : v);
                    offset[j] = offset[j - 1] + off;
                }
            }
            const std::uint32_t rule = group_cells[offset[n - 1]];
            if (rule != no_index) {
                written[written_count++] = rule;
                // ((∞·0)·…): NaN is 0, as on the general path.
                const double v = prefix[n - 1];
                fire(rule, std::isnan(v) ? 0.0 : v);
            }
            // The next combination: the last list moves fastest.
            bool done = false;
            j = n - 1;
            while (!done && ++pos[j] == end[j]) {
                pos[j] = begin[j];
                if (j == 0) done = true;
                else --j;
            }
            if (done) break;
        }
    }
    w.table_written_count = written_count;
    // MAX rules: every time (their degrees are rewritten, never cleared).
    const std::uint32_t* const leaves = d.rule_leaves.data();
    for (const std::uint32_t r : d.table_always) {
        const Rule& rule = d.rules[r];
        fire(r, maximum_degree(m, leaves + rule.leaf_begin, leaves + rule.leaf_end));
    }

    // Outputs: eval::pl over the fired terms in term order (defuzzify_best of evaluate.cpp), then
    // settle() of evaluate.cpp: NaN becomes the previous value (NC) or DEFAULT, then LOCK-RANGE.
    const eval::pl::Input* const pl_inputs = d.table_pl_inputs.data();
    eval::pl::Input* const list = w.pl_inputs.data();
    std::size_t o = 0;
    for (const Output& out : d.outputs) {
        std::uint64_t mask = touched[o];
        touched[o] = 0;
        double value = nan_value;
        if (const auto kind = d.table_outputs[o].kind; with_sums && kind != SparseOutput::Kind::maximum) {
            if (mask != 0 && out.enabled)
                value = kind == SparseOutput::Kind::weighted_sum ? sums[o] : (weights[o] == 0.0 ? nan_value : sums[o] / weights[o]);
            sums[o] = 0.0;
            weights[o] = 0.0;
        } else if (mask != 0 && out.pl_partition) {
            // defuzzify_best's partition (evaluate.cpp): every fired term has area.
            eval::pl::Partition partition;
            std::uint32_t previous_slot = no_index;
            double previous_degree = 0.0;
            for (; mask != 0; mask &= mask - 1) {
                const std::uint32_t slot = out.term_begin + static_cast<std::uint32_t>(std::countr_zero(mask));
                const Term& term = terms[slot];
                const double degree = best[slot];
                best[slot] = 0.0;
                if (term.pl_overlaps_previous && previous_slot + 1 == slot)
                    partition.add_overlap(terms[previous_slot].pl_form, previous_degree, term.pl_form, degree, out.activation);
                partition.add(term.pl_form, degree, out.activation);
                previous_slot = slot;
                previous_degree = degree;
            }
            if (out.enabled) value = partition.centroid();
        } else if (mask != 0) {
            std::size_t n = 0;
            for (; mask != 0; mask &= mask - 1) {
                const std::uint32_t slot = out.term_begin + static_cast<std::uint32_t>(std::countr_zero(mask));
                list[n] = pl_inputs[slot];
                list[n].degree = best[slot];
                best[slot] = 0.0;
                ++n;
            }
            // At most 64 terms, eval::pl::max_lines: no overflow.
            if (out.enabled) value = eval::pl::defuzzify(out.defuzzifier, std::span<eval::pl::Input>(list, n), out.activation);
        }
        const double previous = w.previous[o];
        if (std::isnan(value)) value = (out.no_change && !std::isnan(previous)) ? previous : out.default_value;
        if (out.lock_range && !std::isnan(value)) value = std::clamp(value, out.low, out.high);
        values[model::index(out.variable)] = value;
        outputs[o] = value;
        w.previous[o] = value;
        ++o;
    }
    w.table_clean = true;
    w.sparse_last = true;
}

} // namespace

void evaluate_table(const CompiledData& d, std::span<const double> inputs, std::span<double> outputs,
                    WorkspaceData& w) noexcept {
    // Gaussian pieces inline only where there are some: their exponential costs the others'
    // loop registers.
    if (d.table_sums) {
        if (d.table_gaussians) run_table<true, true>(d, inputs, outputs, w);
        else run_table<true, false>(d, inputs, outputs, w);
    } else if (d.table_gaussians) {
        run_table<false, true>(d, inputs, outputs, w);
    } else {
        run_table<false, false>(d, inputs, outputs, w);
    }
}

} // namespace fuzzy::detail
