// SPDX-License-Identifier: MIT
#include "compile/compiled_data.hpp"
#include "eval/crisp.hpp"
#include "eval/kernels.hpp"
#include "eval/shapes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>
#include <stdexcept>

namespace fuzzy {

using detail::no_index;
using model::index;

CompiledEngine::CompiledEngine(std::shared_ptr<const detail::CompiledData> data) : data_(std::move(data)) {}
CompiledEngine::~CompiledEngine() = default;

const std::string& CompiledEngine::name() const noexcept { return data_->model.name; }
std::size_t CompiledEngine::input_count() const noexcept { return data_->input_names.size(); }
std::size_t CompiledEngine::output_count() const noexcept { return data_->output_names.size(); }
const std::string& CompiledEngine::input_name(std::size_t i) const { return data_->input_names.at(i); }
const std::string& CompiledEngine::output_name(std::size_t i) const { return data_->output_names.at(i); }
const model::Engine& CompiledEngine::model() const noexcept { return data_->model; }

std::optional<std::size_t> CompiledEngine::find_input(std::string_view name) const noexcept {
    const auto& names = data_->input_names;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
}

std::optional<std::size_t> CompiledEngine::find_output(std::string_view name) const noexcept {
    const auto& names = data_->output_names;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
}

namespace {

std::uint32_t u32(std::size_t n) { return static_cast<std::uint32_t>(n); }

class Lowering {
public:
    Lowering(const model::Engine& engine, const CompileOptions& options)
        : engine_(engine), options_(options), data_(std::make_shared<detail::CompiledData>()) {}

    std::shared_ptr<detail::CompiledData> run() {
        auto& d = *data_;
        d.model = engine_;
        d.fuzzylite_thresholds = engine_.dialect == model::Dialect::fuzzylite;
        lower_variables();
        find_last_writers();
        for (std::size_t b = 0; b < engine_.blocks.size(); ++b) lower_block(b);
        size_outputs();
        // The rule-table evaluator first (it takes engines with a piecewise-linear Mamdani output),
        // then the small Takagi-Sugeno one: on the engines both it and the sparse one take it is the
        // faster (it computes every membership, but has no interval search or bookkeeping;
        // docs/performance.md), unless the sparse one is asked for.
        if (options_.rule_table_evaluation != CompileOptions::RuleTable::never) lower_table();
        if (options_.small_takagi_sugeno && !d.table && options_.sparse_evaluation != CompileOptions::Sparse::always) lower_small_ts();
        if (options_.sparse_evaluation != CompileOptions::Sparse::never && !d.table && !d.small_ts) lower_sparse();
        if (options_.weighted_outputs && !d.table && !d.sparse && !d.small_ts) lower_weighted();
        return data_;
    }

private:
    void lower_variables() {
        auto& d = *data_;
        d.term_base.resize(engine_.variables.size());
        d.output_of_variable.assign(engine_.variables.size(), no_index);
        for (std::size_t v = 0; v < engine_.variables.size(); ++v) {
            const auto& var = engine_.variables[v];
            d.term_base[v] = u32(d.terms.size());
            for (const auto& t : var.terms) {
                detail::Term term;
                term.shape = t.shape;
                term.height = t.height;
                term.bound = !t.bindings.empty();
                if (!term.bound) {
                    using Kind = detail::Term::Kind;
                    if (const auto* tri = std::get_if<model::Triangle>(&t.shape)) {
                        term.kind = Kind::triangle;
                        term.p[0] = tri->a; term.p[1] = tri->b; term.p[2] = tri->c;
                    } else if (const auto* trap = std::get_if<model::Trapezoid>(&t.shape)) {
                        term.kind = Kind::trapezoid;
                        term.p[0] = trap->a; term.p[1] = trap->b; term.p[2] = trap->c; term.p[3] = trap->d;
                    } else if (const auto* c = std::get_if<model::Constant>(&t.shape)) {
                        term.kind = Kind::constant;
                        term.p[0] = c->value;
                    } else if (std::holds_alternative<model::Points>(t.shape)) {
                        term.kind = Kind::points;
                    } else if (std::holds_alternative<model::Linear>(t.shape)) {
                        term.kind = Kind::linear;
                    } else if (const auto* s = std::get_if<model::Singleton>(&t.shape)) {
                        term.kind = Kind::singleton;
                        term.p[0] = s->x;
                    } else if (const auto* b = std::get_if<model::Bell>(&t.shape)) {
                        term.kind = Kind::bell;
                        term.p[0] = b->center; term.p[1] = b->width; term.p[2] = 2.0 * b->slope;
                        term.p[3] = eval::shapes::bell_whole_exponent(b->slope);
                    } else if (const auto* g = std::get_if<model::Gaussian>(&t.shape)) {
                        term.kind = Kind::gaussian;
                        term.p[0] = g->mean; term.p[1] = g->sd;
                    }
                    if (const auto* f = std::get_if<model::Function>(&t.shape)) {
                        term.checked_function = eval::expression::checked(f->expr, engine_.variables.size());
                        if (term.checked_function) {
                            // The crisp value reads the membership argument as NaN.
                            const auto steps = eval::expression::compile_steps(f->expr, eval::shapes::nan);
                            term.tape_begin = u32(d.tape_steps.size());
                            d.tape_steps.insert(d.tape_steps.end(), steps.begin(), steps.end());
                        }
                    }
                }
                if (term.bound) {
                    term.bound_index = u32(d.bound_term_slot.size());
                    d.bound_term_slot.push_back(u32(d.terms.size()));
                    d.binding_begin.push_back(u32(d.bindings.size()));
                    d.bindings.insert(d.bindings.end(), t.bindings.begin(), t.bindings.end());
                }
                d.terms.push_back(std::move(term));
            }
            if (var.kind == model::VariableKind::input) d.fuzzified_variables.push_back(u32(v));
        }
        d.binding_begin.push_back(u32(d.bindings.size()));
        d.term_base.push_back(u32(d.terms.size()));
        for (const auto id : engine_.inputs) {
            d.input_variables.push_back(index(id));
            const auto& in = engine_.variable(id);
            d.input_locks.push_back({in.range_low, in.range_high, in.lock_range});
            d.input_names.push_back(engine_.variable(id).name);
        }
        for (const auto id : engine_.outputs) {
            const auto& var = engine_.variable(id);
            d.output_of_variable[index(id)] = u32(d.outputs.size());
            d.output_names.push_back(var.name);
            detail::Output out;
            out.variable = id;
            out.defuzzifier = var.defuzzifier;
            out.resolution = options_.resolution != 0 ? options_.resolution : var.resolution;
            out.low = var.range_low;
            out.high = var.range_high;
            out.default_value = var.default_value;
            out.no_change = var.no_change;
            out.lock_range = var.lock_range;
            out.enabled = var.enabled;
            out.term_begin = d.term_base[index(id)];
            out.term_end = out.term_begin + u32(var.terms.size());
            if (!model::is_integral(var.defuzzifier)) {
                out.tsukamoto = !var.terms.empty() && std::all_of(var.terms.begin(), var.terms.end(), [](const model::Term& t) {
                    return model::is_monotonic(t.shape);
                });
                out.merge_singletons = engine_.dialect == model::Dialect::jfuzzylogic &&
                                       var.defuzzifier == model::Defuzzifier::weighted_average;
            }
            d.outputs.push_back(out);
        }
    }

    void find_last_writers() {
        last_writer_.assign(data_->outputs.size(), no_index);
        first_writer_.assign(data_->outputs.size(), no_index);
        for (std::size_t b = 0; b < engine_.blocks.size(); ++b) {
            for (const auto& rule : engine_.blocks[b].rules) {
                for (const auto& c : rule.consequents) {
                    const auto o = data_->output_of_variable[index(c.variable)];
                    if (o == no_index) continue;
                    last_writer_[o] = u32(b);
                    if (first_writer_[o] == no_index) first_writer_[o] = u32(b);
                }
            }
        }
    }

    std::uint32_t push(detail::Node node) {
        data_->nodes.push_back(node);
        return u32(data_->nodes.size() - 1);
    }

    std::uint32_t wrap_hedges(std::uint32_t node, const std::vector<model::Hedge>& hedges) {
        // `very somewhat t` is very(somewhat(t)): apply the innermost (last written) first.
        for (auto it = hedges.rbegin(); it != hedges.rend(); ++it)
            node = push({detail::Node::Op::hedge, static_cast<std::uint8_t>(*it), node, 0});
        return node;
    }

    void lower_block(std::size_t b) {
        auto& d = *data_;
        const auto& block = engine_.blocks[b];
        detail::Block out;
        out.rule_begin = u32(d.rules.size());
        out.activation = block.activation;
        out.enabled = block.enabled;
        for (const auto& rule : block.rules) {
            detail::Rule r;
            r.node_begin = u32(d.nodes.size());
            std::vector<std::uint32_t> at(rule.nodes.size());
            for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
                const auto& n = rule.nodes[i];
                using K = model::ConditionNode::Kind;
                using Op = detail::Node::Op;
                switch (n.kind) {
                case K::proposition: {
                    const auto v = index(n.variable);
                    const auto o = d.output_of_variable[v];
                    std::uint32_t leaf;
                    // An output read by rules: fuzzylite reads the degree its term has reached in
                    // the output's activated set so far; otherwise an output finished by an earlier
                    // block is read as its crisp value through its terms.
                    if (o != no_index && (d.fuzzylite_thresholds || last_writer_[o] == no_index || last_writer_[o] >= b)) {
                        leaf = push({Op::output_degree, 0, o, index(n.term)});
                    } else {
                        if (o != no_index) crisp_feedback_.push_back(o);
                        leaf = push({Op::membership, 0, d.term_base[v] + index(n.term), 0});
                    }
                    at[i] = wrap_hedges(leaf, n.hedges);
                    break;
                }
                case K::degree: at[i] = push({Op::variable_degree, 0, index(n.variable), 0}); break;
                case K::negation: at[i] = push({Op::negate, 0, at[n.a], 0}); break;
                case K::conjunction:
                    at[i] = push({Op::t_norm, static_cast<std::uint8_t>(block.conjunction), at[n.a], at[n.b]});
                    break;
                case K::disjunction:
                    at[i] = push({Op::s_norm, static_cast<std::uint8_t>(block.disjunction), at[n.a], at[n.b]});
                    break;
                }
            }
            r.node_end = u32(d.nodes.size());
            if (r.node_end == r.node_begin) throw std::logic_error("fuzzy::compile: rule without antecedent");
            // The root must be the last node so evaluate() finds it at node_end − 1.
            if (!at.empty() && at.back() != r.node_end - 1)
                throw std::logic_error("fuzzy::compile: rule root is not last");
            flatten(r);
            r.weight = rule.weight;
            r.weight_variable = rule.weight_variable == model::VariableId::none ? no_index : index(rule.weight_variable);
            r.consequent_begin = u32(d.consequents.size());
            for (const auto& c : rule.consequents) {
                const auto o = d.output_of_variable[index(c.variable)];
                if (o == no_index) continue;
                detail::Consequent cc;
                cc.output = o;
                cc.term = index(c.term);
                cc.hedge_begin = u32(d.hedges.size());
                d.hedges.insert(d.hedges.end(), c.hedges.begin(), c.hedges.end());
                cc.hedge_end = u32(d.hedges.size());
                cc.weight = c.weight;
                cc.weight_variable = c.weight_variable == model::VariableId::none ? no_index : index(c.weight_variable);
                d.consequents.push_back(cc);
                auto& output = d.outputs[o];
                ++output.activated_capacity;
                // The implication and accumulation of the block that writes the output.
                output.activation = block.activation;
                const auto& var = engine_.variable(c.variable);
                output.accumulation = var.accumulation.value_or(block.accumulation);
            }
            r.consequent_end = u32(d.consequents.size());
            if (r.consequent_end == r.consequent_begin + 1 && r.weight == 1.0 && r.weight_variable == no_index) {
                const auto& cc = d.consequents[r.consequent_begin];
                r.simple = cc.hedge_begin == cc.hedge_end && cc.weight == 1.0 && cc.weight_variable == no_index;
            }
            d.rules.push_back(r);
        }
        out.rule_end = u32(d.rules.size());
        out.flat = std::all_of(d.rules.begin() + out.rule_begin, d.rules.end(), [](const detail::Rule& r) {
            return r.simple && r.form != detail::Rule::Form::nodes;
        });
        out.flat_begin = u32(d.flat_rules.size());
        if (out.flat) {
            for (std::uint32_t i = out.rule_begin; i < out.rule_end; ++i) {
                const auto& r = d.rules[i];
                const auto& c = d.consequents[r.consequent_begin];
                d.flat_rules.push_back({r.leaf_begin, r.leaf_end, c.output, c.term, 0, r.form});
            }
        }
        for (std::uint32_t o = 0; o < d.outputs.size(); ++o)
            if (last_writer_[o] == b) out.finished_outputs.push_back(o);
        d.blocks.push_back(std::move(out));
    }

