// SPDX-License-Identifier: MIT
#include "semantic/lint.hpp"

#include "eval/norms.hpp"
#include "semantic/intervals.hpp"
#include "semantic/names.hpp"
#include "semantic/terms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace fuzzy::semantic::detail {
namespace {

using model::ConditionNode;

/// The region where a rule antecedent can be > 0: a union of boxes, each a set per variable
/// (a variable missing from a box is unconstrained). nullopt = unknown (treated as everywhere).
using Box = std::map<std::uint32_t, IntervalSet>;
using Region = std::optional<std::vector<Box>>;

constexpr std::size_t max_boxes = 512;

class Analysis {
public:
    Analysis(Context& cx, const EngineState& st) : cx_(cx), st_(st) {
        for (const auto& v : st.engine.variables) {
            ranges_.push_back(IntervalSet::of({v.range_low, v.range_high, std::isfinite(v.range_low),
                                               std::isfinite(v.range_high)}));
            std::vector<TermSets> sets;
            for (const auto& t : v.terms) sets.push_back(term_sets(t));
            terms_.push_back(std::move(sets));
        }
    }

    void run() {
        const auto& e = st_.engine;
        lint_names();
        lint_usage();
        lint_operators();
        lint_activation_poles();
        lint_ranges();
        lint_coverage();
        for (std::size_t b = 0; b < e.blocks.size(); ++b) {
            lint_duplicates(b);
            lint_dead_rules(b);
            lint_no_rule_fires(b);
        }
    }

private:
    Context& cx_;
    const EngineState& st_;
    std::vector<IntervalSet> ranges_;
    std::vector<std::vector<TermSets>> terms_;
    std::vector<IntervalSet> gaps_ = std::vector<IntervalSet>(st_.engine.variables.size());

    [[nodiscard]] const model::Variable& var(std::uint32_t i) const { return st_.engine.variables[i]; }

    // --- names and usage ---------------------------------------------------------------------

    void lint_names() {
        const auto& vars = st_.engine.variables;
        // Lower-cased name → the first name spelled that way (one report per differing spelling).
        std::map<std::string, std::size_t> seen_vars;
        for (std::size_t i = 0; i < vars.size(); ++i) {
            auto [it, fresh] = seen_vars.emplace(to_lower(vars[i].name), i);
            if (!fresh && vars[it->second].name != vars[i].name) {
                const std::size_t j = it->second;
                Diagnostic d = make_diagnostic(DiagId::case_only_difference, vars[i].name_span,
                                               fmt::format("variables '{}' and '{}' differ only in case",
                                                           vars[i].name, vars[j].name));
                d.notes.push_back({vars[j].name_span, fmt::format("'{}' is declared here", vars[j].name)});
                cx_.lint(std::move(d));
            }
            const auto& terms = vars[i].terms;
            std::map<std::string, std::size_t> seen_terms;
            for (std::size_t a = 0; a < terms.size(); ++a) {
                auto [at, first] = seen_terms.emplace(to_lower(terms[a].name), a);
                if (!first && terms[at->second].name != terms[a].name) {
                    const std::size_t b = at->second;
                    Diagnostic d = make_diagnostic(DiagId::case_only_difference, terms[a].name_span,
                                                   fmt::format("terms '{}' and '{}' of '{}' differ only in case",
                                                               terms[a].name, terms[b].name, vars[i].name));
                    d.notes.push_back({terms[b].name_span, fmt::format("'{}' is defined here", terms[b].name)});
                    cx_.lint(std::move(d));
                }
            }
        }
    }

    void lint_usage() {
        const auto& vars = st_.engine.variables;
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const auto& v = vars[i];
            const auto& info = st_.info[i];
            const bool is_input = v.kind == model::VariableKind::input;
            if (is_input && !info.used_in_rules) {
                cx_.lint(make_diagnostic(DiagId::unused_variable, v.name_span,
                                         fmt::format("input '{}' is not used by any rule", v.name)));
                continue;
            }
            if (!is_input && !info.assigned && (info.defuzzify != nullptr || st_.from_model)) {
                cx_.lint(make_diagnostic(DiagId::unassigned_output, v.name_span,
                                         fmt::format("no rule assigns output '{}'", v.name)));
                continue;
            }
            for (std::size_t t = 0; t < v.terms.size() && t < info.term_used.size(); ++t) {
                if (info.term_used[t]) continue;
                cx_.lint(make_diagnostic(DiagId::unused_term, v.terms[t].name_span,
                                         fmt::format("term '{}' of '{}' is not used by any rule", v.terms[t].name,
                                                     v.name)));
            }
        }
    }

