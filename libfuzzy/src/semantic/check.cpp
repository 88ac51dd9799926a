// SPDX-License-Identifier: MIT
#include <fuzzy/semantic/check.hpp>

#include "semantic/context.hpp"
#include "semantic/lint.hpp"
#include "semantic/names.hpp"
#include "semantic/rules.hpp"
#include "semantic/terms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace fuzzy::semantic {
namespace {

using detail::Context;
using detail::EngineState;
using detail::iequals;
using detail::number_text;

bool is_crisp(const model::Membership& m) {
    return std::holds_alternative<model::Constant>(m) || std::holds_alternative<model::Linear>(m) ||
           std::holds_alternative<model::Function>(m) || std::holds_alternative<model::Singleton>(m) ||
           std::holds_alternative<model::Singletons>(m);
}

bool is_singleton(const model::Membership& m) {
    return std::holds_alternative<model::Singleton>(m) || std::holds_alternative<model::Singletons>(m);
}

bool is_tsukamoto(const model::Membership& m) {
    return std::holds_alternative<model::Ramp>(m) || std::holds_alternative<model::Sigmoid>(m) ||
           std::holds_alternative<model::SShape>(m) || std::holds_alternative<model::ZShape>(m) ||
           std::holds_alternative<model::Concave>(m);
}

std::string_view shape_word(const model::Membership& m) {
    static constexpr std::array<std::string_view, std::variant_size_v<model::Membership>> words{
        "triangle", "trapezoid", "rectangle", "ramp", "points", "singleton", "singletons", "gaussian",
        "gaussian product", "gauss2", "bell", "cosine", "sigmoid", "sigmoid difference", "sigmoid product",
        "pi-shape", "s-shape", "z-shape", "spike", "binary", "concave", "constant", "linear", "function"};
    return words[m.index()];
}

class EngineChecker {
public:
    EngineChecker(Context& cx, const syntax::FunctionBlock& fb)
        : cx_(cx), fb_(fb), errors_at_start_(cx.error_count()) {}

    model::Engine run() {
        auto& e = st_.engine;
        e.name = fb_.name ? fb_.name->text : std::string();
        e.dialect = cx_.dialect();
        e.nsum_mode = cx_.dialect() == model::Dialect::iec ? model::NormalizedSumMode::global
                                                           : model::NormalizedSumMode::pointwise;
        e.span = fb_.span;
        for (const auto& item : fb_.items)
            if (const auto* v = std::get_if<syntax::VarBlock>(&item)) declare(*v);
        for (const auto& item : fb_.items) {
            if (const auto* f = std::get_if<syntax::FuzzifyBlock>(&item)) fuzzify(*f);
            else if (const auto* d = std::get_if<syntax::DefuzzifyBlock>(&item)) defuzzify(*d);
        }
        // An output without DEFUZZIFY is reported once (missing-defuzzify), not at every use.
        for (std::size_t i = 0; i < st_.info.size(); ++i)
            if (st_.engine.variables[i].kind == model::VariableKind::output && !st_.info[i].defuzzify)
                st_.info[i].terms_valid = false;
        for (const auto& item : fb_.items)
            if (const auto* r = std::get_if<syntax::RuleBlock>(&item)) detail::build_rule_block(cx_, st_, *r);
        finish_outputs();
        order_blocks();
        // After an error the model is partial (rules dropped, terms missing): the lints would only
        // echo it.
        if (cx_.error_count() == errors_at_start_) detail::lint_engine(cx_, st_);
        return std::move(st_.engine);
    }

private:
    Context& cx_;
    const syntax::FunctionBlock& fb_;
    std::size_t errors_at_start_;
    EngineState st_;

    void declare(const syntax::VarBlock& block) {
        for (const auto& decl : block.declarations) {
            const std::string& type = decl.type.text;
            if (!type.empty() && !iequals(type, "REAL") && !iequals(type, "LREAL")) {
                cx_.warning(DiagId::unsupported_type, decl.type.span,
                            fmt::format("type '{}' is read as REAL", type));
            }
            for (const auto& name : decl.names) {
                if (const model::Variable* previous = st_.find(name.text)) {
                    Diagnostic d = make_diagnostic(DiagId::duplicate_variable, name.span,
                                                   fmt::format("variable '{}' is declared twice", name.text));
                    d.notes.push_back({previous->name_span, "first declared here"});
                    cx_.report(std::move(d));
                    continue;
                }
                model::Variable v;
                v.name = name.text;
                v.kind = block.section == syntax::VarSection::output ? model::VariableKind::output
                                                                     : model::VariableKind::input;
                v.span = decl.span;
                v.name_span = name.span;
                if (decl.initial) v.initial_value = decl.initial->value;
                const auto id = static_cast<model::VariableId>(st_.engine.variables.size());
                st_.by_name.emplace(v.name, index(id));
                st_.engine.variables.push_back(std::move(v));
                st_.info.emplace_back();
                (block.section == syntax::VarSection::output ? st_.engine.outputs : st_.engine.inputs).push_back(id);
                if (decl.range) apply_range(id, *decl.range, false);
            }
        }
    }