    void size_outputs() {
        auto& d = *data_;
        std::size_t slot = 0;
        for (auto& out : d.outputs) {
            out.activated_begin = u32(slot);
            slot += out.activated_capacity;
            const auto& var = engine_.variable(out.variable);
            if (!var.accumulation && out.activated_capacity == 0) out.accumulation = model::SNorm::maximum;
            out.scratch = eval::kernel_scratch_size(var.terms, out.activated_capacity, out.resolution);
            lower_piecewise_linear(out);
            prepare_curved(out);
            d.max_scratch = std::max(d.max_scratch, out.scratch);
        }
        d.activated_slots = slot;
        for (auto& f : d.flat_rules) f.activated_begin = d.outputs[f.output].activated_begin;
        for (std::uint32_t o = 0; o < d.outputs.size(); ++o)
            if (last_writer_[o] == no_index) d.unwritten_outputs.push_back(o);
        std::sort(crisp_feedback_.begin(), crisp_feedback_.end());
        crisp_feedback_.erase(std::unique(crisp_feedback_.begin(), crisp_feedback_.end()), crisp_feedback_.end());
        for (const auto o : crisp_feedback_) d.outputs[o].fuzzify_after = true;
    }

    /// Where a term can be non-zero: closed-at-the-left pieces [lo, hi] of the line (hi_closed:
    /// the term may be non-zero at hi itself), a superset of its support. Empty optional: the term
    /// may be negative or is not a function of x alone, so the sparse evaluator does not apply.
    struct Piece {
        double lo, hi;
        bool hi_closed;
    };

    static std::optional<std::vector<Piece>> support(const detail::Term& term) {
        constexpr double inf = std::numeric_limits<double>::infinity();
        if (term.bound || !std::isfinite(term.height) || term.height < 0.0) return std::nullopt;
        const auto& m = term.shape;
        // μ at x exactly as evaluate() computes it, to learn whether an end is in the support.
        const auto at = [&](double x) { return term.height * eval::shapes::evaluate(m, x, {}, {}); };
        const auto piece = [&](double lo, double hi) {
            return Piece{lo, hi, !std::isfinite(hi) || !(at(hi) == 0.0)};
        };
        const std::vector<Piece> everywhere{{-inf, inf, true}};
        if (const auto* t = std::get_if<model::Triangle>(&m)) return std::vector<Piece>{piece(t->a, t->c)};
        if (const auto* t = std::get_if<model::Trapezoid>(&m)) return std::vector<Piece>{piece(t->a, t->d)};
        if (const auto* r = std::get_if<model::Rectangle>(&m)) return std::vector<Piece>{piece(r->start, r->end)};
        if (const auto* r = std::get_if<model::Ramp>(&m)) {
            if (r->start == r->end) return std::vector<Piece>{};
            if (r->start < r->end) return std::vector<Piece>{piece(r->start, inf)};
            if (r->start > r->end) return std::vector<Piece>{piece(-inf, r->start)};
            return everywhere;
        }
        if (const auto* p = std::get_if<model::Points>(&m)) {
            const std::size_t n = std::min(p->x.size(), p->y.size());
            if (n == 0) return everywhere; // NaN: evaluate() takes the general path
            for (std::size_t i = 0; i < n; ++i) {
                if (std::isnan(p->x[i]) || !std::isfinite(p->y[i]) || p->y[i] < 0.0) return std::nullopt;
                if (i > 0 && !(p->x[i - 1] <= p->x[i])) return std::nullopt;
            }
            // Flat beyond the end points, linear between them.
            std::vector<Piece> pieces;
            if (p->y[0] != 0.0) pieces.push_back(piece(-inf, p->x[0]));
            for (std::size_t i = 1; i < n; ++i)
                if (p->y[i - 1] != 0.0 || p->y[i] != 0.0) pieces.push_back(piece(p->x[i - 1], p->x[i]));
            if (p->y[n - 1] != 0.0) pieces.push_back(piece(p->x[n - 1], inf));
            return pieces;
        }
        if (const auto* s = std::get_if<model::Singleton>(&m)) return std::vector<Piece>{piece(s->x, s->x)};
        if (const auto* c = std::get_if<model::Cosine>(&m))
            return std::vector<Piece>{piece(c->center - 0.5 * c->width, c->center + 0.5 * c->width)};
        if (const auto* s = std::get_if<model::SShape>(&m)) return std::vector<Piece>{piece(s->start, inf)};
        if (const auto* z = std::get_if<model::ZShape>(&m)) return std::vector<Piece>{piece(-inf, std::max(z->start, z->end))};
        if (const auto* p = std::get_if<model::PiShape>(&m))
            return std::vector<Piece>{piece(p->bottom_left, std::max(p->top_right, p->bottom_right))};
        if (const auto* b = std::get_if<model::Binary>(&m)) {
            if (b->direction > b->start) return std::vector<Piece>{piece(b->start, inf)};
            if (b->direction < b->start) return std::vector<Piece>{piece(-inf, b->start)};
            if (b->direction == b->start) return std::vector<Piece>{};
            return everywhere;
        }
        if (const auto* c = std::get_if<model::Constant>(&m)) {
            if (!(c->value >= 0.0)) return std::nullopt;
            return c->value == 0.0 ? std::vector<Piece>{} : everywhere;
        }
        if (const auto* c = std::get_if<model::Concave>(&m)) {
            // Non-negative for finite parameters (numerator and denominator share their sign).
            if (!std::isfinite(c->inflection) || !std::isfinite(c->end)) return std::nullopt;
            return everywhere;
        }
        // Gaussians, Bell, the sigmoids, Spike, Singletons: non-negative, zero nowhere in general.
        if (std::holds_alternative<model::Gaussian>(m) || std::holds_alternative<model::GaussianProduct>(m) ||
            std::holds_alternative<model::Gauss2>(m) || std::holds_alternative<model::Bell>(m) ||
            std::holds_alternative<model::Sigmoid>(m) || std::holds_alternative<model::SigmoidDifference>(m) ||
            std::holds_alternative<model::SigmoidProduct>(m) || std::holds_alternative<model::Spike>(m) ||
            std::holds_alternative<model::Singletons>(m))
            return everywhere;
        return std::nullopt; // Linear, Function
    }

    /// A flat antecedent, weight 1, and at least one conclusion, none hedged or weighted: every
    /// conclusion then receives the antecedent's degree as it is (the sparse and rule-table paths).
    bool plain_flat_rule(const detail::Rule& rule) const {
        const auto& d = *data_;
        if (rule.form == detail::Rule::Form::nodes || rule.form == detail::Rule::Form::algebraic_sum || rule.weight != 1.0 ||
            rule.weight_variable != no_index ||
            rule.consequent_begin == rule.consequent_end)
            return false;
        for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
            const auto& cons = d.consequents[c];
            if (cons.hedge_begin != cons.hedge_end || cons.weight != 1.0 || cons.weight_variable != no_index) return false;
        }
        return true;
    }