    // --- EPROD activation of degrees or heights above 1 ------------------------------------------

    /// An upper bound on a degree after hedge h, from an upper bound u on the degree before it
    /// (degrees are ≥ 0). On [0, 1] every hedge but `not` and `any` is non-decreasing, so the bound
    /// is the hedge of u; so is it above 1 for `very` and `somewhat`. Above 1 (term heights above
    /// 1, which only FLL allows) `extremely` falls again, so 1 bounds it, and `seldom` is NaN, which
    /// the rules take as 0.
    static double hedged_bound(model::Hedge h, double u) {
        using model::Hedge;
        if (h == Hedge::negation || h == Hedge::any) return 1.0;
        if (u <= 1.0 || h == Hedge::very || h == Hedge::somewhat) return eval::hedge(h, u);
        return 1.0;
    }

    /// An upper bound on a term's membership: its height times the shape's peak (1, the largest y
    /// of Points and Singletons, a Constant's value; unknown, infinity, for Linear and Function).
    static double peak_bound(const model::Term& t) {
        double peak = 1.0;
        if (const auto* p = std::get_if<model::Points>(&t.shape); p && !p->y.empty())
            peak = *std::max_element(p->y.begin(), p->y.end());
        else if (const auto* q = std::get_if<model::Singletons>(&t.shape); q && !q->y.empty())
            peak = *std::max_element(q->y.begin(), q->y.end());
        else if (const auto* c = std::get_if<model::Constant>(&t.shape))
            peak = c->value;
        else if (std::holds_alternative<model::Linear>(t.shape) || std::holds_alternative<model::Function>(t.shape))
            peak = std::numeric_limits<double>::infinity();
        return std::max(0.0, t.height) * std::max(0.0, peak);
    }

    /// An upper bound on a rule's degree (its antecedent times its weight): its terms' peaks
    /// (peak_bound), hedged; the norms keep [0, 1], and above it MIN, MAX and PROD are followed
    /// exactly (infinity for the others: unknown).
    [[nodiscard]] double antecedent_bound(const model::RuleBlock& block, const model::Rule& r) const {
        std::vector<double> u(r.nodes.size(), 1.0);
        for (std::size_t i = 0; i < r.nodes.size(); ++i) {
            const auto& n = r.nodes[i];
            switch (n.kind) {
            case ConditionNode::Kind::proposition: {
                double b = 1.0;
                if (n.variable != model::VariableId::none && n.term != model::TermId::none &&
                    index(n.term) < st_.engine.variable(n.variable).terms.size())
                    b = peak_bound(st_.engine.variable(n.variable).terms[index(n.term)]);
                for (auto h = n.hedges.rbegin(); h != n.hedges.rend(); ++h) b = hedged_bound(*h, b);
                u[i] = b;
                break;
            }
            case ConditionNode::Kind::degree: u[i] = 1.0; break;
            case ConditionNode::Kind::negation: u[i] = 1.0; break;
            case ConditionNode::Kind::conjunction: case ConditionNode::Kind::disjunction: {
                const double a = n.a < i ? u[n.a] : 1.0, b = n.b < i ? u[n.b] : 1.0;
                if (a <= 1.0 && b <= 1.0) { u[i] = 1.0; break; }
                const bool conj = n.kind == ConditionNode::Kind::conjunction;
                if (conj && block.conjunction == model::TNorm::minimum) u[i] = std::min(a, b);
                else if (conj && block.conjunction == model::TNorm::product) u[i] = a * b;
                else if (!conj && block.disjunction == model::SNorm::maximum) u[i] = std::max(a, b);
                else u[i] = std::numeric_limits<double>::infinity();
                break;
            }
            }
        }
        return (u.empty() ? 1.0 : u.back()) * std::max(0.0, r.weight);
    }

