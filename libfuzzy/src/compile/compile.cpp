// SPDX-License-Identifier: MIT
#include "compile/compiled_data.hpp"
#include "eval/kernels.hpp"

#include <algorithm>
#include <optional>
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
        if (form == Form::nodes) return give_up();
        r.form = form;
        r.leaf_end = u32(d.rule_leaves.size());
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
        }
        out.piecewise_linear = true;
        d.max_pl_terms = std::max<std::size_t>(d.max_pl_terms, out.term_end - out.term_begin);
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
