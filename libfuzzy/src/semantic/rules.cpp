// SPDX-License-Identifier: MIT
#include "semantic/rules.hpp"

#include "semantic/names.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fuzzy::semantic::detail {
namespace {

using model::ConditionNode;

std::string_view connective_word(syntax::Connective c) { return c == syntax::Connective::conjunction ? "AND" : "OR"; }

struct RuleBuilder {
    Context& cx;
    EngineState& st;
    model::Rule rule;
    bool ok = true;

    std::uint32_t push(ConditionNode node) {
        rule.nodes.push_back(std::move(node));
        return static_cast<std::uint32_t>(rule.nodes.size() - 1);
    }

    std::uint32_t binary(ConditionNode::Kind kind, std::uint32_t a, std::uint32_t b, SourceSpan span) {
        ConditionNode n;
        n.kind = kind;
        n.a = a;
        n.b = b;
        n.span = span;
        return push(std::move(n));
    }

    /// Resolves a variable name; reports unknown-variable.
    model::VariableId variable(const syntax::Identifier& name) {
        const model::VariableId id = st.find_id(name.text);
        if (id == model::VariableId::none) {
            cx.unknown_name(DiagId::unknown_variable, name.span, fmt::format("unknown variable '{}'", name.text),
                            name.text, st.variable_names(), [&](const std::string& n) { return st.declaration_of(n); });
            ok = false;
        }
        return id;
    }

    /// Resolves a term of `id`; reports unknown-term with the closest term of that variable.
    model::TermId term(model::VariableId id, const syntax::Identifier& name) {
        const model::Variable& v = st.engine.variable(id);
        if (auto t = find_term(v, name.text)) {
            st.info[index(id)].term_used[index(*t)] = true;
            return *t;
        }
        if (v.kind == model::VariableKind::input && v.terms.empty() && !st.info[index(id)].fuzzify &&
            st.info[index(id)].terms_valid) {
            cx.error(DiagId::unknown_term, name.span,
                     fmt::format("unknown term '{}': variable '{}' has no FUZZIFY block", name.text, v.name));
            ok = false;
            return model::TermId::none;
        }
        // A term that failed its own checks was reported already; don't pile on.
        if (!st.info[index(id)].terms_valid) {
            ok = false;
            return model::TermId::none;
        }
        cx.unknown_name(DiagId::unknown_term, name.span,
                        fmt::format("unknown term '{}' for variable '{}'", name.text, v.name), name.text,
                        term_names(v), [&](const std::string& n) {
                            auto t = find_term(v, n);
                            return t ? v.terms[index(*t)].name_span : SourceSpan{};
                        });
        ok = false;
        return model::TermId::none;
    }

    std::vector<model::Hedge> hedges(const std::vector<syntax::Identifier>& names, bool is_not) {
        std::vector<model::Hedge> out;
        if (is_not) out.push_back(model::Hedge::negation);
        if (!names.empty() && cx.dialect() != model::Dialect::fuzzylite && !st.hedge_extension_reported) {
            st.hedge_extension_reported = true;
            cx.lint(make_diagnostic(DiagId::dialect_extension, names.front().span,
                                    fmt::format("hedge '{}' is a fuzzylite extension; {} has no hedges",
                                                names.front().text,
                                                cx.dialect() == model::Dialect::iec ? "IEC 61131-7" : "jFuzzyLogic")));
        }
        for (const auto& h : names) {
            if (auto hedge = hedge_from_name(h.text)) {
                out.push_back(*hedge);
            } else {
                cx.unknown_name(DiagId::unknown_hedge, h.span, fmt::format("unknown hedge '{}'", h.text), h.text,
                                hedge_names(), [](const std::string&) { return SourceSpan{}; });
                ok = false;
            }
        }
        return out;
    }