    /// Decides whether the sparse evaluator applies and builds its tables.
    void lower_sparse() {
        auto& d = *data_;
        using Form = detail::Rule::Form;
        if (d.blocks.size() != 1 || !d.blocks[0].enabled || !d.bound_term_slot.empty()) return;
        for (std::uint32_t r = d.blocks[0].rule_begin; r < d.blocks[0].rule_end; ++r)
            if (!plain_flat_rule(d.rules[r])) return;
        // Outputs: MAX-accumulated integral, or Takagi-Sugeno over Constant, Singleton and Linear
        // terms of the inputs (z then does not depend on other outputs).
        std::vector<detail::SparseOutput> outputs;
        std::vector<bool> is_input(engine_.variables.size(), false);
        for (const auto v : d.input_variables) is_input[v] = true;
        for (const auto& out : d.outputs) {
            if (out.fuzzify_after) return;
            detail::SparseOutput so;
            if (model::is_integral(out.defuzzifier)) {
                if (out.accumulation != model::SNorm::maximum) return;
            } else if (!out.tsukamoto && !out.merge_singletons &&
                       (out.defuzzifier == model::Defuzzifier::weighted_average ||
                        out.defuzzifier == model::Defuzzifier::weighted_sum)) {
                so.kind = out.defuzzifier == model::Defuzzifier::weighted_sum ? detail::SparseOutput::Kind::weighted_sum
                                                                             : detail::SparseOutput::Kind::weighted_average;
                for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot) {
                    const auto& term = d.terms[slot];
                    using Kind = detail::Term::Kind;
                    if (term.kind == Kind::constant || term.kind == Kind::singleton) continue;
                    if (term.kind != Kind::linear) return;
                    for (const auto v : std::get_if<model::Linear>(&term.shape)->inputs)
                        if (index(v) >= is_input.size() || !is_input[index(v)]) return;
                }
            } else {
                return;
            }
            outputs.push_back(so);
        }
        // Inputs: every term non-negative with a known support.
        std::vector<detail::SparseVariable> variables;
        std::vector<double> breaks;
        std::vector<std::uint32_t> intervals, candidates;
        std::vector<std::uint32_t> variable_of_slot(d.terms.size(), no_index);
        for (const auto v : d.fuzzified_variables) {
            detail::SparseVariable sv;
            sv.variable = v;
            sv.slot_begin = d.term_base[v];
            sv.slot_end = d.term_base[v + 1];
            std::vector<std::vector<Piece>> pieces;
            std::vector<double> ends;
            for (std::uint32_t slot = sv.slot_begin; slot < sv.slot_end; ++slot) {
                auto p = support(d.terms[slot]);
                if (!p) return;
                for (const auto& piece : *p) {
                    if (std::isnan(piece.lo) || std::isnan(piece.hi)) {
                        *p = {{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), true}};
                        break;
                    }
                }
                for (const auto& piece : *p) {
                    if (std::isfinite(piece.lo)) ends.push_back(piece.lo);
                    if (std::isfinite(piece.hi)) ends.push_back(piece.hi);
                }
                pieces.push_back(std::move(*p));
                variable_of_slot[slot] = u32(variables.size());
            }
            std::sort(ends.begin(), ends.end());
            ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
            sv.break_begin = u32(breaks.size());
            sv.break_count = u32(ends.size());
            breaks.insert(breaks.end(), ends.begin(), ends.end());
            sv.interval_begin = u32(intervals.size());
            constexpr double inf = std::numeric_limits<double>::infinity();
            const std::size_t k_count = ends.size() + 1;
            for (std::size_t k = 0; k < k_count; ++k) {
                // Interval k is [a, b), the last one [a, +∞].
                const double a = k == 0 ? -inf : ends[k - 1];
                const double b = k + 1 == k_count ? inf : ends[k];
                intervals.push_back(u32(candidates.size()));
                for (std::uint32_t slot = sv.slot_begin; slot < sv.slot_end; ++slot) {
                    const bool hit = std::any_of(pieces[slot - sv.slot_begin].begin(), pieces[slot - sv.slot_begin].end(),
                                                 [&](const Piece& p) {
                        return (p.lo < b && p.hi > a) || (p.hi_closed && p.lo <= a && p.hi == a) ||
                               (k + 1 == k_count && p.hi == inf);
                    });
                    if (hit) candidates.push_back(slot);
                }
            }
            intervals.push_back(u32(candidates.size()));
            variables.push_back(sv);
        }
        // Rules: group the conjunctive ones by their most selective leaf.
        const auto& block = d.blocks[0];
        std::vector<std::vector<detail::SparseRule>> groups(d.terms.size());
        std::vector<detail::SparseRule> always;
        std::vector<bool> pivot_variable(variables.size(), false);
        for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r) {
            const auto& rule = d.rules[r];
            detail::SparseRule sr;
            sr.leaf_begin = rule.leaf_begin;
            sr.leaf_end = rule.leaf_end;
            sr.rule = r;
            sr.form = rule.form;
            sr.consequent_begin = u32(d.sparse_consequents.size());
            for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
                const auto& cons = d.consequents[c];
                detail::SparseConsequent sc;
                sc.output = cons.output;
                sc.term_slot = d.outputs[cons.output].term_begin + cons.term;
                if (outputs[cons.output].kind != detail::SparseOutput::Kind::maximum) {
                    const auto& term = d.terms[sc.term_slot];
                    if (term.kind == detail::Term::Kind::linear) {
                        sc.z_kind = detail::SparseConsequent::Z::linear;
                    } else {
                        sc.z_kind = detail::SparseConsequent::Z::constant;
                        sc.z = term.p[0];
                    }
                }
                if (c == rule.consequent_begin) {
                    sr.first = sc;
                    sr.consequent_begin = u32(d.sparse_consequents.size());
                } else {
                    d.sparse_consequents.push_back(sc);
                }
            }
            sr.consequent_end = u32(d.sparse_consequents.size());
            std::uint32_t pivot = no_index;
            if (rule.form == Form::leaf || rule.form == Form::minimum || rule.form == Form::product) {
                // Rank: a variable cut into intervals first, then the one with more terms.
                const auto rank = [&](std::uint32_t slot) {
                    const auto& sv = variables[variable_of_slot[slot]];
                    return std::pair{sv.break_count > 0, sv.slot_end - sv.slot_begin};
                };
                for (std::uint32_t l = rule.leaf_begin; l < rule.leaf_end; ++l) {
                    const auto slot = d.rule_leaves[l];
                    if (variable_of_slot[slot] == no_index) { pivot = no_index; break; }
                    if (pivot == no_index || rank(slot) > rank(pivot)) pivot = slot;
                }
            }
            if (pivot == no_index) {
                always.push_back(sr);
            } else {
                groups[pivot].push_back(sr);
                pivot_variable[variable_of_slot[pivot]] = true;
            }
        }
        // automatic: only when the rules expected to be skipped (the input uniform over each
        // variable's range) are worth the bookkeeping; on small rule bases the general path is faster.
        if (options_.sparse_evaluation == CompileOptions::Sparse::automatic) {
            double expected = static_cast<double>(always.size());
            for (std::uint32_t i = 0; i < variables.size(); ++i) {
                if (!pivot_variable[i]) continue;
                const auto& sv = variables[i];
                const auto& var = engine_.variables[sv.variable];
                const double* b = breaks.data() + sv.break_begin;
                const double lo = var.range_low, hi = var.range_high;
                const bool finite = std::isfinite(lo) && std::isfinite(hi) && hi > lo;
                double sum = 0.0, total = 0.0;
                for (std::uint32_t k = 0; k <= sv.break_count; ++k) {
                    double weight = 1.0;
                    if (finite) {
                        const double a = k == 0 ? lo : std::max(lo, b[k - 1]);
                        const double e = k == sv.break_count ? hi : std::min(hi, b[k]);
                        weight = std::max(0.0, e - a);
                    }
                    std::size_t n = 0;
                    for (std::uint32_t c = intervals[sv.interval_begin + k]; c < intervals[sv.interval_begin + k + 1]; ++c)
                        n += groups[candidates[c]].size();
                    sum += weight * static_cast<double>(n);
                    total += weight;
                }
                if (total > 0.0) expected += sum / total;
            }
            constexpr double min_saving = 3.0; // rules; measured on the corpus (docs/performance.md)
            if (static_cast<double>(block.rule_end - block.rule_begin) - expected < min_saving) {
                d.sparse_consequents.clear();
                return;
            }
        }
        d.pivot_begin.clear();
        for (std::size_t slot = 0; slot < d.terms.size(); ++slot) {
            d.pivot_begin.push_back(u32(d.sparse_rules.size()));
            d.sparse_rules.insert(d.sparse_rules.end(), groups[slot].begin(), groups[slot].end());
        }
        d.pivot_begin.push_back(u32(d.sparse_rules.size()));
        d.sparse_rules.insert(d.sparse_rules.end(), always.begin(), always.end());
        d.sparse_always_begin = d.pivot_begin.back();
        d.sparse_rule_count = u32(d.sparse_rules.size());
        for (std::uint32_t i = 0; i < variables.size(); ++i)
            if (pivot_variable[i]) d.pivot_variables.push_back(i);
        d.sparse_variables = std::move(variables);
        d.sparse_breaks = std::move(breaks);
        d.sparse_intervals = std::move(intervals);
        d.sparse_candidates = std::move(candidates);
        d.sparse_outputs = std::move(outputs);
        d.sparse = true;
    }

    /// The pieces of one input term on the open interval (lo, hi) between consecutive breaks, for
    /// the rule-table evaluator: whether it is 0 there (nullopt) and otherwise its formula. The
    /// breaks hold every finite vertex of Triangle, Trapezoid and Points terms, so each of them
    /// follows one branch of its shape function on the whole interval (see TablePiece).
    static std::optional<detail::TablePiece> table_piece(const detail::Term& term, std::uint32_t slot, std::uint32_t index,
                                                         const std::vector<Piece>& support, double lo, double hi,
                                                         bool curved, bool ramps) {
        (void)index;
        detail::TablePiece p;
        p.slot = slot;
        p.height = term.height;
        const auto constant = [&](double mu) -> std::optional<detail::TablePiece> {
            if (mu == 0.0) return std::nullopt;
            p.kind = detail::TablePiece::Kind::constant;
            p.value = term.height * mu;
            return p;
        };
        const auto linear = [&](double y0, double dy, double x0, double dx) -> std::optional<detail::TablePiece> {
            p.kind = detail::TablePiece::Kind::linear;
            p.value = y0;
            p.dy = dy;
            p.x0 = x0;
            p.dx = dx;
            return p;
        };
        constexpr double inf = std::numeric_limits<double>::infinity();
        if (table_kind(term) == detail::Term::Kind::triangle) {
            const double a = term.p[0], b = term.p[1], c = term.p[2];
            if (hi <= a || lo >= c) return std::nullopt;
            // shapes::triangle: (x − a)/(b − a) below b, (c − x)/(c − b) = (−1·(x − c))/(c − b) above.
            if (hi <= b) return a == -inf ? constant(1.0) : linear(0.0, 1.0, a, b - a);
            return c == inf ? constant(1.0) : linear(0.0, -1.0, c, c - b);
        }
        if (table_kind(term) == detail::Term::Kind::trapezoid) {
            const double a = term.p[0], b = term.p[1], c = term.p[2], d = term.p[3];
            if (hi <= a || lo >= d) return std::nullopt;
            // shapes::trapezoid's min(1, (x − a)/(b − a)) is the quotient itself for x < b.
            if (hi <= b) return a == -inf ? constant(1.0) : linear(0.0, 1.0, a, b - a);
            if (hi <= c) return constant(1.0);
            return d == inf ? constant(1.0) : linear(0.0, -1.0, d, d - c);
        }
        if (const auto* r = table_ramp(term, ramps)) {
            // shapes::ramp between its ends (both breaks): (x − start)/(end − start) rising,
            // (start − x)/(start − end) = (−1·(x − start))/(start − end) falling.
            if (r->start < r->end) {
                if (hi <= r->start) return std::nullopt;
                if (lo >= r->end) return constant(1.0);
                return linear(0.0, 1.0, r->start, r->end - r->start);
            }
            if (lo >= r->start) return std::nullopt;
            if (hi <= r->end) return constant(1.0);
            return linear(0.0, -1.0, r->start, r->start - r->end);
        }
        if (table_kind(term) == detail::Term::Kind::points) {
            const auto& pts = *std::get_if<model::Points>(&term.shape);
            const std::size_t n = pts.x.size();
            if (hi <= pts.x[0]) return constant(pts.y[0]);
            if (lo >= pts.x[n - 1]) return constant(pts.y[n - 1]);
            // shapes::points: the segment ending at the first x[i] ≥ x.
            std::size_t i = 1;
            while (pts.x[i] < hi) ++i;
            const double y0 = pts.y[i - 1], y1 = pts.y[i];
            if (y0 == y1) return constant(y0); // y0 + 0 = y0 (no −0 here)
            return linear(y0, y1 - y0, pts.x[i - 1], pts.x[i] - pts.x[i - 1]);
        }
        const bool hit = std::any_of(support.begin(), support.end(), [&](const Piece& q) { return q.lo < hi && q.hi > lo; });
        if (!hit) return std::nullopt;
        p.kind = detail::TablePiece::Kind::other;
        if (curved) curved_piece(term, p);
        return p;
    }

    /// A Gaussian or Bell input term's piece as the formula the general path's curved_membership
    /// computes, with what depends on its parameters alone hoisted (the same bits; see
    /// TablePiece). Leaves `other` for the parameters that take gauss()'s other branches.
    static void curved_piece(const detail::Term& term, detail::TablePiece& p) {
        using Kind = detail::Term::Kind;
        if (term.bound) return;
        if (term.kind == Kind::gaussian) {
            // gauss() computes 2.0 * sd * sd the same way; a zero or infinite one takes its other
            // branches.
            const double sd = term.p[1], k = 2.0 * sd * sd;
            if (sd == 0.0 || k == 0.0 || !std::isfinite(k)) return;
            p.kind = detail::TablePiece::Kind::gaussian;
            p.x0 = term.p[0];
            p.dx = k;
        } else if (term.kind == Kind::bell) {
            // term.p: center, width, e = 2·slope, bell_whole_exponent (0: fast_pow)
            p.x0 = term.p[0];
            p.dx = term.p[1];
            p.dy = term.p[2];
            if (term.p[3] != 0.0) {
                p.kind = detail::TablePiece::Kind::bell_whole;
                p.value = term.p[3];
            } else {
                p.kind = detail::TablePiece::Kind::bell;
                p.value = eval::pow_exponent_head(term.p[2]);
            }
        }
    }

    /// The shapes the rule-table evaluator follows piece by piece (others are evaluated): a
    /// Triangle, Trapezoid or Points with finite vertices in order (infinite outer feet allowed for
    /// the first two), no −0 among the Points' values.
    /// The Ramp of an input term the rule table computes as linear pieces (CompileOptions::
    /// table_ramp_terms): finite, distinct ends, not bound to variables; else null.
    static const model::Ramp* table_ramp(const detail::Term& term, bool ramps) {
        if (!ramps || term.bound) return nullptr;
        const auto* r = std::get_if<model::Ramp>(&term.shape);
        if (r == nullptr || !std::isfinite(r->start) || !std::isfinite(r->end) || r->start == r->end) return nullptr;
        return r;
    }

    static detail::Term::Kind table_kind(const detail::Term& term) {
        using Kind = detail::Term::Kind;
        constexpr double inf = std::numeric_limits<double>::infinity();
        const auto no_nan = [](double x) { return !std::isnan(x); };
        if (term.bound) return Kind::other;
        if (term.kind == Kind::triangle) {
            const double a = term.p[0], b = term.p[1], c = term.p[2];
            if (no_nan(a) && std::isfinite(b) && no_nan(c) && a <= b && b <= c && a != inf && c != -inf) return Kind::triangle;
        } else if (term.kind == Kind::trapezoid) {
            const double a = term.p[0], b = term.p[1], c = term.p[2], d = term.p[3];
            if (no_nan(a) && std::isfinite(b) && std::isfinite(c) && no_nan(d) && a <= b && b <= c && c <= d && a != inf &&
                d != -inf)
                return Kind::trapezoid;
        } else if (term.kind == Kind::points) {
            const auto& pts = *std::get_if<model::Points>(&term.shape);
            if (pts.x.empty() || pts.x.size() != pts.y.size()) return Kind::other;
            for (std::size_t i = 0; i < pts.x.size(); ++i) {
                if (!std::isfinite(pts.x[i]) || !std::isfinite(pts.y[i]) || std::signbit(pts.y[i])) return Kind::other;
                if (i > 0 && !(pts.x[i - 1] <= pts.x[i])) return Kind::other;
            }
            return Kind::points;
        }
        return Kind::other;
    }

    /// Decides whether the rule-table evaluator applies and builds its tables.
    void lower_table() {
        auto& d = *data_;
        using Form = detail::Rule::Form;
        if (d.blocks.empty() || d.rules.empty() || !d.bound_term_slot.empty()) return;
        for (const auto& block : d.blocks)
            if (!block.enabled) return;
        for (const auto& rule : d.rules)
            if (!plain_flat_rule(rule)) return;
        std::vector<detail::SparseOutput> kinds;
        std::vector<bool> is_input(engine_.variables.size(), false);
        for (const auto v : d.input_variables) is_input[v] = true;
        for (const auto& out : d.outputs) {
            static_assert(eval::pl::max_lines >= 64, "64 terms never overflow eval::pl::defuzzify");
            if (out.fuzzify_after || out.term_end - out.term_begin > 64) return;
            detail::SparseOutput kind;
            if (!out.piecewise_linear) {
                // Takagi-Sugeno: defuzzify_output's sums (finite z, or a Linear of the inputs).
                if (out.tsukamoto || out.merge_singletons ||
                    (out.defuzzifier != model::Defuzzifier::weighted_average &&
                     out.defuzzifier != model::Defuzzifier::weighted_sum))
                    return;
                kind.kind = out.defuzzifier == model::Defuzzifier::weighted_sum ? detail::SparseOutput::Kind::weighted_sum
                                                                               : detail::SparseOutput::Kind::weighted_average;
                for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot) {
                    using Kind = detail::Term::Kind;
                    const auto& term = d.terms[slot];
                    if ((term.kind == Kind::constant || term.kind == Kind::singleton) && std::isfinite(term.p[0])) continue;
                    if (term.kind != Kind::linear) return;
                    for (const auto v : std::get_if<model::Linear>(&term.shape)->inputs)
                        if (index(v) >= is_input.size() || !is_input[index(v)]) return;
                }
            }
            kinds.push_back(kind);
        }
        // Takagi-Sugeno engines have their own evaluators (small Takagi-Sugeno, sparse): only
        // engines with a Mamdani output here.
        if (std::none_of(kinds.begin(), kinds.end(),
                         [](const detail::SparseOutput& k) { return k.kind == detail::SparseOutput::Kind::maximum; }))
            return;
        // Inputs: every term non-negative with a known support.
        std::vector<detail::TableVariable> variables;
        std::vector<double> breaks;
        std::vector<std::uint32_t> lists;
        std::vector<detail::TablePiece> pieces;
        std::vector<detail::TableCandidate> candidates;
        std::vector<std::uint32_t> variable_of_slot(d.terms.size(), no_index);
        if (d.fuzzified_variables.size() != d.input_variables.size()) return;
        for (const auto v : d.fuzzified_variables) {
            detail::TableVariable tv;
            tv.variable = v;
            const auto input = std::find(d.input_variables.begin(), d.input_variables.end(), v);
            if (input == d.input_variables.end()) return;
            tv.input = u32(input - d.input_variables.begin());
            tv.lock_low = d.input_locks[tv.input].low;
            tv.lock_high = d.input_locks[tv.input].high;
            tv.lock_on = d.input_locks[tv.input].on;
            tv.slot_begin = d.term_base[v];
            tv.slot_end = d.term_base[v + 1];
            std::vector<std::vector<Piece>> supports;
            std::vector<double> ends;
            const auto add_end = [&](double x) {
                if (std::isfinite(x)) ends.push_back(x);
            };
            for (std::uint32_t slot = tv.slot_begin; slot < tv.slot_end; ++slot) {
                const auto& term = d.terms[slot];
                auto p = support(term);
                if (!p) return;
                for (const auto& piece : *p) {
                    if (std::isnan(piece.lo) || std::isnan(piece.hi)) {
                        *p = {{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), true}};
                        break;
                    }
                }
                switch (table_kind(term)) {
                case detail::Term::Kind::triangle:
                    for (int i = 0; i < 3; ++i) add_end(term.p[i]);
                    break;
                case detail::Term::Kind::trapezoid:
                    for (int i = 0; i < 4; ++i) add_end(term.p[i]);
                    break;
                case detail::Term::Kind::points:
                    for (const double x : std::get_if<model::Points>(&term.shape)->x) add_end(x);
                    break;
                default:
                    for (const auto& piece : *p) {
                        add_end(piece.lo);
                        add_end(piece.hi);
                    }
                    if (const auto* r = table_ramp(term, options_.table_ramp_terms)) {
                        add_end(r->start);
                        add_end(r->end);
                    }
                    break;
                }
                supports.push_back(std::move(*p));
                variable_of_slot[slot] = u32(variables.size());
            }
            std::sort(ends.begin(), ends.end());
            ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
            breaks.push_back(std::numeric_limits<double>::quiet_NaN()); // before the first: no x is at it
            tv.break_begin = u32(breaks.size());
            tv.break_count = u32(ends.size());
            while ((std::size_t{1} << tv.levels) - 1 < ends.size()) ++tv.levels;
            breaks.insert(breaks.end(), ends.begin(), ends.end());
            breaks.resize(breaks.size() + ((std::size_t{1} << tv.levels) - 1 - ends.size()),
                          std::numeric_limits<double>::quiet_NaN());
            tv.list_begin = u32(lists.size());
            constexpr double inf = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k <= ends.size(); ++k) {
                const double lo = k == 0 ? -inf : ends[k - 1];
                const double hi = k == ends.size() ? inf : ends[k];
                lists.push_back(u32(pieces.size()));
                for (std::uint32_t slot = tv.slot_begin; slot < tv.slot_end; ++slot) {
                    const auto piece = table_piece(d.terms[slot], slot, slot - tv.slot_begin, supports[slot - tv.slot_begin], lo, hi,
                                                   options_.table_curved_terms, options_.table_ramp_terms);
                    if (!piece) continue;
                    pieces.push_back(*piece);
                    candidates.push_back({slot, slot - tv.slot_begin});
                }
            }
            // x at a break: every term, evaluated.
            lists.push_back(u32(pieces.size()));
            for (std::uint32_t slot = tv.slot_begin; slot < tv.slot_end; ++slot) {
                detail::TablePiece p;
                p.slot = slot;
                p.height = d.terms[slot].height;
                if (options_.table_curved_terms) curved_piece(d.terms[slot], p);
                pieces.push_back(p);
                candidates.push_back({slot, slot - tv.slot_begin});
            }
            lists.push_back(u32(pieces.size()));
            variables.push_back(tv);
        }
        // Rules: MIN, PROD and single-leaf rules into tables by their sequence of inputs, a second
        // table of the same sequence when a cell is taken; MAX rules always run.
        struct Building {
            std::vector<std::uint32_t> dims; ///< table variables
            Form form;
            std::vector<std::uint32_t> cells;
        };
        std::vector<Building> groups;
        std::vector<std::uint32_t> always;
        constexpr std::size_t max_cells = std::size_t{1} << 16;
        std::size_t total_cells = 0;
        for (std::uint32_t r = 0; r < d.rules.size(); ++r) {
            const auto& rule = d.rules[r];
            std::vector<std::uint32_t> dims, terms;
            for (std::uint32_t l = rule.leaf_begin; l < rule.leaf_end; ++l) {
                const auto slot = d.rule_leaves[l];
                if (variable_of_slot[slot] == no_index) return; // not an input's term
                dims.push_back(variable_of_slot[slot]);
                terms.push_back(slot - variables[variable_of_slot[slot]].slot_begin);
            }
            if (dims.size() > detail::table_max_dims) return;
            if (rule.form == Form::maximum) {
                always.push_back(r);
                continue;
            }
            const Form form = rule.form == Form::product && dims.size() > 1 ? Form::product : Form::minimum;
            std::size_t cell = 0, stride = 1;
            for (std::size_t i = dims.size(); i-- > 0;) {
                cell += terms[i] * stride;
                stride *= variables[dims[i]].slot_end - variables[dims[i]].slot_begin;
            }
            Building* target = nullptr;
            for (auto& g : groups) {
                if (g.dims == dims && g.form == form && g.cells[cell] == no_index) {
                    target = &g;
                    break;
                }
            }
            if (target == nullptr) {
                total_cells += stride;
                if (total_cells > max_cells) return;
                groups.push_back({dims, form, std::vector<std::uint32_t>(stride, no_index)});
                target = &groups.back();
            }
            target->cells[cell] = r;
        }
        // The sums of a Takagi-Sugeno output are added in visiting order: it must be rule order.
        // Visiting order: the tables in order, each in the order of its cells, then the MAX rules.
        std::vector<std::uint64_t> visit(d.rules.size(), 0);
        for (std::size_t g = 0; g < groups.size(); ++g)
            for (std::size_t c = 0; c < groups[g].cells.size(); ++c)
                if (groups[g].cells[c] != no_index) visit[groups[g].cells[c]] = (std::uint64_t{g} << 32) | c;
        for (std::size_t a = 0; a < always.size(); ++a) visit[always[a]] = (std::uint64_t{groups.size()} << 32) | a;
        for (std::uint32_t o = 0; o < d.outputs.size(); ++o) {
            if (kinds[o].kind == detail::SparseOutput::Kind::maximum) continue;
            std::uint64_t last = 0;
            bool any = false;
            for (std::uint32_t r = 0; r < d.rules.size(); ++r) {
                const auto& rule = d.rules[r];
                bool writes = false;
                for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) writes |= d.consequents[c].output == o;
                if (!writes) continue;
                if (any && !(visit[r] > last)) return;
                last = visit[r];
                any = true;
            }
        }
        for (const auto& rule : d.rules) {
            detail::TableRule tr;
            tr.first = {u32(d.outputs.size()), u32(d.terms.size()), 0};
            bool first = true;
            tr.extra_begin = u32(d.table_conclusions.size());
            for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
                const auto& cons = d.consequents[c];
                const auto slot = d.outputs[cons.output].term_begin + cons.term;
                detail::TableConclusion tc{cons.output, slot, std::uint64_t{1} << cons.term};
                if (kinds[cons.output].kind != detail::SparseOutput::Kind::maximum) {
                    const auto& term = d.terms[slot];
                    if (term.kind == detail::Term::Kind::linear) {
                        tc.z_kind = detail::SparseConsequent::Z::linear;
                    } else {
                        tc.z_kind = detail::SparseConsequent::Z::constant;
                        tc.z = term.p[0];
                    }
                } else if (d.terms[slot].pl_count == 0) {
                    continue;
                }
                if (first) tr.first = tc;
                else d.table_conclusions.push_back(tc);
                first = false;
            }
            tr.extra_end = u32(d.table_conclusions.size());
            d.table_rules.push_back(tr);
        }
        d.table_sums = std::any_of(kinds.begin(), kinds.end(),
                                   [](const detail::SparseOutput& k) { return k.kind != detail::SparseOutput::Kind::maximum; });
        d.table_outputs = std::move(kinds);
        d.table_pl_inputs.assign(d.terms.size(), {});
        for (const auto& out : d.outputs) {
            if (!out.piecewise_linear) continue;
            for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot) {
                const auto& term = d.terms[slot];
                d.table_pl_inputs[slot] = {d.pl_vertices.data() + term.pl_begin, term.pl_count, 0, 0.0, &term.pl_form};
            }
        }
        for (const auto& g : groups) {
            detail::TableGroup tg;
            tg.dim_begin = u32(d.table_dims.size());
            tg.dim_count = u32(g.dims.size());
            tg.cell_begin = u32(d.table_cells.size());
            tg.form = g.form;
            std::size_t stride = 1;
            std::vector<detail::TableDim> dims(g.dims.size());
            for (std::size_t i = g.dims.size(); i-- > 0;) {
                dims[i] = {g.dims[i], u32(stride)};
                stride *= variables[g.dims[i]].slot_end - variables[g.dims[i]].slot_begin;
            }
            tg.variable0 = dims[0].variable;
            tg.stride0 = dims[0].stride;
            if (dims.size() > 1) tg.variable1 = dims[1].variable;
            d.table_dims.insert(d.table_dims.end(), dims.begin(), dims.end());
            d.table_cells.insert(d.table_cells.end(), g.cells.begin(), g.cells.end());
            d.table_groups.push_back(tg);
        }
        d.table_always = std::move(always);
        d.table_variables = std::move(variables);
        d.table_breaks = std::move(breaks);
        d.table_lists = std::move(lists);
        d.table_pieces = std::move(pieces);
        d.table_candidates = std::move(candidates);
        d.table_threshold = d.fire_threshold();
        d.table_gaussians = std::any_of(d.table_pieces.begin(), d.table_pieces.end(),
                                        [](const detail::TablePiece& p) { return p.kind == detail::TablePiece::Kind::gaussian; });
        d.table = true;
    }

    /// Decides whether the small Takagi-Sugeno evaluator applies and builds its rule table.
    void lower_small_ts() {
        auto& d = *data_;
        if (d.blocks.size() != 1 || d.outputs.size() != 1 || !d.bound_term_slot.empty()) return;
        const auto& block = d.blocks[0];
        if (!block.enabled || !block.flat || block.rule_begin != 0 || block.rule_end != d.rules.size()) return;
        if (block.finished_outputs.size() != 1 || !d.unwritten_outputs.empty()) return;
        for (const auto& rule : d.rules)
            if (rule.form == detail::Rule::Form::algebraic_sum) return;
        const auto& out = d.outputs[0];
        if (!out.enabled || out.tsukamoto || out.merge_singletons || out.fuzzify_after) return;
        if (out.defuzzifier != model::Defuzzifier::weighted_average && out.defuzzifier != model::Defuzzifier::weighted_sum)
            return;
        using Kind = detail::Term::Kind;
        for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot) {
            const auto& term = d.terms[slot];
            const bool constant = (term.kind == Kind::constant || term.kind == Kind::singleton) && std::isfinite(term.p[0]);
            if (!constant && term.kind != Kind::linear) return;
        }
        // z of each output term: z0 + Σ coefficient·value, shapes::linear's sum in its order.
        std::vector<double> z0(out.term_end - out.term_begin);
        std::vector<std::pair<std::uint32_t, std::uint32_t>> z_range(z0.size());
        for (std::uint32_t t = 0; t < z0.size(); ++t) {
            const auto& term = d.terms[out.term_begin + t];
            const auto begin = u32(d.small_ts_products.size());
            if (term.kind != Kind::linear) {
                z0[t] = term.p[0];
            } else {
                const auto& l = *std::get_if<model::Linear>(&term.shape);
                z0[t] = l.constant;
                const std::size_t n = std::min(l.coefficients.size(), l.inputs.size());
                for (std::size_t i = 0; i < n; ++i) {
                    const auto v = index(l.inputs[i]);
                    if (v >= engine_.variables.size()) {
                        // shapes::linear gives NaN for a variable it does not have
                        z0[t] = std::numeric_limits<double>::quiet_NaN();
                        d.small_ts_products.resize(begin);
                        break;
                    }
                    d.small_ts_products.push_back({l.coefficients[i], u32(v)});
                }
            }
            z_range[t] = {begin, u32(d.small_ts_products.size())};
        }
        // The z kind: no products at all, or every term's products over variables 0, 1, … n − 1.
        detail::SmallTsZ z_kind = detail::SmallTsZ::constant;
        std::uint32_t dense = 0;
        if (!d.small_ts_products.empty()) {
            z_kind = detail::SmallTsZ::dense;
            dense = z_range[0].second - z_range[0].first;
            for (std::uint32_t t = 0; t < z0.size(); ++t) {
                const auto [b, e] = z_range[t];
                if (e - b != dense) z_kind = detail::SmallTsZ::products;
                for (std::uint32_t i = b; i < e; ++i)
                    if (d.small_ts_products[i].variable != i - b) z_kind = detail::SmallTsZ::products;
            }
            if (z_kind == detail::SmallTsZ::dense) {
                for (const auto& p : d.small_ts_products) d.small_ts_dense_coefficients.push_back(p.coefficient);
                if (dense >= 1 && dense <= 8)
                    z_kind = static_cast<detail::SmallTsZ>(static_cast<unsigned>(detail::SmallTsZ::dense1) + dense - 1);
            }
        }
        // The rules, and the one form they all fit.
        using Form = detail::Rule::Form;
        using TsForm = detail::SmallTsForm;
        bool all_leaf = true, min2 = true, max2 = true;
        // Products of 2 to 4 leaves, all of one count; single leaves may join the products of 2,
        // as the product with the workspace's 1 after the last membership (x·1 = x).
        std::uint32_t product_count = 0;
        bool product_ok = true, any_single = false;
        std::vector<detail::SmallTsRule> rules;
        for (std::uint32_t k = 0; k < block.rule_end - block.rule_begin; ++k) {
            const auto& f = d.flat_rules[block.flat_begin + k];
            if (f.output != 0) {
                d.small_ts_products.clear();
                d.small_ts_dense_coefficients.clear();
                return;
            }
            detail::SmallTsRule r;
            const std::uint32_t count = f.leaf_end - f.leaf_begin;
            r.form = f.form;
            r.z0 = z0[f.term];
            // small_ts_products is complete: pointers into it stay valid
            r.z_begin = d.small_ts_products.data() + z_range[f.term].first;
            r.z_end = d.small_ts_products.data() + z_range[f.term].second;
            if (!d.small_ts_dense_coefficients.empty())
                r.dense = d.small_ts_dense_coefficients.data() + z_range[f.term].first;
            const bool one = count == 1 && f.form != Form::nodes;
            all_leaf &= one;
            min2 &= one || (f.form == Form::minimum && count == 2);
            max2 &= one || (f.form == Form::maximum && count == 2);
            if (one) any_single = true;
            else if (f.form == Form::product && count >= 2 && count <= 4 && (product_count == 0 || product_count == count))
                product_count = count;
            else product_ok = false;
            for (std::uint32_t i = 0; i < std::min<std::uint32_t>(count, 4); ++i)
                r.leaf[i] = d.rule_leaves[f.leaf_begin + i];
            if (count == 1) r.leaf[1] = r.leaf[0];
            rules.push_back(r);
        }
        const std::uint32_t product =
            product_ok && product_count != 0 && (!any_single || product_count == 2) ? product_count : 0;
        TsForm form = TsForm::general;
        if (all_leaf) form = TsForm::leaf;
        else if (min2) form = TsForm::min2;
        else if (max2) form = TsForm::max2;
        else if (product == 2) form = TsForm::product2;
        else if (product == 3) form = TsForm::product3;
        else if (product == 4) form = TsForm::product4;
        lower_small_ts_terms();
        // Products that can be 0·∞ need the general form's NaN test.
        if (d.small_ts_nan_degrees && (form == TsForm::product2 || form == TsForm::product3 || form == TsForm::product4))
            form = TsForm::general;
        if (form == TsForm::product2) {
            const std::uint32_t unit = u32(d.terms.size()); // the workspace's 1
            for (std::uint32_t k = 0; k < rules.size(); ++k) {
                const auto& f = d.flat_rules[block.flat_begin + k];
                if (f.leaf_end - f.leaf_begin == 1) rules[k].leaf[1] = unit;
            }
        }
        if (form == TsForm::general) {
            for (std::uint32_t k = 0; k < rules.size(); ++k) {
                const auto& f = d.flat_rules[block.flat_begin + k];
                rules[k].leaf[0] = f.leaf_begin;
                rules[k].leaf[1] = f.leaf_end;
            }
        }
        d.small_ts_form = form;
        d.small_ts_z = z_kind;
        d.small_ts_kernel = static_cast<std::uint8_t>(static_cast<unsigned>(form) * 11u + static_cast<unsigned>(z_kind));
        d.small_ts_threshold = d.fire_threshold();
        const auto out_variable = index(out.variable);
        d.small_ts_reads_output = false;
        for (const auto& p : d.small_ts_products) d.small_ts_reads_output |= p.variable == out_variable;
        // A Function input term may read any variable, the output too.
        for (const auto& t : d.small_ts_terms)
            d.small_ts_reads_output |= std::holds_alternative<model::Function>(*t.shape);
        d.small_ts_dense = dense;
        // (the plain copy reads the first input unconditionally: an engine without inputs takes the other)
        d.small_ts_plain_inputs = !d.input_variables.empty();
        for (std::uint32_t i = 0; i < d.input_variables.size(); ++i)
            d.small_ts_plain_inputs &= d.input_variables[i] == i && !d.input_locks[i].on;
        bool zero_coefficients = true;
        for (const auto& p : d.small_ts_products) zero_coefficients &= p.coefficient == 0.0;
        for (const double z : z0) zero_coefficients &= !(z == 0.0 && std::signbit(z));
        // (the output variable is NaN while the rules run; every other variable is an input)
        d.small_ts_finite_kernel = zero_coefficients && d.small_ts_plain_inputs && !d.small_ts_reads_output
                                       ? static_cast<std::uint8_t>(static_cast<unsigned>(form) * 11u)
                                       : d.small_ts_kernel;
        d.small_ts_rules = std::move(rules);
        d.small_ts_sum = out.defuzzifier == model::Defuzzifier::weighted_sum;
        d.small_ts = true;
        if (options_.small_takagi_sugeno_fixed) d.small_ts_fixed = small_ts_fixed_index();
        d.small_ts_evaluate = detail::small_ts_evaluator(d.small_ts_fixed);
        d.small_ts_output = {u32(out_variable), out.no_change, out.lock_range, out.default_value, out.low, out.high};
    }

    /// 1 + the index in small_ts_fixed_kernels of the small Takagi-Sugeno engine's combination,
    /// or 0.
    std::uint8_t small_ts_fixed_index() const {
        const auto& d = *data_;
        if (!d.small_ts_plain_inputs || d.small_ts_reads_output) return 0;
        const auto finite_z = static_cast<detail::SmallTsZ>(d.small_ts_finite_kernel % 11u);
        const auto& groups = d.small_ts_groups;
        for (std::size_t i = 0; i < std::size(detail::small_ts_fixed_kernels); ++i) {
            const auto& k = detail::small_ts_fixed_kernels[i];
            if (k.form != d.small_ts_form || k.z != d.small_ts_z || k.finite_z != finite_z || k.groups != groups.size())
                continue;
            if (groups[0].kind != k.first || (k.groups == 2 && groups[1].kind != k.second)) continue;
            return static_cast<std::uint8_t>(i + 1);
        }
        return 0;
    }

    /// The input terms of a small Takagi-Sugeno engine, grouped by the kind of their formula.
    void lower_small_ts_terms() {
        auto& d = *data_;
        using Kind = detail::SmallTsTerm::Kind;
        constexpr double inf = std::numeric_limits<double>::infinity();
        std::vector<detail::SmallTsTerm> terms;
        bool nan_degrees = false;
        for (const auto v : d.fuzzified_variables) {
            for (std::uint32_t slot = d.term_base[v]; slot < d.term_base[v + 1]; ++slot) {
                const auto& term = d.terms[slot];
                detail::SmallTsTerm t;
                t.slot = slot;
                t.variable = v;
                t.height = term.height;
                t.shape = &term.shape;
                t.kind = Kind::other;
                std::visit([&](const auto& s) {
                    using S = std::decay_t<decltype(s)>;
                    const auto set = [&](Kind kind, std::initializer_list<double> p) {
                        t.kind = kind;
                        std::copy(p.begin(), p.end(), t.p);
                    };
                    // (shoulders at ±∞: the general formula, as `other`)
                    if constexpr (std::is_same_v<S, model::Triangle>) {
                        if (s.a != -inf && s.c != inf) set(Kind::triangle, {s.a, s.b, s.c});
                    } else if constexpr (std::is_same_v<S, model::Trapezoid>) {
                        if (s.a != -inf && s.d != inf) set(Kind::trapezoid, {s.a, s.b, s.c, s.d});
                    }
                    else if constexpr (std::is_same_v<S, model::Ramp>) set(Kind::ramp, {s.start, s.end});
                    // S and Z share a loop: pi_left is s_or_z with u = 0, s = 1, pi_right with u = 1, s = −1
                    else if constexpr (std::is_same_v<S, model::SShape>) set(Kind::s_z, {s.start, s.end, 0.0, 1.0});
                    else if constexpr (std::is_same_v<S, model::ZShape>) set(Kind::s_z, {s.start, s.end, 1.0, -1.0});
                    else if constexpr (std::is_same_v<S, model::PiShape>) {
                        // finite: the right half is never NaN, so a zero left half decides (below)
                        if (std::isfinite(s.bottom_left) && std::isfinite(s.top_left) && std::isfinite(s.top_right) &&
                            std::isfinite(s.bottom_right))
                            set(Kind::pi_shape, {s.bottom_left, s.top_left, s.top_right, s.bottom_right});
                    }
                    else if constexpr (std::is_same_v<S, model::Bell>) {
                        t.whole = eval::shapes::bell_whole_exponent(s.slope);
                        const double e = 2.0 * s.slope;
                        set(t.whole != 0 ? Kind::bell_whole : Kind::bell, {s.center, s.width, e, eval::pow_exponent_head(e)});
                    } else if constexpr (std::is_same_v<S, model::Gaussian>) {
                        // gauss() computes 2.0 * sd * sd the same way; a zero or infinite one
                        // (sd 0, denormal or huge) takes its other branches.
                        const double k = 2.0 * s.sd * s.sd;
                        if (s.sd != 0.0 && k != 0.0 && std::isfinite(k)) set(Kind::gaussian, {s.mean, k});
                    }
                }, term.shape);
                // Shapes within [0, 1] times a finite height: no 0·∞ in a product of memberships.
                const bool bounded = t.kind != Kind::other || std::holds_alternative<model::Gaussian>(term.shape) ||
                                     std::holds_alternative<model::Rectangle>(term.shape) ||
                                     std::holds_alternative<model::Triangle>(term.shape) ||
                                     std::holds_alternative<model::Trapezoid>(term.shape);
                nan_degrees |= !bounded || !std::isfinite(t.height);
                terms.push_back(t);
            }
        }
        std::stable_sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.kind < b.kind; });
        d.small_ts_terms = std::move(terms);
        const detail::SmallTsTerm* const all = d.small_ts_terms.data();
        for (std::uint32_t i = 0; i < d.small_ts_terms.size(); ++i) {
            if (i == 0 || all[i].kind != all[i - 1].kind) d.small_ts_groups.push_back({all[i].kind, all + i, all + i});
            d.small_ts_groups.back().end = all + i + 1;
        }
        d.small_ts_one_group = d.small_ts_groups.size() == 1;
        if (!d.small_ts_groups.empty()) d.small_ts_group = d.small_ts_groups[0];
        if (d.small_ts_groups.size() > 1) d.small_ts_second_group = d.small_ts_groups[1];
        d.small_ts_nan_degrees = nan_degrees;
    }

    /// Decides whether the weighted evaluator applies; builds its antecedents and the way each
    /// conclusion's z is found.
    void lower_weighted() {
        auto& d = *data_;
        using Z = detail::WeightedConsequent::Z;
        using Kind = detail::Term::Kind;
        if (d.blocks.size() != 1 || !d.bound_term_slot.empty() || d.outputs.empty()) return;
        const auto& block = d.blocks[0];
        if (!block.enabled || block.rule_begin != 0 || block.rule_end != d.rules.size()) return;
        // evaluate() stores each output's activated count as it finishes it: every output once.
        if (block.finished_outputs.size() + d.unwritten_outputs.size() != d.outputs.size()) return;
        if (std::any_of(d.nodes.begin(), d.nodes.end(),
                        [](const detail::Node& n) { return n.op == detail::Node::Op::output_degree; }))
            return;
        const std::size_t variable_count = engine_.variables.size();
        const auto is_input = [&](std::size_t v) {
            return v < variable_count && engine_.variables[v].kind == model::VariableKind::input;
        };
        // z read at the rule's time must be what it is when the general path finishes the output:
        // the inputs do not change in between, the outputs do.
        const auto reads_outputs = [&](const model::Membership& m) {
            if (const auto* l = std::get_if<model::Linear>(&m)) {
                const std::size_t n = std::min(l->coefficients.size(), l->inputs.size());
                for (std::size_t i = 0; i < n; ++i) {
                    const auto v = index(l->inputs[i]);
                    if (v < variable_count && !is_input(v)) return true;
                }
            } else if (const auto* f = std::get_if<model::Function>(&m)) {
                for (const auto& node : f->expr.tape) {
                    if (node.op != model::Expression::Op::variable) continue;
                    const auto v = index(node.variable);
                    if (v < variable_count && !is_input(v)) return true;
                }
            }
            return false;
        };
        std::vector<bool> later(d.outputs.size(), false);
        for (std::uint32_t o = 0; o < d.outputs.size(); ++o) {
            const auto& out = d.outputs[o];
            if (out.fuzzify_after || out.merge_singletons) return;
            if (out.defuzzifier != model::Defuzzifier::weighted_average && out.defuzzifier != model::Defuzzifier::weighted_sum)
                return;
            if (out.tsukamoto) continue;
            for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot)
                if (reads_outputs(d.terms[slot].shape)) later[o] = true;
        }
        std::vector<detail::WeightedConsequent> consequents;
        for (const auto& c : d.consequents) {
            const auto& out = d.outputs[c.output];
            detail::WeightedConsequent wc;
            wc.output = c.output;
            wc.term = c.term;
            wc.activated_begin = out.activated_begin;
            wc.hedge_begin = c.hedge_begin;
            wc.hedge_end = c.hedge_end;
            wc.weight = c.weight;
            wc.weight_variable = c.weight_variable;
            wc.plain = c.hedge_begin == c.hedge_end && c.weight == 1.0 && c.weight_variable == no_index;
            const auto& term = d.terms[out.term_begin + c.term];
            const auto& m = term.shape;
            wc.shape = &m;
            wc.height = term.height;
            const auto tsukamoto = [&](Z kind, double p0, double p1) {
                wc.z_kind = kind;
                wc.p0 = p0;
                wc.p1 = p1;
            };
            if (later[c.output]) {
                wc.z_kind = Z::later;
            } else if (out.tsukamoto) {
                if (const auto* r = std::get_if<model::Ramp>(&m)) {
                    tsukamoto(Z::ramp, r->start, r->end - r->start);
                } else if (const auto* g = std::get_if<model::Sigmoid>(&m)) {
                    tsukamoto(Z::sigmoid, g->inflection, -g->slope);
                    const bool rising = eval::inverse::sigmoid_rising(g->slope);
                    wc.low = rising ? out.low : out.high;
                    wc.high = rising ? out.high : out.low;
                }
                else if (const auto* s = std::get_if<model::SShape>(&m)) tsukamoto(Z::s_shape, s->start, s->end);
                else if (const auto* z = std::get_if<model::ZShape>(&m)) tsukamoto(Z::z_shape, z->start, z->end);
                else if (const auto* k = std::get_if<model::Concave>(&m)) tsukamoto(Z::concave, k->inflection, k->end);
                else return; // not monotonic: out.tsukamoto would be false
            } else if ((term.kind == Kind::constant || term.kind == Kind::singleton) && std::isfinite(term.p[0])) {
                wc.z_kind = Z::constant;
                wc.z = term.p[0];
            } else if (term.kind == Kind::linear) {
                wc.z_kind = Z::linear;
            } else if (term.checked_function) {
                wc.z_kind = Z::function;
                wc.tape = d.tape_steps.data() + term.tape_begin;
            } else {
                wc.z_kind = Z::value;
            }
            consequents.push_back(wc);
        }
        // Plain constant conclusions reached at the fired degree (fuzzylite carries the hedges of
        // the conclusions before them over).
        for (const auto& r : d.rules) {
            bool carried = false;
            for (std::uint32_t k = r.consequent_begin; k < r.consequent_end; ++k) {
                auto& wc = consequents[k];
                wc.fast = wc.plain && wc.z_kind == Z::constant && !carried;
                carried = carried || (d.fuzzylite_thresholds && wc.hedge_begin != wc.hedge_end);
            }
        }
        // Antecedents: flat forms as they are; hedged memberships under one norm as a chain.
        std::vector<detail::WeightedRule> rules;
        std::vector<detail::WeightedLeaf> leaves;
        std::vector<model::Hedge> hedges;
        for (const auto& r : d.rules) {
            detail::WeightedRule wr;
            wr.simple = r.simple;
            wr.weighted = r.weight != 1.0 || r.weight_variable != no_index;
            wr.consequent_begin = r.consequent_begin;
            wr.consequent_end = r.consequent_end;
            const auto first = consequents.begin() + r.consequent_begin, last = consequents.begin() + r.consequent_end;
            wr.fast = std::all_of(first, last, [](const detail::WeightedConsequent& c) { return c.fast; });
            wr.inverses = !r.simple && std::all_of(first, last, [](const detail::WeightedConsequent& c) {
                return c.plain && c.z_kind >= Z::ramp && c.z_kind <= Z::concave;
            });
            if (r.form != detail::Rule::Form::nodes && r.form != detail::Rule::Form::algebraic_sum) {
                wr.kind = detail::WeightedRule::Kind::flat;
                wr.form = r.form;
                wr.leaf_begin = r.leaf_begin;
                wr.leaf_end = r.leaf_end;
            } else if (chain(r, wr, leaves, hedges)) {
                wr.kind = detail::WeightedRule::Kind::chain;
            } else {
                wr.kind = detail::WeightedRule::Kind::nodes;
            }
            rules.push_back(wr);
        }
        std::vector<std::uint32_t> guarded_leaves;
        if (options_.skip_zero_rules) {
            for (std::size_t r = 0; r < rules.size(); ++r) {
                const std::uint64_t guard = zero_guard(d.rules[r], rules[r], leaves, hedges);
                rules[r].guard = guard;
                for (std::uint32_t slot = 0; slot < 64; ++slot)
                    if ((guard >> slot) & 1u) d.weighted_guard_end = std::max(d.weighted_guard_end, slot + 1);
                if (guard == 0) continue;
                // The membership slots of every leaf of the rule (their inputs decide whether a −0
                // can arise; each is a Triangle or Trapezoid, zero_guard).
                if (rules[r].kind == detail::WeightedRule::Kind::chain)
                    for (std::uint32_t i = rules[r].leaf_begin; i < rules[r].leaf_end; ++i) guarded_leaves.push_back(leaves[i].slot);
                else
                    for (std::uint32_t i = rules[r].leaf_begin; i < rules[r].leaf_end; ++i) guarded_leaves.push_back(d.rule_leaves[i]);
            }
        }
        const std::size_t chunks = (rules.size() + 63) / 64;
        d.weighted_all_rules.assign(chunks, 0);
        d.weighted_skips.assign(d.weighted_guard_end * chunks, 0);
        for (std::size_t r = 0; r < rules.size(); ++r) {
            const std::uint64_t bit = std::uint64_t{1} << (r % 64);
            d.weighted_all_rules[r / 64] |= bit;
            for (std::uint32_t slot = 0; slot < d.weighted_guard_end; ++slot)
                if ((rules[r].guard >> slot) & 1u) d.weighted_skips[slot * chunks + r / 64] |= bit;
        }
        d.weighted_consequents = std::move(consequents);
        d.weighted_later.assign(later.begin(), later.end());
        d.weighted_finish = block.finished_outputs;
        d.weighted_finish.insert(d.weighted_finish.end(), d.unwritten_outputs.begin(), d.unwritten_outputs.end());
        // The hedged leaves once each, grouped by their hedges: the chains read every leaf as a
        // membership slot.
        d.weighted_hedged_base = u32(d.terms.size() + 1);
        // A leaf whose outermost hedges give exactly 1 after an `any` (`x is any`, `very any`) reads
        // the membership slot after the terms', which holds 1 (hedge(any, μ) is 1 for every μ, NaN
        // too; the hedges after it see only that 1).
        const std::uint32_t one_slot = u32(d.terms.size());
        const auto always_one = [&](const detail::WeightedLeaf& l) {
            std::uint32_t h = l.hedge_end;
            while (h > l.hedge_begin && hedges[h - 1] != model::Hedge::any) --h;
            if (h == l.hedge_begin) return false;
            double v = 1.0;
            for (; h < l.hedge_end; ++h) v = eval::hedge(hedges[h], v);
            return std::bit_cast<std::uint64_t>(v) == std::bit_cast<std::uint64_t>(1.0);
        };
        std::map<std::vector<std::uint32_t>, std::uint32_t> hedged_index;
        for (const auto& wr : rules) {
            if (wr.kind != detail::WeightedRule::Kind::chain) continue;
            for (std::uint32_t i = wr.leaf_begin; i < wr.leaf_end; ++i) {
                const auto& l = leaves[i];
                if (l.hedge_begin == l.hedge_end || always_one(l)) continue;
                hedged_index.emplace(hedged_key(l, hedges), 0);
            }
        }
        // In key order: the leaves with the same hedges are neighbours.
        for (auto& [key, index] : hedged_index) {
            index = u32(d.weighted_hedged.size());
            std::vector<model::Hedge> applied;
            for (auto it = key.begin() + 1; it + 1 != key.end(); ++it) applied.push_back(static_cast<model::Hedge>(*it));
            detail::WeightedLeaf entry;
            entry.slot = key.back();
            entry.hedge_begin = u32(d.weighted_hedges.size());
            d.weighted_hedges.insert(d.weighted_hedges.end(), applied.begin(), applied.end());
            entry.hedge_end = u32(d.weighted_hedges.size());
            entry.zero_stays = unit_membership(entry.slot) && std::all_of(applied.begin(), applied.end(), keeps_zero);
            using RunKind = detail::WeightedHedgeRun::Kind;
            RunKind kind = RunKind::any_hedges;
            if (applied == std::vector<model::Hedge>{model::Hedge::very}) kind = RunKind::very;
            else if (applied == std::vector<model::Hedge>{model::Hedge::extremely}) kind = RunKind::extremely;
            else if (applied == std::vector<model::Hedge>{model::Hedge::very, model::Hedge::very}) kind = RunKind::very_very;
            else if (applied.size() == 1) kind = RunKind::single;
            auto& runs = d.weighted_hedge_runs;
            const bool same = !runs.empty() && runs.back().kind == kind &&
                              ((kind != RunKind::any_hedges && kind != RunKind::single) ||
                               std::equal(applied.begin(), applied.end(), d.weighted_hedges.begin() + d.weighted_hedged.back().hedge_begin,
                                          d.weighted_hedges.begin() + d.weighted_hedged.back().hedge_end));
            if (!same) runs.push_back({kind, applied.front(), index, index});
            ++runs.back().end;
            d.weighted_hedged.push_back(entry);
        }
        for (auto& wr : rules) {
            if (wr.kind != detail::WeightedRule::Kind::chain) continue;
            const std::uint32_t begin = u32(d.weighted_slots.size());
            for (std::uint32_t i = wr.leaf_begin; i < wr.leaf_end; ++i) {
                const auto& l = leaves[i];
                if (l.hedge_begin == l.hedge_end) {
                    d.weighted_slots.push_back(l.slot);
                    continue;
                }
                if (always_one(l)) {
                    d.weighted_slots.push_back(one_slot);
                    continue;
                }
                d.weighted_slots.push_back(d.weighted_hedged_base + hedged_index.at(hedged_key(l, hedges)));
            }
            wr.leaf_begin = begin;
            wr.leaf_end = u32(d.weighted_slots.size());
        }
        for (const auto v : d.fuzzified_variables) {
            using Kind = detail::Term::Kind;
            const auto first = d.terms.begin() + d.term_base[v], last = d.terms.begin() + d.term_base[v + 1];
            Kind kind = first == last ? Kind::other : first->kind;
            if (kind != Kind::triangle && kind != Kind::trapezoid && kind != Kind::bell && kind != Kind::gaussian)
                kind = Kind::other;
            if (std::any_of(first, last, [&](const detail::Term& t) { return t.kind != kind; })) kind = Kind::other;
            d.weighted_input_kinds.push_back(kind);
            // Parameters of magnitude at most 2¹⁰²² (finite, so never NaN from ±∞ − ±∞): no difference
            // of two of them or of x in [a, d] with one overflows, so no membership is NaN.
            bool unit = kind == Kind::triangle || kind == Kind::trapezoid;
            const std::size_t parameters = kind == Kind::triangle ? 3 : 4;
            for (std::uint32_t slot = d.term_base[v]; unit && slot < d.term_base[v + 1]; ++slot) {
                unit = unit_membership(slot);
                for (std::size_t k = 0; k < parameters; ++k) unit = unit && std::abs(d.terms[slot].p[k]) <= 0x1p1022;
            }
            d.weighted_unit_inputs.push_back(unit ? 1 : 0);
        }
        // The masks ORed as the memberships are computed: one chunk, every leaf of a guarded rule
        // in an input of Triangles or of Trapezoids (the ±0 test is then over those inputs only).
        d.weighted_slot_skips.assign(d.terms.size(), 0);
        if (chunks == 1 && d.weighted_guard_end != 0) {
            std::vector<bool> fused_slot(d.terms.size(), false);
            for (std::size_t i = 0; i < d.fuzzified_variables.size(); ++i) {
                const auto v = d.fuzzified_variables[i];
                if (d.weighted_input_kinds[i] != Kind::triangle && d.weighted_input_kinds[i] != Kind::trapezoid) continue;
                for (std::uint32_t slot = d.term_base[v]; slot < d.term_base[v + 1]; ++slot) fused_slot[slot] = true;
            }
            bool fused = true;
            for (const std::uint32_t slot : guarded_leaves) fused = fused && fused_slot[slot];
            if (fused) {
                d.weighted_fused_guards = true;
                for (std::uint32_t slot = 0; slot < d.weighted_guard_end; ++slot) d.weighted_slot_skips[slot] = d.weighted_skips[slot];
            }
        }
        lower_weighted_inverses(rules);
        d.weighted_rules = std::move(rules);
        d.weighted = true;
    }

    /// The weighted evaluator's inverse form (CompiledData::weighted_inverse), after lower_weighted
    /// built the rules and conclusions. (Its own function: inline in lower_weighted it changed
    /// GCC's splitting of shapes::gauss in this file's copy of shapes::evaluate, the one linked.)
    [[gnu::noinline]] void lower_weighted_inverses(const std::vector<detail::WeightedRule>& rules) {
        auto& d = *data_;
        using Z = detail::WeightedConsequent::Z;
        // Every rule's conclusions plain Tsukamoto ones at its degree: by output, in rule order.
        d.weighted_inverse = options_.weighted_inverses && !rules.empty() &&
                             std::all_of(rules.begin(), rules.end(),
                                         [](const detail::WeightedRule& wr) { return wr.inverses && !wr.weighted; });
        if (d.weighted_inverse) {
            d.weighted_inverse_inputs_read = false;
            for (const auto v : d.fuzzified_variables)
                for (std::uint32_t slot = d.term_base[v]; slot < d.term_base[v + 1]; ++slot) {
                    const auto& shape = d.terms[slot].shape;
                    if (std::get_if<model::Linear>(&shape) != nullptr || std::get_if<model::Function>(&shape) != nullptr)
                        d.weighted_inverse_inputs_read = true;
                }
            using RunKind = detail::WeightedInverseRun::Kind;
            auto& runs = d.weighted_inverse_runs;
            for (const std::uint32_t o : d.weighted_finish) {
                detail::WeightedInverseOutput io;
                io.output = o;
                io.activated_begin = d.outputs[o].activated_begin;
                io.variable = model::index(d.outputs[o].variable);
                io.mode = !d.outputs[o].enabled ? 0 : d.outputs[o].defuzzifier == model::Defuzzifier::weighted_sum ? 2 : 1;
                io.lock_range = d.outputs[o].lock_range;
                io.run_begin = u32(runs.size());
                for (std::uint32_t r = 0; r < rules.size(); ++r) {
                    for (std::uint32_t k = rules[r].consequent_begin; k < rules[r].consequent_end; ++k) {
                        const auto& wc = d.weighted_consequents[k];
                        if (wc.output != o) continue;
                        RunKind kind = RunKind::ramp;
                        switch (wc.z_kind) {
                        case Z::ramp: kind = RunKind::ramp; break;
                        // The degree exceeds the threshold, 1e-6 with fuzzylite's: never is_eq to 0.
                        case Z::sigmoid: kind = d.fuzzylite_thresholds ? RunKind::sigmoid_above : RunKind::sigmoid; break;
                        case Z::s_shape: kind = RunKind::s_shape; break;
                        case Z::z_shape: kind = RunKind::z_shape; break;
                        default: kind = RunKind::concave; break; // inverses: nothing else
                        }
                        double b = wc.high;
                        bool z_shape = false;
                        if ((kind == RunKind::s_shape || kind == RunKind::z_shape) && eval::inverse::second_root_past(wc.p0, wc.p1)) {
                            // height·pi_left(b) = height·1, height·pi_right(b) = height·0, computed as then.
                            z_shape = kind == RunKind::z_shape;
                            b = wc.height * (z_shape ? 0.0 : 1.0);
                            kind = RunKind::shape_past;
                        }
                        const bool sigmoid = wc.z_kind == Z::sigmoid;
                        d.weighted_inverses.push_back({r, wc.term, wc.p0, wc.p1, sigmoid ? wc.low : wc.height, b, z_shape});
                        if (u32(runs.size()) == io.run_begin || runs.back().kind != kind)
                            runs.push_back({kind, u32(d.weighted_inverses.size() - 1), u32(d.weighted_inverses.size() - 1)});
                        ++runs.back().end;
                    }
                }
                io.run_end = u32(runs.size());
                d.weighted_inverse_outputs.push_back(io);
            }
            // One-leaf flat antecedents: the degrees are memberships, copied (flat_degree of one
            // leaf; its NaN-to-0 never applies there). A zero guard would only write the +0 that
            // the copy gives too: the guards are not used.
            if (options_.weighted_inverse_leaves) {
                std::vector<std::uint32_t> leaves;
                for (const detail::WeightedRule& wr : rules) {
                    if (wr.kind != detail::WeightedRule::Kind::flat || wr.leaf_end != wr.leaf_begin + 1) break;
                    leaves.push_back(d.rule_leaves[wr.leaf_begin]);
                }
                if (leaves.size() == rules.size()) {
                    d.weighted_inverse_leaves = std::move(leaves);
                    for (std::size_t i = 0; i < d.fuzzified_variables.size(); ++i) {
                        const auto v = d.fuzzified_variables[i];
                        std::uint8_t whole = 0;
                        if (d.weighted_input_kinds[i] == detail::Term::Kind::bell) {
                            // With a finite center and height and a finite non-zero width a Bell
                            // is never NaN at an x that is not: (x − c)/w is a number or ±∞, and
                            // 1/(1 + |…|ᵉ) is in [0, 1].
                            const double e = d.terms[d.term_base[v]].p[3];
                            bool same = e == 2.0 || e == 4.0 || e == 6.0 || e == 8.0;
                            for (std::uint32_t slot = d.term_base[v]; same && slot < d.term_base[v + 1]; ++slot) {
                                const detail::Term& t = d.terms[slot];
                                same = t.p[3] == e && std::isfinite(t.p[0]) && std::isfinite(t.p[1]) && t.p[1] != 0.0 &&
                                       std::isfinite(t.height);
                            }
                            if (same) whole = static_cast<std::uint8_t>(e);
                        }
                        d.weighted_inverse_bell_whole.push_back(whole);
                    }
                }
            }
        }
    }

    /// A hedged leaf's identity for sharing: its hedge count, its hedges, its slot (so the map
    /// orders the leaves with the same hedges next to each other).
    static std::vector<std::uint32_t> hedged_key(const detail::WeightedLeaf& l, const std::vector<model::Hedge>& hedges) {
        std::vector<std::uint32_t> key{l.hedge_end - l.hedge_begin};
        for (std::uint32_t h = l.hedge_begin; h < l.hedge_end; ++h) key.push_back(static_cast<std::uint32_t>(hedges[h]));
        key.push_back(l.slot);
        return key;
    }

    /// Whether a hedge gives +0 at +0 (and maps [0, 1] into itself, as every hedge does).
    static bool keeps_zero(model::Hedge h) {
        return h == model::Hedge::very || h == model::Hedge::extremely || h == model::Hedge::somewhat ||
               h == model::Hedge::seldom;
    }

    /// Whether the membership in `slot` is in [0, 1] and, unless the input is ±0, +0 or positive
    /// (never −0, which only (x − a) or (c − x) with x and a parameter both zeros gives): an
    /// unbound Triangle or Trapezoid with ordered parameters and a height in [+0, 1].
    bool unit_membership(std::uint32_t slot) const {
        const auto& term = data_->terms[slot];
        using Kind = detail::Term::Kind;
        if (term.bound || !(term.height >= 0.0 && term.height <= 1.0) || std::signbit(term.height)) return false;
        const std::size_t n = term.kind == Kind::triangle ? 3 : term.kind == Kind::trapezoid ? 4 : 0;
        if (n == 0) return false;
        for (std::size_t i = 1; i < n; ++i)
            if (!(term.p[i - 1] <= term.p[i])) return false; // also false on NaN
        return true;
    }

    /// The guard of a rule on the weighted evaluator (WeightedRule::guard): its leaves whose being
    /// 0 makes the degree +0 bit for bit when no input is ±0 (evaluate() skips nothing then). With
    /// every leaf a unit membership, every hedged leaf is
    /// in [+0, 1] (each hedge maps [0, 1] into itself and never gives −0) and so is every partial
    /// T-norm (up to a rounding above 1 for EPROD and HPROD, still below 2); each T-norm then gives
    /// exactly +0 when one operand is +0 and the other is in [+0, 2), and very, extremely, somewhat
    /// and seldom keep +0 at +0 (not, any do not). MIN and PROD of plain leaves likewise. No NaN
    /// can arise, so the degree is the +0 that the general path stores.
    std::uint64_t zero_guard(const detail::Rule& rule, const detail::WeightedRule& wr,
                             const std::vector<detail::WeightedLeaf>& leaves, const std::vector<model::Hedge>& hedges) const {
        const auto& d = *data_;
        using Form = detail::Rule::Form;
        using Kind = detail::WeightedRule::Kind;
        std::uint64_t guard = 0;
        const auto add = [&](std::uint32_t slot) {
            if (slot < 64) guard |= std::uint64_t{1} << slot;
        };
        if (wr.kind == Kind::flat) {
            if (rule.form != Form::leaf && rule.form != Form::minimum && rule.form != Form::product) return 0;
            for (std::uint32_t i = rule.leaf_begin; i < rule.leaf_end; ++i)
                if (!unit_membership(d.rule_leaves[i])) return 0;
            for (std::uint32_t i = rule.leaf_begin; i < rule.leaf_end; ++i) add(d.rule_leaves[i]);
            return guard;
        }
        if (wr.kind != Kind::chain || (wr.op != detail::Node::Op::membership && wr.op != detail::Node::Op::t_norm)) return 0;
        if (wr.op == detail::Node::Op::t_norm) {
            using model::TNorm;
            switch (static_cast<TNorm>(wr.code)) {
            case TNorm::minimum: case TNorm::product: case TNorm::bounded_difference: case TNorm::drastic_product:
            case TNorm::einstein_product: case TNorm::hamacher_product: case TNorm::nilpotent_minimum: break;
            default: return 0;
            }
        }
        for (std::uint32_t i = wr.leaf_begin; i < wr.leaf_end; ++i)
            if (!unit_membership(leaves[i].slot)) return 0;
        for (std::uint32_t i = wr.leaf_begin; i < wr.leaf_end; ++i) {
            const auto& l = leaves[i];
            if (std::all_of(hedges.begin() + l.hedge_begin, hedges.begin() + l.hedge_end, keeps_zero)) add(l.slot);
        }
        return guard;
    }

    /// A rule's nodes as a chain (WeightedRule): a hedged membership, or a left chain
    /// op(op(l₀, l₁), l₂)… of one T-norm or S-norm whose right operands are hedged memberships.
    /// False (nothing appended) for any other tree.
    bool chain(const detail::Rule& r, detail::WeightedRule& wr, std::vector<detail::WeightedLeaf>& leaves,
               std::vector<model::Hedge>& hedges) const {
        const auto& d = *data_;
        using Op = detail::Node::Op;
        const std::size_t leaves_mark = leaves.size(), hedges_mark = hedges.size();
        // A hedged membership rooted at node i, appended to leaves.
        const auto leaf = [&](std::uint32_t i) {
            std::vector<model::Hedge> applied; // outermost first
            while (d.nodes[i].op == Op::hedge) {
                applied.push_back(static_cast<model::Hedge>(d.nodes[i].code));
                i = d.nodes[i].a;
            }
            if (d.nodes[i].op != Op::membership) return false;
            detail::WeightedLeaf l;
            l.slot = d.nodes[i].a;
            l.hedge_begin = u32(hedges.size());
            hedges.insert(hedges.end(), applied.rbegin(), applied.rend());
            l.hedge_end = u32(hedges.size());
            leaves.push_back(l);
            return true;
        };
        const auto give_up = [&] {
            leaves.resize(leaves_mark);
            hedges.resize(hedges_mark);
            return false;
        };
        std::uint32_t root = r.node_end - 1;
        const Op op = d.nodes[root].op;
        wr.leaf_begin = u32(leaves.size());
        if (op == Op::hedge || op == Op::membership) {
            if (!leaf(root)) return give_up();
            wr.op = Op::membership;
            wr.leaf_end = u32(leaves.size());
            return true;
        }
        if (op != Op::t_norm && op != Op::s_norm) return give_up();
        const std::uint8_t code = d.nodes[root].code;
        // Walk down the left spine, then append the leaves left to right.
        std::vector<std::uint32_t> right;
        std::uint32_t i = root;
        while (d.nodes[i].op == op && d.nodes[i].code == code) {
            right.push_back(d.nodes[i].b);
            i = d.nodes[i].a;
        }
        if (!leaf(i)) return give_up();
        for (auto it = right.rbegin(); it != right.rend(); ++it)
            if (!leaf(*it)) return give_up();
        wr.op = op;
        wr.code = code;
        wr.leaf_end = u32(leaves.size());
        return true;
    }

    /// Recognises antecedents that are one membership, or memberships joined by one MIN, MAX or
    /// (as a left-to-right chain) PROD operator, so evaluate() skips the node interpreter.
    void flatten(detail::Rule& r) {
        auto& d = *data_;
        using Op = detail::Node::Op;
        const std::size_t leaves_mark = d.rule_leaves.size();
        const auto give_up = [&] { d.rule_leaves.resize(leaves_mark); };
        r.leaf_begin = u32(leaves_mark);
        Op op = Op::membership;
        std::uint8_t code = 0;
        bool left_chain = true;
        std::uint32_t chain = r.node_begin;
        for (std::uint32_t i = r.node_begin; i < r.node_end; ++i) {
            const auto& n = d.nodes[i];
            if (n.op == Op::membership) {
                d.rule_leaves.push_back(n.a);
                continue;
            }
            if (n.op != Op::t_norm && n.op != Op::s_norm) return give_up();
            if (op == Op::membership) {
                op = n.op;
                code = n.code;
            } else if (n.op != op || n.code != code) {
                return give_up();
            }
            // A left chain: leaf, leaf, op(0, 1), leaf, op(previous op, leaf), ...
            left_chain = left_chain && n.a == chain && n.b == i - 1 && i - 1 != chain &&
                         d.nodes[i - 1].op == Op::membership;
            chain = i;
        }
        const std::size_t count = d.rule_leaves.size() - leaves_mark;
        using Form = detail::Rule::Form;
        Form form = Form::nodes;
        if (op == Op::membership) form = count == 1 ? Form::leaf : Form::nodes;
        else if (op == Op::t_norm && code == static_cast<std::uint8_t>(model::TNorm::minimum)) form = Form::minimum;
        else if (op == Op::s_norm && code == static_cast<std::uint8_t>(model::SNorm::maximum)) form = Form::maximum;
        else if (op == Op::t_norm && code == static_cast<std::uint8_t>(model::TNorm::product) && left_chain)
            form = Form::product;
        else if (op == Op::s_norm && code == static_cast<std::uint8_t>(model::SNorm::algebraic_sum) && left_chain &&
                 options_.flat_algebraic_sum)
            form = Form::algebraic_sum;
        if (form == Form::nodes) return give_up();
        r.form = form;
        r.leaf_end = u32(d.rule_leaves.size());
    }

    /// What the curved exact defuzzifier of the output computes without the degrees.
    void prepare_curved(detail::Output& out) {
        const auto& d = *data_;
        if (!options_.prepare_curved_outputs || out.piecewise_linear) return;
        std::vector<const model::Membership*> shapes;
        for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot)
            shapes.push_back(d.terms[slot].bound ? nullptr : &d.terms[slot].shape);
        out.curved = eval::prepare_curved(out.defuzzifier, shapes, detail::aggregation_of(out, d.model.nsum_mode));
    }

    /// Precomputes the vertex lists of an output the piecewise-linear defuzzifier handles.
    void lower_piecewise_linear(detail::Output& out) {
        auto& d = *data_;
        if (out.resolution != 0 || !model::is_integral(out.defuzzifier) ||
            !eval::pl::applies(out.defuzzifier, out.activation, out.accumulation))
            return;
        const std::size_t mark = d.pl_vertices.size();
        std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges; // per term: begin, count
        for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot) {
            const auto& term = d.terms[slot];
            const auto& m = term.shape;
            const std::size_t begin = d.pl_vertices.size();
            ranges.emplace_back(u32(begin), 0u);
            // No area: the general path skips them too.
            if (std::holds_alternative<model::Singleton>(m) || std::holds_alternative<model::Singletons>(m) ||
                std::holds_alternative<model::Linear>(m))
                continue;
            const std::size_t cap = eval::pl::vertex_capacity(m);
            std::optional<std::size_t> count;
            if (!term.bound && cap > 0) {
                d.pl_vertices.resize(begin + cap);
                count = eval::pl::build(m, term.height, out.low, out.high, d.pl_vertices.data() + begin);
            }
            if (!count) {
                d.pl_vertices.resize(mark);
                return;
            }
            d.pl_vertices.resize(begin + *count);
            ranges.back().second = u32(*count);
        }
        for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot) {
            d.terms[slot].pl_begin = ranges[slot - out.term_begin].first;
            d.terms[slot].pl_count = ranges[slot - out.term_begin].second;
            d.terms[slot].pl_form = eval::pl::form_of(d.pl_vertices.data() + d.terms[slot].pl_begin, d.terms[slot].pl_count);
        }
        out.piecewise_linear = true;
        d.max_pl_terms = std::max<std::size_t>(d.max_pl_terms, out.term_end - out.term_begin);
        if (options_.partition_centroid && out.defuzzifier == model::Defuzzifier::centroid) {
            std::vector<eval::pl::Input> listed;
            std::vector<std::uint32_t> slots;
            for (std::uint32_t slot = out.term_begin; slot < out.term_end; ++slot) {
                const auto& term = d.terms[slot];
                if (term.pl_count == 0) continue;
                listed.push_back({d.pl_vertices.data() + term.pl_begin, term.pl_count, 0, 1.0, &term.pl_form});
                slots.push_back(slot);
            }
            std::vector<std::uint8_t> overlaps(listed.size(), 0);
            // evaluate() tests an overlap against the slot before (a term without area between
            // two that overlap: the list instead).
            bool adjacent = eval::pl::partition_of(listed, overlaps);
            for (std::size_t k = 1; k < slots.size(); ++k) adjacent &= overlaps[k] == 0 || slots[k - 1] + 1 == slots[k];
            if (adjacent) {
                out.pl_partition = true;
                for (std::size_t k = 1; k < slots.size(); ++k) d.terms[slots[k]].pl_overlaps_previous = overlaps[k] != 0;
            }
        }
    }

    const model::Engine& engine_;
    const CompileOptions& options_;
    std::shared_ptr<detail::CompiledData> data_;
    std::vector<std::uint32_t> last_writer_, first_writer_, crisp_feedback_;
};

} // namespace

CompiledEngine compile(const model::Engine& engine, const CompileOptions& options) {
    return CompiledEngine(Lowering(engine, options).run());
}

} // namespace fuzzy