    /// EPROD(d, v) = dv/((2 − d) + (d − 1)v): at a degree d ≥ 2, or on a term of height above 2,
    /// the denominator changes sign inside [0, height], so the activated term is negative or has a
    /// pole and the output's integral does not exist (the evaluator answers DEFAULT there). Only
    /// reachable with term heights above 1.
    void lint_activation_poles() {
        const auto& e = st_.engine;
        for (const auto& block : e.blocks) {
            if (block.activation != model::TNorm::einstein_product) continue;
            for (const auto& r : block.rules) {
                const double rule_bound = antecedent_bound(block, r);
                double running = rule_bound;
                for (const auto& c : r.consequents) {
                    if (c.variable == model::VariableId::none) continue;
                    const auto& v = e.variable(c.variable);
                    if (v.kind != model::VariableKind::output || !model::is_integral(v.defuzzifier)) continue;
                    // fuzzylite hedges the running degree (evaluate.cpp); the others each conclusion alone.
                    double u = e.dialect == model::Dialect::fuzzylite ? running : rule_bound;
                    for (auto h = c.hedges.rbegin(); h != c.hedges.rend(); ++h) u = hedged_bound(*h, u);
                    running = u;
                    u *= std::max(0.0, c.weight);
                    const double height =
                        c.term != model::TermId::none && index(c.term) < v.terms.size() ? v.terms[index(c.term)].height : 1.0;
                    const std::string term = c.term != model::TermId::none && index(c.term) < v.terms.size()
                                                 ? v.terms[index(c.term)].name : v.name;
                    const std::string shown = height == 1.0 ? fmt::format("'{}'", term)
                                                            : fmt::format("'{}' (height {})", term, number_text(height));
                    // Exact evaluation answers DEFAULT there; sampling (fuzzylite's way) some number.
                    const std::string outcome =
                        v.resolution == 0 ? fmt::format("'{}' then takes its DEFAULT", v.name)
                                          : fmt::format("sampling '{}' at {} points then gives an arbitrary number",
                                                        v.name, v.resolution);
                    std::string message;
                    if (height > 2.0) // the denominator 2 − h at degrees near 0
                        message = fmt::format("rule '{}' activates {} under EPROD, where the activated term "
                                              "has a pole at degrees up to {}; {}",
                                              r.label, shown, number_text((height - 2.0) / (height - 1.0)), outcome);
                    else if (u >= 2.0 || !((2.0 - u) + height * (u - 1.0) > 0.0)) // at the largest degree
                        message = fmt::format("rule '{}' can activate {} at {} under EPROD, where the activated term "
                                              "has a pole or turns negative; {}",
                                              r.label, shown,
                                              std::isfinite(u) ? fmt::format("degree {}", number_text(u)) : "degrees above 2",
                                              outcome);
                    if (message.empty()) continue;
                    cx_.lint(make_diagnostic(DiagId::undefined_activation, c.span.is_valid() ? c.span : r.span,
                                             std::move(message)));
                }
            }
        }
    }

    void lint_operators() {
        const auto& e = st_.engine;
        for (std::size_t b = 0; b < e.blocks.size(); ++b) {
            const auto& block = e.blocks[b];
            const auto& given = st_.block_settings[b];
            if (cx_.dialect() != model::Dialect::jfuzzylogic && given.and_given && given.or_given &&
                dual_of(block.conjunction) != block.disjunction) {
                Diagnostic d = make_diagnostic(
                    DiagId::non_dual_operators, given.or_span,
                    fmt::format("OR : {} is not the De Morgan dual of AND : {}{}", name_of(block.disjunction),
                                name_of(block.conjunction),
                                dual_of(block.conjunction)
                                    ? fmt::format(" (its dual is {})", name_of(*dual_of(block.conjunction)))
                                    : std::string()));
                if (given.and_span != given.or_span) d.notes.push_back({given.and_span, "AND is set here"});
                cx_.lint(std::move(d));
            }
            // ACCU given both in DEFUZZIFY and in a rule block that writes the output: the
            // variable's wins.
            if (!given.accu_given) continue;
            std::vector<bool> reported(e.variables.size(), false);
            for (const auto& r : block.rules) {
                for (const auto& c : r.consequents) {
                    if (c.variable == model::VariableId::none || reported[index(c.variable)]) continue;
                    const auto& v = e.variable(c.variable);
                    if (!v.accumulation || *v.accumulation == block.accumulation) continue;
                    reported[index(c.variable)] = true;
                    Diagnostic d = make_diagnostic(
                        DiagId::conflicting_accumulation, st_.info[index(c.variable)].accumulation_span,
                        fmt::format("ACCU : {} of '{}' overrides the rule block's ACCU : {}",
                                    name_of(*v.accumulation), v.name, name_of(block.accumulation)));
                    d.notes.push_back({given.accu_span, "the rule block's ACCU is here"});
                    cx_.report(std::move(d));
                }
            }
        }
    }