    std::uint32_t proposition(const syntax::Proposition& p) {
        ConditionNode n;
        n.span = p.span;
        n.variable = variable(p.variable);
        if (n.variable != model::VariableId::none) {
            st.info[index(n.variable)].used_in_rules = true;
            const model::Variable& v = st.engine.variable(n.variable);
            if (p.term && iequals(p.term->text, "any") && p.hedges.empty() && !find_term(v, p.term->text) &&
                !v.terms.empty()) {
                // fuzzylite's `x is any`: the hedge alone, 1 whatever x is; any term of x carries it.
                n.kind = ConditionNode::Kind::proposition;
                n.term = model::TermId{0};
                n.hedges = hedges({}, p.is_not);
                n.hedges.push_back(model::Hedge::any);
                return push(std::move(n));
            }
            if (p.term) {
                n.kind = ConditionNode::Kind::proposition;
                n.term = term(n.variable, *p.term);
            } else {
                n.kind = ConditionNode::Kind::degree;
            }
        }
        n.hedges = hedges(p.hedges, p.is_not);
        return push(std::move(n));
    }

    std::uint32_t operand(const syntax::Operand& o) {
        std::uint32_t at = 0;
        if (o.proposition) {
            at = proposition(*o.proposition);
        } else if (!o.group.empty()) {
            at = condition(o.group.front());
        } else {
            ok = false;
            at = push(ConditionNode{});
        }
        for (std::uint32_t i = 0; i < o.negations; ++i) {
            ConditionNode n;
            n.kind = ConditionNode::Kind::negation;
            n.a = at;
            n.span = o.span;
            at = push(std::move(n));
        }
        return at;
    }

    std::uint32_t condition(const syntax::Condition& c) {
        if (c.operands.empty()) {
            ok = false;
            return push(ConditionNode{});
        }
        lint_precedence(c);
        auto kind_of = [](syntax::Connective k) {
            return k == syntax::Connective::conjunction ? ConditionNode::Kind::conjunction
                                                        : ConditionNode::Kind::disjunction;
        };
        auto connective = [&](std::size_t i) {
            return i < c.connectives.size() ? c.connectives[i] : syntax::Connective::conjunction;
        };
        if (cx.dialect() == model::Dialect::jfuzzylogic) {
            // jFuzzyLogic: AND and OR have equal precedence, left to right.
            std::uint32_t acc = operand(c.operands[0]);
            SourceSpan span = c.operands[0].span;
            for (std::size_t i = 1; i < c.operands.size(); ++i) {
                const std::uint32_t rhs = operand(c.operands[i]);
                span = span.merge(c.operands[i].span);
                acc = binary(kind_of(connective(i - 1)), acc, rhs, span);
            }
            return acc;
        }
        // IEC 61131-7 and fuzzylite: AND binds tighter than OR.
        std::optional<std::uint32_t> disjunction;
        SourceSpan disjunction_span;
        std::uint32_t conjunction = operand(c.operands[0]);
        SourceSpan conjunction_span = c.operands[0].span;
        auto close = [&] {
            if (disjunction) {
                disjunction_span = disjunction_span.merge(conjunction_span);
                disjunction = binary(ConditionNode::Kind::disjunction, *disjunction, conjunction, disjunction_span);
            } else {
                disjunction = conjunction;
                disjunction_span = conjunction_span;
            }
        };
        for (std::size_t i = 1; i < c.operands.size(); ++i) {
            if (connective(i - 1) == syntax::Connective::conjunction) {
                const std::uint32_t rhs = operand(c.operands[i]);
                conjunction_span = conjunction_span.merge(c.operands[i].span);
                conjunction = binary(ConditionNode::Kind::conjunction, conjunction, rhs, conjunction_span);
            } else {
                close();
                conjunction = operand(c.operands[i]);
                conjunction_span = c.operands[i].span;
            }
        }
        close();
        return *disjunction;
    }