    void apply_range(model::VariableId id, const syntax::RangeDecl& r, bool from_block) {
        model::Variable& v = st_.engine.variable(id);
        const double lo = r.low.value, hi = r.high.value;
        if (std::isnan(lo) || std::isnan(hi)) {
            cx_.error(DiagId::invalid_parameter, std::isnan(lo) ? r.low.span : r.high.span,
                      fmt::format("range of '{}' must be made of numbers, not nan", v.name));
            return;
        }
        if (lo > hi) {
            Diagnostic d = make_diagnostic(DiagId::reversed_range, r.span,
                                           fmt::format("range of '{}' is reversed: {} is greater than {}", v.name,
                                                       number_text(lo), number_text(hi)));
            d.fix = FixIt{r.span, fmt::format("RANGE := ({} .. {})", number_text(hi), number_text(lo))};
            cx_.report(std::move(d));
            return;
        }
        auto& info = st_.info[index(id)];
        if (v.range_given && from_block && (v.range_low != lo || v.range_high != hi)) {
            Diagnostic d = make_diagnostic(DiagId::duplicate_setting, r.span,
                                           fmt::format("range of '{}' given twice; this one wins", v.name));
            d.notes.push_back({info.range_span, "first given here"});
            cx_.report(std::move(d));
        }
        v.range_low = lo;
        v.range_high = hi;
        v.range_given = true;
        info.range_span = r.span;
    }

    /// Finds the variable of a FUZZIFY/DEFUZZIFY header; reports and returns none on failure.
    model::VariableId block_variable(const syntax::Identifier& name, SourceSpan block_span, bool output) {
        const model::VariableId id = st_.find_id(name.text);
        std::string_view keyword = output ? "DEFUZZIFY" : "FUZZIFY";
        if (id == model::VariableId::none) {
            cx_.unknown_name(DiagId::undeclared_variable, name.span,
                             fmt::format("{} block for undeclared variable '{}'", keyword, name.text),
                             name.text, st_.variable_names(),
                             [&](const std::string& n) { return st_.declaration_of(n); });
            return id;
        }
        model::Variable& v = st_.engine.variable(id);
        const bool is_output = v.kind == model::VariableKind::output;
        if (is_output != output) {
            Diagnostic d = make_diagnostic(
                DiagId::undeclared_variable, name.span,
                fmt::format("'{}' is declared as an {}; use {} for it", v.name, is_output ? "output" : "input",
                            is_output ? "DEFUZZIFY" : "FUZZIFY"));
            d.notes.push_back({v.name_span, fmt::format("'{}' is declared here", v.name)});
            cx_.report(std::move(d));
            return model::VariableId::none;
        }
        auto& info = st_.info[index(id)];
        if (info.header_span.is_valid()) {
            Diagnostic d = make_diagnostic(DiagId::duplicate_block, name.span,
                                           fmt::format("second {} block for '{}'", keyword, v.name));
            d.notes.push_back({info.header_span, "first defined here"});
            cx_.report(std::move(d));
            return model::VariableId::none;
        }
        info.header_span = name.span;
        v.block_span = block_span;
        return id;
    }