    void lint_ranges() {
        const auto& vars = st_.engine.variables;
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const auto& v = vars[i];
            if (!v.range_given) continue;
            for (const auto& t : v.terms) {
                // Crisp output values (Takagi-Sugeno) have no membership support to compare.
                if (std::holds_alternative<model::Linear>(t.shape) || std::holds_alternative<model::Function>(t.shape) ||
                    std::holds_alternative<model::Constant>(t.shape))
                    continue;
                const auto u = term_universe(t);
                const IntervalSet support = terms_[i][&t - v.terms.data()].support;
                if (!support.intersect(ranges_[i]).empty() || !u) continue;
                cx_.lint(make_diagnostic(DiagId::term_outside_range, t.span,
                                         fmt::format("term '{}' lies outside the range [{}, {}] of '{}'", t.name,
                                                     number_text(v.range_low), number_text(v.range_high), v.name)));
            }
        }
    }

    void lint_coverage() {
        const auto& vars = st_.engine.variables;
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const auto& v = vars[i];
            if (v.kind != model::VariableKind::input || !v.range_given || v.terms.empty()) continue;
            if (!std::isfinite(v.range_low) || !std::isfinite(v.range_high) || v.range_low >= v.range_high) continue;
            IntervalSet covered;
            for (const auto& s : terms_[i]) covered = covered.unite(s.support);
            const IntervalSet gaps = covered.complement().intersect(ranges_[i]);
            for (const Interval& g : gaps.parts()) {
                if (!(g.hi > g.lo)) continue; // a single point between touching feet
                gaps_[i].add(g);
                const SourceSpan at = st_.info[i].header_span.is_valid() ? st_.info[i].header_span : v.name_span;
                cx_.lint(make_diagnostic(DiagId::coverage_gap, at,
                                         fmt::format("'{}' in [{}, {}] has membership 0 in every term", v.name,
                                                     number_text(g.lo), number_text(g.hi))));
            }
        }
    }

    // --- rules ---------------------------------------------------------------------------------

    /// A canonical text of the subtree at `i`, to compare antecedents.
    std::string key(const model::Rule& r, std::uint32_t i) const {
        const ConditionNode& n = r.nodes[i];
        std::string hedges;
        for (auto h : n.hedges) hedges += fmt::format("{}.", static_cast<int>(h));
        switch (n.kind) {
        case ConditionNode::Kind::proposition:
            return fmt::format("p{}:{}:{}", index(n.variable), index(n.term), hedges);
        case ConditionNode::Kind::degree: return fmt::format("d{}:{}", index(n.variable), hedges);
        case ConditionNode::Kind::negation: return "!(" + key(r, n.a) + ")";
        case ConditionNode::Kind::conjunction: return "&(" + key(r, n.a) + "," + key(r, n.b) + ")";
        case ConditionNode::Kind::disjunction: return "|(" + key(r, n.a) + "," + key(r, n.b) + ")";
        }
        return "?";
    }

    static std::string rule_name(const model::Rule& r) {
        return r.label.empty() ? std::string("this rule") : fmt::format("rule '{}'", r.label);
    }

    void lint_duplicates(std::size_t b) {
        const auto& rules = st_.engine.blocks[b].rules;
        std::map<std::string, std::vector<std::size_t>> by_antecedent;
        for (std::size_t i = 0; i < rules.size(); ++i) {
            if (rules[i].nodes.empty()) continue;
            const std::string k = key(rules[i], static_cast<std::uint32_t>(rules[i].nodes.size() - 1));
            auto& earlier = by_antecedent[k];
            for (std::size_t j : earlier) {
                const auto& a = rules[j];
                const auto& r = rules[i];
                auto same = [](const model::Consequent& x, const model::Consequent& y) {
                    return x.variable == y.variable && x.term == y.term && x.hedges == y.hedges &&
                           x.weight == y.weight && x.weight_variable == y.weight_variable;
                };
                const bool duplicate = a.consequents.size() == r.consequents.size() &&
                                       std::is_permutation(a.consequents.begin(), a.consequents.end(),
                                                           r.consequents.begin(), same) &&
                                       a.weight == r.weight && a.weight_variable == r.weight_variable;
                if (duplicate) {
                    Diagnostic d = make_diagnostic(DiagId::duplicate_rule, r.span,
                                                   fmt::format("{} repeats {}", rule_name(r), rule_name(a)));
                    d.notes.push_back({a.span, "the same rule is here"});
                    cx_.lint(std::move(d));
                    break;
                }
                bool conflict = false;
                std::string what;
                if (a.weight == r.weight && a.weight_variable == r.weight_variable) {
                    for (const auto& x : r.consequents) {
                        for (const auto& y : a.consequents) {
                            if (x.variable == y.variable && x.term != y.term && x.weight == y.weight &&
                                x.variable != model::VariableId::none && x.term != model::TermId::none &&
                                y.term != model::TermId::none) {
                                const auto& v = st_.engine.variable(x.variable);
                                what = fmt::format("'{}' is '{}' here but '{}' there", v.name,
                                                   v.terms[index(x.term)].name, v.terms[index(y.term)].name);
                                conflict = true;
                            }
                        }
                    }
                }
                if (conflict) {
                    Diagnostic d = make_diagnostic(DiagId::conflicting_rules, r.span,
                                                   fmt::format("{} has the same condition as {}, but {}",
                                                               rule_name(r), rule_name(a), what));
                    d.notes.push_back({a.span, "the other rule is here"});
                    cx_.lint(std::move(d));
                    break;
                }
            }
            earlier.push_back(i);
        }
    }

    static bool box_empty(const Box& b) {
        return std::any_of(b.begin(), b.end(), [](const auto& kv) { return kv.second.empty(); });
    }

    /// The pairwise intersection of two unions of boxes; nullopt past max_boxes.
    static std::optional<std::vector<Box>> intersect(const std::vector<Box>& a, const std::vector<Box>& b) {
        std::vector<Box> out;
        for (const Box& x : a) {
            for (const Box& y : b) {
                Box z = x;
                bool empty = false;
                for (const auto& [v, set] : y) {
                    auto it = z.find(v);
                    if (it == z.end()) it = z.emplace(v, set).first;
                    else it->second = it->second.intersect(set);
                    if (it->second.empty()) empty = true;
                }
                if (!empty) out.push_back(std::move(z));
                if (out.size() > max_boxes) return std::nullopt;
            }
        }
        return out;
    }

    /// The complement (within the variables' ranges) of a union of boxes; nullopt past max_boxes.
    std::optional<std::vector<Box>> complement(const std::vector<Box>& boxes) const {
        std::vector<Box> result{Box{}};
        for (const Box& b : boxes) {
            if (box_empty(b)) continue;     // nowhere: its complement is everything
            if (b.empty()) return std::vector<Box>{}; // everywhere
            std::vector<Box> outside;
            for (const auto& [v, set] : b) outside.push_back(Box{{v, set.complement().intersect(ranges_[v])}});
            auto next = intersect(result, outside);
            if (!next) return std::nullopt;
            result = std::move(*next);
        }
        return result;
    }

    /// Where the subtree at `i` can be > 0 (over-approximated); nullopt = anywhere.
    Region region(const model::Rule& r, std::uint32_t i) const {
        const ConditionNode& n = r.nodes[i];
        switch (n.kind) {
        case ConditionNode::Kind::proposition: {
            if (n.variable == model::VariableId::none || n.term == model::TermId::none) return std::nullopt;
            const TermSets s = apply_hedges(terms_[index(n.variable)][index(n.term)], n.hedges);
            return std::vector<Box>{Box{{index(n.variable), s.support.intersect(ranges_[index(n.variable)])}}};
        }
        case ConditionNode::Kind::negation: return complement(core(r, n.a)); // 1 − a > 0 where a < 1
        case ConditionNode::Kind::conjunction: {
            Region a = region(r, n.a), b = region(r, n.b);
            if (!a) return b;
            if (!b) return a;
            return intersect(*a, *b); // every t-norm is 0 when one side is
        }
        case ConditionNode::Kind::disjunction: {
            Region a = region(r, n.a), b = region(r, n.b);
            if (!a || !b) return std::nullopt;
            a->insert(a->end(), b->begin(), b->end());
            if (a->size() > max_boxes) return std::nullopt;
            return a;
        }
        case ConditionNode::Kind::degree: return std::nullopt;
        }
        return std::nullopt;
    }

    /// Where the subtree at `i` is exactly 1 (under-approximated: an empty list is "nowhere").
    std::vector<Box> core(const model::Rule& r, std::uint32_t i) const {
        const ConditionNode& n = r.nodes[i];
        switch (n.kind) {
        case ConditionNode::Kind::proposition: {
            if (n.variable == model::VariableId::none || n.term == model::TermId::none) return {};
            const TermSets s = apply_hedges(terms_[index(n.variable)][index(n.term)], n.hedges);
            return {Box{{index(n.variable), s.core.intersect(ranges_[index(n.variable)])}}};
        }
        case ConditionNode::Kind::negation: { // 1 − a = 1 where a = 0
            Region support = region(r, n.a);
            if (!support) return {};
            auto zero = complement(*support);
            return zero ? std::move(*zero) : std::vector<Box>{};
        }
        case ConditionNode::Kind::conjunction: { // T(a, b) = 1 iff a = b = 1
            auto both = intersect(core(r, n.a), core(r, n.b));
            return both ? std::move(*both) : std::vector<Box>{};
        }
        case ConditionNode::Kind::disjunction: { // S(1, b) = 1 for every s-norm
            std::vector<Box> a = core(r, n.a), b = core(r, n.b);
            a.insert(a.end(), b.begin(), b.end());
            if (a.size() > max_boxes) a.resize(max_boxes); // fewer boxes stay an under-approximation
            return a;
        }
        case ConditionNode::Kind::degree: return {};
        }
        return {};
    }

    Region rule_region(const model::Rule& r) const {
        if (r.nodes.empty()) return std::nullopt;
        Region g = region(r, static_cast<std::uint32_t>(r.nodes.size() - 1));
        if (!g) return g;
        std::vector<Box> out;
        for (auto& b : *g)
            if (!box_empty(b)) out.push_back(std::move(b));
        return out;
    }

    void lint_dead_rules(std::size_t b) {
        for (const auto& r : st_.engine.blocks[b].rules) {
            const Region g = rule_region(r);
            if (!g || !g->empty()) continue;
            cx_.lint(make_diagnostic(DiagId::dead_rule, r.span,
                                     fmt::format("{} never fires: its condition is 0 everywhere in the ranges of "
                                                 "its variables",
                                                 r.label.empty() ? std::string("this rule")
                                                                 : fmt::format("rule '{}'", r.label))));
        }
    }

    void lint_no_rule_fires(std::size_t b) {
        const auto& block = st_.engine.blocks[b];
        if (!block.enabled || block.rules.empty()) return;
        std::vector<Box> boxes;
        for (const auto& r : block.rules) {
            Region g = rule_region(r);
            if (!g) return; // some rule may fire anywhere
            if (r.weight == 0.0 && r.weight_variable == model::VariableId::none) continue;
            boxes.insert(boxes.end(), g->begin(), g->end());
        }
        std::vector<std::uint32_t> dims;
        for (const Box& x : boxes)
            for (const auto& kv : x)
                if (std::find(dims.begin(), dims.end(), kv.first) == dims.end()) dims.push_back(kv.first);
        std::sort(dims.begin(), dims.end());
        if (dims.empty() || dims.size() > 6) return;
        // Elementary open cells between every breakpoint of every box, per dimension.
        std::vector<std::vector<double>> cuts(dims.size());
        std::size_t cells = 1;
        for (std::size_t k = 0; k < dims.size(); ++k) {
            const auto& v = var(dims[k]);
            if (!std::isfinite(v.range_low) || !std::isfinite(v.range_high) || !(v.range_low < v.range_high)) return;
            auto& c = cuts[k];
            c = {v.range_low, v.range_high};
            for (const Box& x : boxes) {
                auto it = x.find(dims[k]);
                if (it == x.end()) continue;
                for (const Interval& i : it->second.parts()) {
                    if (i.lo > v.range_low && i.lo < v.range_high) c.push_back(i.lo);
                    if (i.hi > v.range_low && i.hi < v.range_high) c.push_back(i.hi);
                }
            }
            std::sort(c.begin(), c.end());
            c.erase(std::unique(c.begin(), c.end()), c.end());
            cells *= c.size() - 1;
            if (cells > 200000) return;
        }
        if (cells * boxes.size() > 20'000'000) return; // too big to enumerate; say nothing rather than guess
        std::vector<std::size_t> at(dims.size(), 0);
        auto mid = [&](std::size_t k, std::size_t j) { return 0.5 * (cuts[k][j] + cuts[k][j + 1]); };
        auto covered = [&](const std::vector<std::size_t>& cell) {
            for (const Box& x : boxes) {
                bool inside = true;
                for (const auto& [v, set] : x) {
                    const std::size_t k = static_cast<std::size_t>(
                        std::find(dims.begin(), dims.end(), v) - dims.begin());
                    if (!set.contains(mid(k, cell[k]))) {
                        inside = false;
                        break;
                    }
                }
                if (inside) return true;
            }
            return false;
        };
        auto in_gap = [&](const std::vector<std::size_t>& cell) {
            for (std::size_t k = 0; k < dims.size(); ++k)
                if (gaps_[dims[k]].contains(mid(k, cell[k]))) return true;
            return false;
        };
        std::optional<std::vector<std::size_t>> first;
        std::size_t uncovered = 0;
        for (std::size_t n = 0; n < cells; ++n) {
            std::size_t rest = n;
            for (std::size_t k = dims.size(); k-- > 0;) {
                at[k] = rest % (cuts[k].size() - 1);
                rest /= cuts[k].size() - 1;
            }
            if (covered(at) || in_gap(at)) continue;
            ++uncovered;
            if (!first) first = at;
        }
        if (!first) return;
        // Grow the first empty cell along the last dimension while its neighbours are empty too.
        std::vector<std::size_t> end = *first;
        const std::size_t last = dims.size() - 1;
        while (end[last] + 2 < cuts[last].size()) {
            std::vector<std::size_t> next = end;
            ++next[last];
            if (covered(next) || in_gap(next)) break;
            end = next;
            --uncovered;
        }
        std::string where;
        for (std::size_t k = 0; k < dims.size(); ++k) {
            if (k) where += " and ";
            where += fmt::format("{} in [{}, {}]", var(dims[k]).name, number_text(cuts[k][(*first)[k]]),
                                 number_text(cuts[k][end[k] + 1]));
        }
        const syntax::RuleBlock* syn = st_.rule_blocks[b];
        const SourceSpan span = syn && syn->name ? syn->name->span : block.span;
        const std::string name = block.name.empty() ? std::string("the rule block") : "rule block '" + block.name + "'";
        cx_.lint(make_diagnostic(DiagId::no_rule_fires, span,
                                 fmt::format("no rule of {} fires when {}{}", name, where,
                                             uncovered > 1 ? std::string(", and elsewhere too") : std::string())));
    }
};

} // namespace

void lint_engine(Context& context, const EngineState& state) {
    Analysis(context, state).run();
}

} // namespace fuzzy::semantic::detail