    void lint_precedence(const syntax::Condition& c) {
        if (c.connectives.empty()) return;
        for (std::size_t i = 1; i < c.connectives.size(); ++i) {
            if (c.connectives[i] == c.connectives[0]) continue;
            const SourceSpan at = i < c.connective_spans.size() ? c.connective_spans[i] : c.span;
            Diagnostic d = make_diagnostic(
                DiagId::ambiguous_precedence, at,
                fmt::format("'{}' and '{}' mixed without parentheses: IEC 61131-7 and fuzzylite bind AND "
                            "tighter than OR, jFuzzyLogic reads left to right",
                            connective_word(c.connectives[0]), connective_word(c.connectives[i])));
            d.notes.push_back({c.span, cx.dialect() == model::Dialect::jfuzzylogic
                                           ? "read here from left to right (jfuzzylogic dialect)"
                                           : "read here with AND before OR; add parentheses to make it clear"});
            cx.lint(std::move(d));
            return;
        }
    }

    /// A number must lie in [0, 1]; a name must be a variable. Clears `ok` after reporting.
    void weight(const syntax::Weight& w, double& value, model::VariableId& variable_out) {
        if (w.number) {
            const double v = w.number->value;
            if (!(v >= 0.0 && v <= 1.0)) {
                cx.error(DiagId::weight_out_of_range, w.number->span,
                         fmt::format("weight {} is outside [0, 1]", number_text(v)));
                ok = false;
            }
            value = v;
        } else if (w.variable) {
            const model::VariableId id = variable(*w.variable);
            if (id != model::VariableId::none) st.info[index(id)].used_in_rules = true;
            variable_out = id;
        }
    }

    void conclusion(const syntax::Conclusion& c) {
        model::Consequent out;
        out.span = c.span;
        out.variable = variable(c.variable);
        if (out.variable != model::VariableId::none) {
            const model::Variable& v = st.engine.variable(out.variable);
            if (v.kind != model::VariableKind::output) {
                Diagnostic d = make_diagnostic(DiagId::not_an_output, c.variable.span,
                                               fmt::format("'{}' is an input variable; a conclusion must "
                                                           "assign an output",
                                                           v.name));
                d.notes.push_back({v.name_span, fmt::format("'{}' is declared here", v.name)});
                cx.report(std::move(d));
                ok = false;
            } else if (!c.term) {
                cx.error(DiagId::unsupported_feature, c.span,
                         fmt::format("conclusion '{}' without a term (an exported degree) is not supported", v.name));
                ok = false;
            } else {
                out.term = term(out.variable, *c.term);
                st.info[index(out.variable)].assigned = true;
            }
        }
        out.hedges = hedges(c.hedges, false);
        if (c.weight) weight(*c.weight, out.weight, out.weight_variable);
        rule.consequents.push_back(std::move(out));
    }
};

/// How messages name a kind of norm: "unknown t-norm 'x'", "'x' is an s-norm; AND takes a t-norm
/// such as MIN or PROD".
struct NormWords {
    std::string_view kind;
    std::string_view other;
    std::string_view wanted;
};
constexpr NormWords tnorm_words{"t-norm", "an s-norm", "a t-norm such as MIN or PROD"};
constexpr NormWords snorm_words{"s-norm", "a t-norm", "an s-norm such as MAX or ASUM"};

struct BlockBuilder {
    Context& cx;
    EngineState& st;
    model::RuleBlock out;
    EngineState::BlockSettings given;