    void add_term(model::VariableId id, const syntax::TermDecl& decl) {
        model::Variable& v = st_.engine.variable(id);
        auto& info = st_.info[index(id)];
        if (auto t = detail::find_term(v, decl.name.text)) {
            Diagnostic d = make_diagnostic(DiagId::duplicate_term, decl.name.span,
                                           fmt::format("term '{}' of '{}' is defined twice", decl.name.text, v.name));
            d.notes.push_back({v.terms[index(*t)].name_span, "first defined here"});
            // fuzzylite keeps both and its rules find the first (its MATLAB exports do this).
            const bool keep = cx_.dialect() == model::Dialect::fuzzylite;
            if (keep) {
                d.severity = Severity::warning;
                d.message += "; rules use the first";
            }
            cx_.report(std::move(d));
            if (!keep) return;
        }
        if (v.terms.size() >= cx_.options().max_terms_per_variable) {
            if (v.terms.size() == cx_.options().max_terms_per_variable) {
                cx_.error(DiagId::too_many_items, decl.span,
                          fmt::format("variable '{}' has more than {} terms", v.name,
                                      cx_.options().max_terms_per_variable));
                info.terms_valid = false;
            }
            return;
        }
        auto term = detail::build_term(cx_, st_, decl, v);
        if (!term) {
            info.terms_valid = false;
            return;
        }
        st_.engine.variable(id).terms.push_back(std::move(*term));
        st_.info[index(id)].term_used.push_back(false);
    }

    bool enabled_setting(model::Variable& v, const syntax::Setting& s) {
        if (!iequals(s.keyword.text, "ENABLED")) return false;
        if (s.values.empty()) return true;
        if (iequals(s.values[0].text, "TRUE")) v.enabled = true;
        else if (iequals(s.values[0].text, "FALSE")) v.enabled = false;
        else cx_.error(DiagId::invalid_parameter, s.values[0].span,
                       fmt::format("ENABLED takes TRUE or FALSE, not '{}'", s.values[0].text));
        return true;
    }

    bool lock_setting(model::Variable& v, const syntax::Setting& s, bool output) {
        if (!iequals(s.keyword.text, "LOCK")) return false;
        for (const auto& value : s.values) {
            if (iequals(value.text, "RANGE")) v.lock_range = true;
            else if (output && iequals(value.text, "PREVIOUS")) v.no_change = true;
            else cx_.error(DiagId::invalid_parameter, value.span,
                           fmt::format("LOCK takes {}, not '{}'", output ? "PREVIOUS or RANGE" : "RANGE", value.text));
        }
        return true;
    }

    /// TERM and RANGE, which FUZZIFY and DEFUZZIFY blocks share; false for any other item.
    template <class Item>
    bool term_or_range(model::VariableId id, const Item& item) {
        if (const auto* t = std::get_if<syntax::TermDecl>(&item)) {
            add_term(id, *t);
        } else if (const auto* r = std::get_if<syntax::RangeDecl>(&item)) {
            apply_range(id, *r, true);
        } else {
            return false;
        }
        return true;
    }

    void fuzzify(const syntax::FuzzifyBlock& block) {
        const model::VariableId id = block_variable(block.variable, block.span, false);
        if (id == model::VariableId::none) return;
        st_.info[index(id)].fuzzify = &block;
        for (const auto& item : block.items) {
            if (term_or_range(id, item)) continue;
            if (const auto* s = std::get_if<syntax::Setting>(&item)) {
                model::Variable& v = st_.engine.variable(id);
                if (enabled_setting(v, *s) || lock_setting(v, *s, false)) continue;
                cx_.warning(DiagId::misplaced_setting, s->keyword.span,
                            fmt::format("'{}' does not belong in a FUZZIFY block; ignored", s->keyword.text));
            }
        }
    }

    void defuzzify(const syntax::DefuzzifyBlock& block) {
        const model::VariableId id = block_variable(block.variable, block.span, true);
        if (id == model::VariableId::none) return;
        auto& info = st_.info[index(id)];
        info.defuzzify = &block;
        bool default_given = false;
        for (const auto& item : block.items) {
            if (term_or_range(id, item)) continue;
            if (const auto* d = std::get_if<syntax::DefaultDecl>(&item)) {
                model::Variable& v = st_.engine.variable(id);
                if (default_given)
                    cx_.warning(DiagId::duplicate_setting, d->span,
                                fmt::format("DEFAULT of '{}' is set twice; the last one wins", v.name));
                default_given = true;
                if (d->value) {
                    if (std::isinf(d->value->value)) {
                        cx_.error(DiagId::invalid_default, d->value->span,
                                  fmt::format("DEFAULT of '{}' must be a finite number or nan, not {}", v.name,
                                              number_text(d->value->value)));
                    }
                    v.default_value = d->value->value;
                }
                // jFuzzyLogic: NC and a missing DEFAULT are the same NaN, and we keep no hidden state.
                if (d->no_change && cx_.dialect() != model::Dialect::jfuzzylogic) v.no_change = true;
            } else if (const auto* s = std::get_if<syntax::Setting>(&item)) {
                setting(id, *s);
            }
        }
    }

    void setting(model::VariableId id, const syntax::Setting& s) {
        model::Variable& v = st_.engine.variable(id);
        auto& info = st_.info[index(id)];
        if (enabled_setting(v, s) || lock_setting(v, s, true)) return;
        const std::string_view key = s.keyword.text;
        if (s.values.empty()) return;
        const syntax::Identifier& value = s.values.front();
        if (iequals(key, "METHOD")) {
            if (info.method_given) {
                Diagnostic d = make_diagnostic(DiagId::duplicate_setting, s.span,
                                               fmt::format("METHOD of '{}' is set twice; the last one wins", v.name));
                d.notes.push_back({info.method_span, "first set here"});
                cx_.report(std::move(d));
            }
            if (auto m = detail::defuzzifier_from_name(value.text)) {
                v.defuzzifier = *m;
                info.method_given = true;
                info.method_span = s.span;
            } else if (!iequals(value.text, "NONE")) {
                info.method_given = true; // reported here; no missing-method on top
                info.method_span = s.span;
                cx_.unknown_name(DiagId::unknown_method, value.span,
                                 fmt::format("unknown defuzzification method '{}'", value.text), value.text,
                                 detail::defuzzifier_names(), [](const std::string&) { return SourceSpan{}; });
            }
            if (s.number) {
                const double r = s.number->value;
                if (!(r >= 1 && r <= 1e9) || std::floor(r) != r) {
                    cx_.error(DiagId::invalid_parameter, s.number->span,
                              fmt::format("resolution must be a whole number of samples from 1 to 1e9, not {}",
                                          number_text(r)));
                } else {
                    v.resolution = static_cast<std::uint32_t>(r);
                }
            }
        } else if (iequals(key, "ACCU")) {
            if (auto n = detail::snorm_from_name(value.text)) {
                v.accumulation = *n;
                info.accumulation_span = s.span;
            } else if (detail::tnorm_from_name(value.text)) {
                cx_.error(DiagId::unknown_operator, value.span,
                          fmt::format("'{}' is a t-norm; ACCU takes an s-norm such as MAX or BSUM", value.text));
            } else if (!iequals(value.text, "NONE")) {
                cx_.unknown_name(DiagId::unknown_operator, value.span,
                                 fmt::format("unknown s-norm '{}' for ACCU", value.text), value.text,
                                 detail::snorm_names(), [](const std::string&) { return SourceSpan{}; });
            }
        } else {
            cx_.warning(DiagId::misplaced_setting, s.keyword.span,
                        fmt::format("'{}' does not belong in a DEFUZZIFY block; ignored", key));
        }
    }

    void finish_outputs() {
        for (std::size_t i = 0; i < st_.engine.variables.size(); ++i) {
            model::Variable& v = st_.engine.variables[i];
            auto& info = st_.info[i];
            if (v.kind != model::VariableKind::output) continue;
            if (!info.defuzzify) {
                if (info.header_span.is_valid()) continue; // a duplicate or misplaced block was reported
                // An output nothing assigns (jFuzzyLogic's demo files have them) only warns.
                Diagnostic d = make_diagnostic(DiagId::missing_defuzzify, v.name_span,
                                               fmt::format("output '{}' has no DEFUZZIFY block", v.name));
                if (!info.assigned) {
                    d.severity = Severity::warning;
                    d.message += " and no rule assigns it";
                }
                cx_.report(std::move(d));
                continue;
            }
            check_output_kind(v, info);
            if (cx_.options().resolution != 0) v.resolution = cx_.options().resolution;
            if (!v.range_given) estimate_universe(v, info);
        }
    }