    void setting(const syntax::Setting& s) {
        const std::string& key = s.keyword.text;
        if (s.values.empty()) return;
        const syntax::Identifier& value = s.values.front();
        const bool none = iequals(value.text, "NONE");
        // The value as a norm of one kind (`from_name`): a norm of the other kind, or no norm at
        // all, is reported (NONE is neither, and not an error).
        auto norm = [&](std::string_view what, auto from_name, auto other_from_name, const NormWords& words,
                        std::vector<std::string> (*names)()) -> decltype(from_name(value.text)) {
            if (auto n = from_name(value.text)) return n;
            if (none) return std::nullopt;
            if (other_from_name(value.text)) {
                cx.error(DiagId::unknown_operator, value.span,
                         fmt::format("'{}' is {}; {} takes {}", value.text, words.other, what, words.wanted));
                return std::nullopt;
            }
            cx.unknown_name(DiagId::unknown_operator, value.span,
                            fmt::format("unknown {} '{}' for {}", words.kind, value.text, what), value.text, names(),
                            [](const std::string&) { return SourceSpan{}; });
            return std::nullopt;
        };
        auto tnorm = [&](std::string_view what) {
            return norm(what, tnorm_from_name, snorm_from_name, tnorm_words, tnorm_names);
        };
        auto snorm = [&](std::string_view what) {
            return norm(what, snorm_from_name, tnorm_from_name, snorm_words, snorm_names);
        };
        const bool jfl = cx.dialect() == model::Dialect::jfuzzylogic;
        auto duplicate = [&](bool already, SourceSpan previous) {
            if (!already || jfl) return;
            Diagnostic d = make_diagnostic(DiagId::duplicate_setting, s.span,
                                           fmt::format("'{}' is set twice in this rule block; the last one wins", key));
            d.notes.push_back({previous, "first set here"});
            cx.report(std::move(d));
        };
        if (iequals(key, "AND")) {
            duplicate(given.and_given, given.and_span);
            if (auto n = tnorm("AND")) {
                out.conjunction = *n;
                given.and_given = true;
                given.and_span = s.span;
                if (jfl) {
                    // jFuzzyLogic: every AND line sets the OR too; the last line wins.
                    if (auto p = jfl_pair(*n)) out.disjunction = *p;
                    given.or_given = false;
                }
            }
        } else if (iequals(key, "OR")) {
            duplicate(given.or_given, given.or_span);
            if (auto n = snorm("OR")) {
                out.disjunction = *n;
                given.or_given = true;
                given.or_span = s.span;
                if (jfl) {
                    if (auto p = jfl_pair(*n)) out.conjunction = *p;
                    given.and_given = false;
                }
            }
        } else if (iequals(key, "ACT")) {
            if (auto n = tnorm("ACT")) out.activation = *n;
        } else if (iequals(key, "ACCU")) {
            duplicate(given.accu_given, given.accu_span);
            if (auto n = snorm("ACCU")) {
                out.accumulation = *n;
                given.accu_given = true;
                given.accu_span = s.span;
            }
        } else if (iequals(key, "ENABLED")) {
            if (iequals(value.text, "TRUE")) out.enabled = true;
            else if (iequals(value.text, "FALSE")) out.enabled = false;
            else cx.error(DiagId::invalid_parameter, value.span, fmt::format("ENABLED takes TRUE or FALSE, not '{}'", value.text));
        } else {
            cx.warning(DiagId::misplaced_setting, s.keyword.span,
                       fmt::format("'{}' does not belong in a RULEBLOCK; ignored", key));
        }
    }

    void finish_operators(bool and_seen, bool or_seen) {
        if (cx.dialect() == model::Dialect::jfuzzylogic) return;
        // IEC/fuzzylite: one of the pair given → the other is its De Morgan dual.
        if (and_seen && !or_seen) {
            if (auto d = dual_of(out.conjunction)) out.disjunction = *d;
        } else if (or_seen && !and_seen) {
            if (auto d = dual_of(out.disjunction)) out.conjunction = *d;
        }
    }

    // The depth of a rule's condition tree (postfix tape: children come before their parent).
    static std::uint32_t condition_depth(const model::Rule& rule) {
        std::vector<std::uint32_t> depth(rule.nodes.size(), 1);
        std::uint32_t deepest = 0;
        for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
            const model::ConditionNode& n = rule.nodes[i];
            using Kind = model::ConditionNode::Kind;
            if (n.kind == Kind::negation && n.a < i) depth[i] = depth[n.a] + 1;
            if ((n.kind == Kind::conjunction || n.kind == Kind::disjunction) && n.a < i && n.b < i)
                depth[i] = std::max(depth[n.a], depth[n.b]) + 1;
            deepest = std::max(deepest, depth[i]);
        }
        return deepest;
    }