    void check_output_kind(model::Variable& v, detail::VariableInfo& info) {
        if (v.terms.empty()) return;
        const bool all_crisp = std::all_of(v.terms.begin(), v.terms.end(),
                                           [](const model::Term& t) { return is_crisp(t.shape); });
        const bool all_singletons = std::all_of(v.terms.begin(), v.terms.end(),
                                                [](const model::Term& t) { return is_singleton(t.shape); });
        if (!info.method_given) {
            v.defuzzifier = all_crisp ? model::Defuzzifier::weighted_average : model::Defuzzifier::centroid;
            if (cx_.dialect() == model::Dialect::iec) {
                cx_.lint(make_diagnostic(DiagId::missing_method, info.header_span,
                                         fmt::format("output '{}' has no METHOD; using {}", v.name,
                                                     detail::name_of(v.defuzzifier))));
            }
            return;
        }
        const SourceSpan method = info.method_span;
        if (model::is_integral(v.defuzzifier)) {
            if (all_singletons) {
                // IEC: COG/COA are "not applicable if singletons are used"; the limit of COG over
                // spikes is the weighted average, which is what we compute.
                Diagnostic d = make_diagnostic(
                    DiagId::singleton_with_cog, method,
                    fmt::format("'{}' has only singleton terms; {} is not applicable to singletons, COGS is used",
                                v.name, detail::name_of(v.defuzzifier)));
                d.fix = FixIt{method, "METHOD : COGS;"};
                cx_.lint(std::move(d));
                v.defuzzifier = model::Defuzzifier::weighted_average;
                return;
            }
            const bool all_values = std::all_of(v.terms.begin(), v.terms.end(), [](const model::Term& t) {
                return is_crisp(t.shape) && !is_singleton(t.shape);
            });
            if (all_values) {
                Diagnostic d = make_diagnostic(
                    DiagId::method_needs_terms, method,
                    fmt::format("{} needs membership functions, but the terms of '{}' are crisp Takagi-Sugeno "
                                "values; use COGS (weighted average) or COGSS (weighted sum)",
                                detail::name_of(v.defuzzifier), v.name));
                d.notes.push_back({v.terms.front().name_span,
                                   fmt::format("'{}' is a {} value", v.terms.front().name,
                                               shape_word(v.terms.front().shape))});
                d.fix = FixIt{method, "METHOD : COGS;"};
                cx_.report(std::move(d));
                return;
            }
            for (const auto& t : v.terms) {
                if (!is_crisp(t.shape)) continue;
                Diagnostic d = make_diagnostic(
                    is_singleton(t.shape) ? DiagId::mixed_output_kinds : DiagId::method_needs_terms, t.name_span,
                    is_singleton(t.shape)
                        ? fmt::format("singleton '{}' mixed with membership functions in output '{}' under {}",
                                      t.name, v.name, detail::name_of(v.defuzzifier))
                        : fmt::format("term '{}' is a crisp {} value; {} needs membership functions (use COGS "
                                      "or COGSS for Takagi-Sugeno outputs)",
                                      t.name, shape_word(t.shape), detail::name_of(v.defuzzifier)));
                d.notes.push_back({method, "method set here"});
                cx_.report(std::move(d));
            }
            return;
        }
        // Weighted methods: crisp values (Takagi-Sugeno, singletons) or monotonic terms (Tsukamoto).
        const bool none_fit = std::none_of(v.terms.begin(), v.terms.end(), [](const model::Term& t) {
            return is_crisp(t.shape) || is_tsukamoto(t.shape);
        });
        if (none_fit) {
            Diagnostic d = make_diagnostic(
                DiagId::mixed_output_kinds, method,
                fmt::format("{} needs crisp values or monotonic (Tsukamoto) terms, but the terms of '{}' are "
                            "membership functions; use COG for a Mamdani output",
                            detail::name_of(v.defuzzifier), v.name));
            d.notes.push_back({v.terms.front().name_span, fmt::format("'{}' is a {}", v.terms.front().name,
                                                                      shape_word(v.terms.front().shape))});
            d.fix = FixIt{method, "METHOD : COG;"};
            cx_.report(std::move(d));
            return;
        }
        for (const auto& t : v.terms) {
            if (is_crisp(t.shape) || is_tsukamoto(t.shape)) continue;
            Diagnostic d = make_diagnostic(
                DiagId::mixed_output_kinds, t.name_span,
                fmt::format("term '{}' is a {}; {} needs crisp values or monotonic (Tsukamoto) terms", t.name,
                            shape_word(t.shape), detail::name_of(v.defuzzifier)));
            d.notes.push_back({method, "method set here"});
            cx_.report(std::move(d));
        }
    }

    void estimate_universe(model::Variable& v, const detail::VariableInfo& info) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& t : v.terms) {
            if (auto u = detail::term_universe(t)) {
                lo = std::min(lo, u->first);
                hi = std::max(hi, u->second);
            }
        }
        if (lo > hi) {
            // No term bounds it (Takagi-Sugeno, or no terms): jFuzzyLogic falls back on DEFAULT or 0.
            lo = hi = std::isfinite(v.default_value) ? v.default_value : 0.0;
        }
        v.range_low = lo;
        v.range_high = hi;
        if (cx_.dialect() != model::Dialect::jfuzzylogic && model::is_integral(v.defuzzifier)) {
            cx_.lint(make_diagnostic(DiagId::missing_range, info.header_span,
                                     fmt::format("output '{}' has no RANGE; using [{}, {}] from its terms", v.name,
                                                 number_text(lo), number_text(hi))));
        }
    }

    void order_blocks() {
        auto& blocks = st_.engine.blocks;
        const std::size_t n = blocks.size();
        if (n < 2) return;
        std::vector<std::set<std::uint32_t>> reads(n), writes(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (const auto& r : blocks[i].rules) {
                for (const auto& node : r.nodes)
                    if (node.variable != model::VariableId::none) reads[i].insert(index(node.variable));
                if (r.weight_variable != model::VariableId::none) reads[i].insert(index(r.weight_variable));
                for (const auto& c : r.consequents) {
                    if (c.variable != model::VariableId::none) writes[i].insert(index(c.variable));
                    if (c.weight_variable != model::VariableId::none) reads[i].insert(index(c.weight_variable));
                }
            }
        }
        // Block j depends on block i when j reads what i writes.
        std::vector<std::vector<std::size_t>> after(n);
        std::vector<std::size_t> pending(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = 0; j < n; ++j) {
                if (i == j) continue;
                const bool depends = std::any_of(writes[i].begin(), writes[i].end(),
                                                 [&](std::uint32_t v) { return reads[j].count(v) > 0; });
                if (depends) {
                    after[i].push_back(j);
                    ++pending[j];
                }
            }
        }
        std::vector<std::size_t> order;
        std::vector<bool> done(n, false);
        while (order.size() < n) {
            std::size_t next = n;
            for (std::size_t i = 0; i < n; ++i) {
                if (!done[i] && pending[i] == 0) {
                    next = i;
                    break;
                }
            }
            if (next == n) break;
            done[next] = true;
            order.push_back(next);
            for (std::size_t j : after[next]) --pending[j];
        }
        if (order.size() < n) {
            std::vector<std::size_t> cycle;
            for (std::size_t i = 0; i < n; ++i)
                if (!done[i]) cycle.push_back(i);
            auto label = [&](std::size_t i) {
                return blocks[i].name.empty() ? fmt::format("#{}", i + 1) : "'" + blocks[i].name + "'";
            };
            std::string names;
            for (std::size_t k = 0; k < cycle.size(); ++k) names += (k ? ", " : "") + label(cycle[k]);
            const SourceSpan at = st_.rule_blocks[cycle.front()]->name ? st_.rule_blocks[cycle.front()]->name->span
                                                                       : blocks[cycle.front()].span;
            Diagnostic d = make_diagnostic(DiagId::cyclic_dependency, at,
                                           fmt::format("rule blocks {} depend on each other's outputs", names));
            for (std::size_t k = 1; k < cycle.size(); ++k)
                d.notes.push_back({blocks[cycle[k]].span, fmt::format("rule block {} is here", label(cycle[k]))});
            cx_.report(std::move(d));
            return;
        }
        std::vector<model::RuleBlock> sorted;
        std::vector<const syntax::RuleBlock*> sorted_syntax;
        std::vector<EngineState::BlockSettings> sorted_settings;
        for (std::size_t i : order) {
            sorted.push_back(std::move(blocks[i]));
            sorted_syntax.push_back(st_.rule_blocks[i]);
            sorted_settings.push_back(st_.block_settings[i]);
        }
        blocks = std::move(sorted);
        st_.rule_blocks = std::move(sorted_syntax);
        st_.block_settings = std::move(sorted_settings);
    }
};

} // namespace

std::optional<model::Library> check(const syntax::Document& document, DiagnosticSink& sink,
                                    const CheckOptions& options) {
    Context cx(sink, options);
    model::Library library;
    std::map<std::string, SourceSpan> names;
    for (const auto& fb : document.function_blocks) {
        if (fb.name) {
            auto [it, inserted] = names.emplace(fb.name->text, fb.name->span);
            if (!inserted) {
                Diagnostic d = make_diagnostic(DiagId::duplicate_block, fb.name->span,
                                               fmt::format("function block '{}' is defined twice", fb.name->text));
                d.notes.push_back({it->second, "first defined here"});
                cx.report(std::move(d));
            }
        }
        library.engines.push_back(EngineChecker(cx, fb).run());
    }
    if (cx.failed()) return std::nullopt;
    return library;
}

} // namespace fuzzy::semantic