    void add_rule(model::Rule rule) {
        // Later passes (lint, compile, the writers) walk condition trees recursively: a 100 000-long
        // AND chain or NOT NOT ... must end here as a diagnostic, not as a stack overflow.
        if (const std::uint32_t depth = condition_depth(rule); depth > cx.options().max_condition_depth) {
            cx.error(DiagId::nesting_too_deep, rule.span,
                     fmt::format("this rule's condition is {} levels deep; the limit is {}", depth,
                                 cx.options().max_condition_depth));
            return;
        }
        std::size_t total = 0;
        for (const auto& b : st.engine.blocks) total += b.rules.size();
        total += out.rules.size();
        if (total >= cx.options().max_rules) {
            if (total == cx.options().max_rules)
                cx.error(DiagId::too_many_items, rule.span,
                         fmt::format("more than {} rules in this function block", cx.options().max_rules));
            return;
        }
        out.rules.push_back(std::move(rule));
    }

    void rule(const syntax::Rule& r) {
        RuleBuilder b{cx, st, {}, true};
        b.rule.label = r.label ? r.label->text : std::string();
        b.rule.span = r.span;
        b.condition(r.condition);
        for (const auto& c : r.conclusions) b.conclusion(c);
        if (r.weight) b.weight(*r.weight, b.rule.weight, b.rule.weight_variable);
        if (b.ok) add_rule(std::move(b.rule));
    }

    void table(const syntax::RuleTable& t) {
        RuleBuilder probe{cx, st, {}, true};
        const model::VariableId row = probe.variable(t.row_variable);
        const model::VariableId column = probe.variable(t.column_variable);
        const model::VariableId output = probe.variable(t.output);
        if (output != model::VariableId::none && st.engine.variable(output).kind != model::VariableKind::output) {
            const model::Variable& v = st.engine.variable(output);
            Diagnostic d = make_diagnostic(DiagId::not_an_output, t.output.span,
                                           fmt::format("'{}' is an input variable; a rule table must assign an output",
                                                       v.name));
            d.notes.push_back({v.name_span, fmt::format("'{}' is declared here", v.name)});
            cx.report(std::move(d));
            probe.ok = false;
        }
        double weight = 1.0;
        model::VariableId weight_variable = model::VariableId::none;
        if (t.weight) probe.weight(*t.weight, weight, weight_variable);
        if (row != model::VariableId::none) st.info[index(row)].used_in_rules = true;
        if (column != model::VariableId::none) st.info[index(column)].used_in_rules = true;

        std::vector<model::TermId> columns;
        for (const auto& c : t.column_terms)
            columns.push_back(column != model::VariableId::none ? probe.term(column, c) : model::TermId::none);

        std::size_t empty = 0;
        SourceSpan first_empty;
        std::string first_empty_text;
        for (const auto& r : t.rows) {
            const model::TermId row_term = row != model::VariableId::none ? probe.term(row, r.term) : model::TermId::none;
            if (r.cells.size() != t.column_terms.size()) {
                cx.error(DiagId::malformed_rule_table, r.span,
                         fmt::format("row '{}' has {} cells but the table has {} columns", r.term.text, r.cells.size(),
                                     t.column_terms.size()));
                probe.ok = false;
            }
            const std::size_t n = std::min(r.cells.size(), t.column_terms.size());
            for (std::size_t j = 0; j < n; ++j) {
                const SourceSpan cell_span = j < r.cell_spans.size() ? r.cell_spans[j] : r.span;
                if (!r.cells[j]) {
                    if (empty++ == 0) {
                        first_empty = cell_span;
                        first_empty_text = fmt::format("{} is {} {} {} is {}", t.row_variable.text, r.term.text,
                                                       connective_word(t.connective), t.column_variable.text,
                                                       t.column_terms[j].text);
                    }
                    continue;
                }
                model::TermId out_term = model::TermId::none;
                if (output != model::VariableId::none &&
                    st.engine.variable(output).kind == model::VariableKind::output) {
                    out_term = probe.term(output, *r.cells[j]);
                    st.info[index(output)].assigned = true;
                }
                if (row_term == model::TermId::none || columns[j] == model::TermId::none ||
                    out_term == model::TermId::none || !probe.ok)
                    continue;
                model::Rule rule;
                rule.label = fmt::format("{}{}/{}", t.label ? t.label->text + ":" : std::string(), r.term.text,
                                         t.column_terms[j].text);
                rule.span = cell_span;
                rule.table_span = t.span;
                ConditionNode a;
                a.kind = ConditionNode::Kind::proposition;
                a.variable = row;
                a.term = row_term;
                a.span = r.term.span;
                ConditionNode b;
                b.kind = ConditionNode::Kind::proposition;
                b.variable = column;
                b.term = columns[j];
                b.span = t.column_terms[j].span;
                ConditionNode c;
                c.kind = t.connective == syntax::Connective::conjunction ? ConditionNode::Kind::conjunction
                                                                          : ConditionNode::Kind::disjunction;
                c.a = 0;
                c.b = 1;
                c.span = cell_span;
                rule.nodes = {a, b, c};
                model::Consequent q;
                q.variable = output;
                q.term = out_term;
                q.span = cell_span;
                rule.consequents.push_back(q);
                rule.weight = weight;
                rule.weight_variable = weight_variable;
                add_rule(std::move(rule));
            }
        }
        if (empty > 0) {
            Diagnostic d = make_diagnostic(DiagId::incomplete_table, first_empty,
                                           fmt::format("rule table has {} empty cell{}: no rule for {}{}", empty,
                                                       empty == 1 ? "" : "s", first_empty_text,
                                                       empty > 1 ? " and others" : ""));
            cx.lint(std::move(d));
        }
    }
};

} // namespace

void build_rule_block(Context& cx, EngineState& st, const syntax::RuleBlock& block) {
    BlockBuilder b{cx, st, {}, {}};
    b.out.name = block.name ? block.name->text : std::string();
    b.out.span = block.span;
    b.out.accumulation =
        cx.dialect() == model::Dialect::jfuzzylogic ? model::SNorm::unbounded_sum : model::SNorm::maximum;
    bool and_seen = false, or_seen = false;
    for (const auto& item : block.items) {
        if (const auto* s = std::get_if<syntax::Setting>(&item)) {
            if (iequals(s->keyword.text, "AND")) and_seen = true;
            if (iequals(s->keyword.text, "OR")) or_seen = true;
            b.setting(*s);
        }
    }
    b.finish_operators(and_seen && b.given.and_given, or_seen && b.given.or_given);
    for (const auto& item : block.items) {
        if (const auto* r = std::get_if<syntax::Rule>(&item)) b.rule(*r);
        else if (const auto* t = std::get_if<syntax::RuleTable>(&item)) b.table(*t);
    }
    if (cx.dialect() != model::Dialect::jfuzzylogic && !and_seen && !or_seen) {
        const bool connects = std::any_of(b.out.rules.begin(), b.out.rules.end(), [](const model::Rule& r) {
            return std::any_of(r.nodes.begin(), r.nodes.end(), [](const ConditionNode& n) {
                return n.kind == ConditionNode::Kind::conjunction || n.kind == ConditionNode::Kind::disjunction;
            });
        });
        if (connects) {
            cx.lint(make_diagnostic(DiagId::missing_operator, block.name ? block.name->span : block.span,
                                    fmt::format("rule block{} combines conditions but sets neither AND nor OR; "
                                                "using AND : {} and OR : {}",
                                                block.name ? " '" + block.name->text + "'" : std::string(),
                                                name_of(b.out.conjunction), name_of(b.out.disjunction))));
        }
    }
    st.engine.blocks.push_back(std::move(b.out));
    st.rule_blocks.push_back(&block);
    st.block_settings.push_back(b.given);
}

} // namespace fuzzy::semantic::detail
