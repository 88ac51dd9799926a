// SPDX-License-Identifier: MIT
#include <fuzzy/io/fcl.hpp>

#include "io/io_util.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <set>
#include <type_traits>

namespace fuzzy::io {

namespace m = fuzzy::model;
using detail::number;
using Kind = m::ConditionNode::Kind;

namespace {

constexpr std::array<std::string_view, 66> jfl_reserved{
    "FUNCTION_BLOCK", "END_FUNCTION_BLOCK", "VAR_INPUT", "VAR_OUTPUT", "END_VAR", "FUZZIFY", "END_FUZZIFY",
    "DEFUZZIFY", "END_DEFUZZIFY", "RULEBLOCK", "END_RULEBLOCK", "TERM", "RANGE", "METHOD", "DEFAULT", "ACCU",
    "ACT", "AND", "OR", "NOT", "IS", "IF", "THEN", "WITH", "RULE", "REAL", "NC", "COG", "COGS", "COGF", "COA",
    "LM", "RM", "MM", "MIN", "MAX", "PROD", "ASUM", "BSUM", "BDIF", "NSUM", "PROBOR", "SUM", "DMIN", "DMAX",
    "NIPMIN", "NIPMAX", "HAMACHER", "EINSTEIN", "TRIAN", "TRAPE", "GAUSS", "GAUSS2", "GBELL", "SIGM", "DSIGM",
    "COSINE", "SINGLETONS", "FUNCTION", "EXP", "LN", "LOG", "SIN", "COS", "TAN", "ABS"};

constexpr std::array<std::string_view, 12> fl_reserved{"if",   "then",     "is",        "and",    "or",  "with",
                                                       "not",  "very",     "somewhat",  "seldom", "any", "extremely"};

bool is_identifier(std::string_view s, bool allow_leading_underscore) {
    if (s.empty()) return false;
    const auto c0 = static_cast<unsigned char>(s[0]);
    if (!(std::isalpha(c0) || (allow_leading_underscore && s[0] == '_'))) return false;
    return std::all_of(s.begin(), s.end(),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// jFuzzyLogic's AND/OR pairs: each line sets both members (HAMACHER pairs with EINSTEIN there).
struct JflPair {
    m::TNorm conjunction;
    m::SNorm disjunction;
    std::string_view and_name, or_name;
};
constexpr std::array<JflPair, 6> jfl_pairs{{
    {m::TNorm::minimum, m::SNorm::maximum, "MIN", "MAX"},
    {m::TNorm::product, m::SNorm::algebraic_sum, "PROD", "ASUM"},
    {m::TNorm::bounded_difference, m::SNorm::bounded_sum, "BDIF", "BSUM"},
    {m::TNorm::drastic_product, m::SNorm::drastic_sum, "DMIN", "DMAX"},
    {m::TNorm::nilpotent_minimum, m::SNorm::nilpotent_maximum, "NIPMIN", "NIPMAX"},
    {m::TNorm::hamacher_product, m::SNorm::einstein_sum, "HAMACHER", "EINSTEIN"},
}};

std::string_view jfl_accumulation(m::SNorm n) {
    switch (n) {
    case m::SNorm::maximum: return "MAX";
    case m::SNorm::bounded_sum: return "BSUM";
    case m::SNorm::normalized_sum: return "NSUM";
    case m::SNorm::algebraic_sum: return "PROBOR";
    case m::SNorm::unbounded_sum: return "SUM";
    default: return {};
    }
}

class FclWriter {
public:
    FclWriter(const m::Engine& engine, const FclWriteOptions& options, DiagnosticSink& sink)
        : e_(engine), o_(options), sink_(sink), pad_(static_cast<std::size_t>(std::max(0, options.indent)), ' ') {}

    std::string run() {
        check_names();
        line(0, e_.name.empty() ? "FUNCTION_BLOCK" : fmt::format("FUNCTION_BLOCK {}", e_.name));
        blank();
        declarations();
        for (const auto id : e_.inputs) fuzzify(e_.variable(id));
        for (const auto id : e_.outputs) defuzzify(e_.variable(id));
        for (std::size_t b = 0; b < e_.blocks.size(); ++b) rule_block(e_.blocks[b], b);
        line(0, "END_FUNCTION_BLOCK");
        return std::move(out_);
    }

private:
    bool fl() const { return o_.dialect == m::Dialect::fuzzylite; }
    bool jfl() const { return o_.dialect == m::Dialect::jfuzzylogic; }
    std::string_view dialect_name() const { return fl() ? "fuzzylite" : jfl() ? "jFuzzyLogic" : "IEC FCL"; }

    void line(int level, std::string_view text) {
        for (int i = 0; i < level; ++i) out_ += pad_;
        out_ += text;
        out_ += '\n';
    }
    void blank() { out_ += '\n'; }
    std::string end(std::string text) const { return text + ';'; }
    std::string stmt(std::string text) const { return text + ';'; }

    void fail(const SourceSpan& span, std::string message) {
        detail::report_at(sink_, DiagId::not_expressible, span, std::move(message));
    }
    void lossy(const SourceSpan& span, std::string message) {
        detail::report_at(sink_, DiagId::lossy_conversion, span, std::move(message));
    }

    void check_name(std::string_view name, const SourceSpan& span, std::string_view what) {
        if (jfl()) {
            if (!is_identifier(name, false))
                fail(span, fmt::format("{} name '{}' is not a jFuzzyLogic identifier", what, name));
            else if (std::any_of(jfl_reserved.begin(), jfl_reserved.end(),
                                 [&](std::string_view r) { return detail::is_case_insensitive_equal(r, name); }))
                fail(span, fmt::format("{} name '{}' is a jFuzzyLogic keyword", what, name));
        } else if (fl()) {
            if (!is_identifier(name, true))
                fail(span, fmt::format("{} name '{}' is not a fuzzylite identifier", what, name));
            else if (std::any_of(fl_reserved.begin(), fl_reserved.end(),
                                 [&](std::string_view r) { return detail::is_case_insensitive_equal(r, name); }))
                fail(span, fmt::format("{} name '{}' is a word of fuzzylite's rule language", what, name));
        }
    }

    void check_names() {
        for (const auto& v : e_.variables) {
            check_name(v.name, v.name_span, "variable");
            for (const auto& t : v.terms) check_name(t.name, t.name_span, "term");
        }
        if (jfl())
            for (const auto& b : e_.blocks)
                if (!b.name.empty()) check_name(b.name, b.span, "rule block");
        if (!jfl() && !fl()) return;
        bool uses_nsum = false;
        for (const auto& b : e_.blocks) uses_nsum |= b.accumulation == m::SNorm::normalized_sum;
        for (const auto id : e_.outputs) uses_nsum |= e_.variable(id).accumulation == m::SNorm::normalized_sum;
        if (uses_nsum && e_.nsum_mode == m::NormalizedSumMode::global)
            fail(e_.span, fmt::format("{} normalises NSUM pointwise; this engine uses the IEC global NSUM",
                                      dialect_name()));
    }

    bool has_range(const m::Variable& v) const { return std::isfinite(v.range_low) && std::isfinite(v.range_high); }
    std::string range(const m::Variable& v) const {
        return stmt(fmt::format("RANGE := ({} .. {})", number(v.range_low), number(v.range_high)));
    }

    void declarations() {
        line(0, "VAR_INPUT");
        for (const auto id : e_.inputs) declaration(e_.variable(id));
        line(0, "END_VAR");
        blank();
        line(0, "VAR_OUTPUT");
        for (const auto id : e_.outputs) declaration(e_.variable(id));
        line(0, "END_VAR");
        blank();
    }

    void declaration(const m::Variable& v) {
        std::string text = fl() ? fmt::format("{}: REAL", v.name) : fmt::format("{} : REAL", v.name);
        if (!std::isnan(v.initial_value)) {
            if (jfl() || fl())
                lossy(v.span, fmt::format("{} has no initial value; ':= {}' of '{}' is dropped", dialect_name(),
                                          number(v.initial_value), v.name));
            else
                text += fmt::format(" := {}", number(v.initial_value));
        }
        line(1, stmt(text));
        if (jfl() && v.kind == m::VariableKind::input && has_range(v)) line(1, range(v));
    }

    void fuzzify(const m::Variable& v) {
        line(0, fmt::format("FUZZIFY {}", v.name));
        if (!jfl() && has_range(v)) line(1, range(v));
        terms(v);
        if (!v.enabled) {
            if (jfl()) fail(v.span, fmt::format("jFuzzyLogic cannot disable variable '{}'", v.name));
            else line(1, stmt("ENABLED : FALSE"));
        }
        if (v.lock_range) fail(v.span, fmt::format("FCL cannot lock the range of input '{}'", v.name));
        line(0, "END_FUZZIFY");
        blank();
    }

    std::vector<const m::RuleBlock*> writers_of(m::VariableId id) const {
        std::vector<const m::RuleBlock*> blocks;
        for (const auto& b : e_.blocks) {
            const bool writes = std::any_of(b.rules.begin(), b.rules.end(), [&](const m::Rule& r) {
                return std::any_of(r.consequents.begin(), r.consequents.end(),
                                   [&](const m::Consequent& c) { return c.variable == id; });
            });
            if (writes) blocks.push_back(&b);
        }
        return blocks;
    }

    /// The accumulation that applies to an output, when one does.
    std::optional<m::SNorm> accumulation_of(const m::Variable& v, m::VariableId id, bool& conflict) const {
        conflict = false;
        if (v.accumulation) return v.accumulation;
        const auto blocks = writers_of(id);
        if (blocks.empty()) return std::nullopt;
        for (const auto* b : blocks) conflict |= b->accumulation != blocks.front()->accumulation;
        return blocks.front()->accumulation;
    }

    void defuzzify(const m::Variable& v) {
        const auto id = *e_.find_variable(v.name);
        line(0, fmt::format("DEFUZZIFY {}", v.name));
        if (fl() && has_range(v)) line(1, range(v));
        terms(v);
        // METHOD
        std::string_view method = detail::fcl_defuzzifier(v.defuzzifier);
        if (jfl() && v.defuzzifier == m::Defuzzifier::weighted_sum) {
            fail(v.span, fmt::format("jFuzzyLogic has no weighted-sum defuzzifier (output '{}')", v.name));
            method = "COGS";
        }
        line(1, stmt(fmt::format("METHOD : {}", method)));
        if (v.resolution != 0 && m::is_integral(v.defuzzifier))
            lossy(v.span, fmt::format("FCL cannot state the resolution {} of '{}'; the reader's default applies",
                                      v.resolution, v.name));
        // ACCU: per variable for fuzzylite; IEC only when it differs from the rule blocks'
        if (m::is_integral(v.defuzzifier)) {
            bool conflict = false;
            const auto accu = accumulation_of(v, id, conflict);
            if (fl()) {
                if (conflict)
                    fail(v.span, fmt::format("rule blocks writing '{}' accumulate differently; fuzzylite has one "
                                             "accumulation per output",
                                             v.name));
                line(1, stmt(fmt::format("ACCU : {}", detail::fcl_snorm(accu.value_or(m::SNorm::maximum)))));
            } else if (v.accumulation) {
                const auto blocks = writers_of(id);
                const bool differs = std::any_of(blocks.begin(), blocks.end(), [&](const m::RuleBlock* b) {
                    return b->accumulation != *v.accumulation;
                });
                // jFuzzyLogic: the ACCU line of the rule block carries it (see jfl_operators)
                if (differs && !jfl()) line(1, stmt(fmt::format("ACCU : {}", detail::fcl_snorm(*v.accumulation))));
            }
        }
        // DEFAULT
        if (fl()) {
            line(1, stmt(fmt::format("DEFAULT := {}{}", number(v.default_value), v.no_change ? " | NC" : "")));
        } else if (v.no_change) {
            line(1, stmt("DEFAULT := NC"));
        } else if (!std::isnan(v.default_value) || !jfl()) {
            if (jfl() && std::isinf(v.default_value))
                fail(v.span, fmt::format("jFuzzyLogic numbers cannot be infinite (default of '{}')", v.name));
            else
                line(1, stmt(fmt::format("DEFAULT := {}", number(v.default_value))));
        }
        if (v.lock_range) {
            if (jfl()) fail(v.span, fmt::format("jFuzzyLogic cannot lock the range of '{}'", v.name));
            else line(1, stmt("LOCK : RANGE"));
        }
        if (!fl() && has_range(v)) line(1, range(v));
        if (!v.enabled) {
            if (jfl()) fail(v.span, fmt::format("jFuzzyLogic cannot disable variable '{}'", v.name));
            else line(1, stmt("ENABLED : FALSE"));
        }
        line(0, "END_DEFUZZIFY");
        blank();
    }

    void terms(const m::Variable& v) {
        std::size_t width = 0;
        for (const auto& t : v.terms) width = std::max(width, t.name.size());
        for (const auto& t : v.terms) {
            auto body = term_body(v, t);
            if (!body) {
                line(1, fmt::format("// TERM {} not written: see the error", t.name));
                continue;
            }
            line(1, stmt(fmt::format("TERM {:<{}} := {}", t.name, width, *body)));
        }
    }

    /// The text of one parameter: a number, or the variable it is bound to.
    std::string param(const m::Term& t, std::uint32_t slot, double value) const {
        for (const auto& b : t.bindings)
            if (b.slot == slot) return (b.negated ? "-" : "") + e_.variable(b.variable).name;
        return number(value);
    }

    std::string class_form(const m::Term& t, std::string_view name, const std::vector<double>& p, bool height) const {
        std::string s(name);
        for (std::size_t i = 0; i < p.size(); ++i) s += ' ' + param(t, static_cast<std::uint32_t>(i), p[i]);
        if (height && t.height != 1.0) s += ' ' + number(t.height);
        return s;
    }

    std::string points_form(const m::Term& t, const std::vector<double>& x, const std::vector<double>& y,
                            double scale) const {
        std::string s;
        for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
            if (i > 0) s += ' ';
            const auto xs = param(t, static_cast<std::uint32_t>(2 * i), x[i]);
            const bool y_bound = std::any_of(t.bindings.begin(), t.bindings.end(),
                                             [&](const m::ParameterBinding& b) { return b.slot == 2 * i + 1; });
            const auto ys = y_bound ? param(t, static_cast<std::uint32_t>(2 * i + 1), y[i]) : number(y[i] * scale);
            s += fmt::format("({}, {})", xs, ys);
        }
        return s;
    }

    std::optional<std::string> term_body(const m::Variable& v, const m::Term& t) {
        if (jfl()) return jfl_term(v, t);
        if (fl()) return fl_term(v, t);
        return iec_term(t);
    }

    std::optional<std::string> iec_term(const m::Term& t) {
        return std::visit(
            [&](const auto& s) -> std::optional<std::string> {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, m::Points>) return points_form(t, s.x, s.y, t.height);
                else if constexpr (std::is_same_v<T, m::Singleton>) {
                    if (t.height != 1.0)
                        return fail(t.span, fmt::format("term '{}': FCL singletons take no height", t.name)), std::nullopt;
                    return param(t, 0, s.x);
                } else if constexpr (std::is_same_v<T, m::Singletons>) {
                    if (t.height != 1.0) return fail(t.span, fmt::format("term '{}': SINGLETONS take no height", t.name)), std::nullopt;
                    return "SINGLETONS " + points_form(t, s.x, s.y, 1.0);
                } else if constexpr (std::is_same_v<T, m::Gauss2>) {
                    if (t.height != 1.0) return fail(t.span, fmt::format("term '{}': GAUSS2 takes no height", t.name)), std::nullopt;
                    return class_form(t, "GAUSS2", {s.mean_a, s.sd_a, s.mean_b, s.sd_b}, false);
                } else if constexpr (std::is_same_v<T, m::SigmoidDifference>) {
                    if (s.clamped) {
                        if (t.height != 1.0) return fail(t.span, fmt::format("term '{}': DSIGM takes no height", t.name)), std::nullopt;
                        // jFuzzyLogic order: DSIGM a1 c1 a2 c2 (slope, center) twice
                        std::string out = "DSIGM";
                        out += ' ' + param(t, 1, s.rising) + ' ' + param(t, 0, s.left);
                        out += ' ' + param(t, 2, s.falling) + ' ' + param(t, 3, s.right);
                        return out;
                    }
                    return class_form(t, "SigmoidDifference", {s.left, s.rising, s.falling, s.right}, true);
                } else if constexpr (std::is_same_v<T, m::Function>) {
                    return "FUNCTION " + s.expr.text;
                } else if constexpr (std::is_same_v<T, m::Cosine>) {
                    // `Cosine c w` reads as jFuzzyLogic's `COSINE w c` under --dialect jfuzzylogic;
                    // upper-case COSINE (half width first) means the same in every dialect
                    if (t.height == 1.0 && t.bindings.empty())
                        return fmt::format("COSINE {} {}", number(s.width / 2), number(s.center));
                    return class_form(t, "Cosine", {s.center, s.width}, true);
                } else {
                    const auto shape = detail::fuzzylite_shape(t.shape, e_);
                    if (!shape) return fail(t.span, fmt::format("term '{}' cannot be written", t.name)), std::nullopt;
                    return class_form(t, shape->name, shape->parameters, true);
                }
            },
            t.shape);
    }

    std::optional<std::string> fl_term(const m::Variable& v, const m::Term& t) {
        if (!t.bindings.empty()) {
            fail(t.span, fmt::format("fuzzylite cannot bind the parameters of term '{}' to variables", t.name));
            return std::nullopt;
        }
        const bool weighted = v.kind == m::VariableKind::output && !m::is_integral(v.defuzzifier);
        if (const auto* p = std::get_if<m::Points>(&t.shape)) {
            if (t.height == 1.0) return points_form(t, p->x, p->y, 1.0);
            return class_form(t, "Discrete", detail::fuzzylite_shape(t.shape, e_)->parameters, true);
        }
        if (const auto* s = std::get_if<m::Singleton>(&t.shape)) {
            if (weighted && t.height == 1.0) return number(s->x);
            // an input singleton is 1 at exactly x: fuzzylite's Rectangle x x
            if (v.kind == m::VariableKind::input) return class_form(t, "Rectangle", {s->x, s->x}, true);
            fail(t.span, fmt::format("fuzzylite has no singleton term ('{}' of '{}')", t.name, v.name));
            return std::nullopt;
        }
        if (const auto* c = std::get_if<m::Constant>(&t.shape)) return number(c->value);
        if (const auto* f = std::get_if<m::Function>(&t.shape)) {
            if (e_.dialect != m::Dialect::fuzzylite)
                lossy(t.span, fmt::format("the function text of term '{}' is copied as written", t.name));
            return "Function " + f->expr.text;
        }
        const auto shape = detail::fuzzylite_shape(t.shape, e_);
        if (!shape) {
            fail(t.span, fmt::format("fuzzylite cannot express the {} term '{}' of '{}'",
                                     detail::shape_kind(t.shape), t.name, v.name));
            return std::nullopt;
        }
        return class_form(t, shape->name, shape->parameters, true);
    }

    std::optional<std::string> jfl_term(const m::Variable& v, const m::Term& t) {
        auto no_height = [&](std::optional<std::string> s) -> std::optional<std::string> {
            if (t.height != 1.0) {
                fail(t.span, fmt::format("jFuzzyLogic terms have no height ('{}' of '{}')", t.name, v.name));
                return std::nullopt;
            }
            return s;
        };
        auto bad = [&]() -> std::optional<std::string> {
            fail(t.span, fmt::format("jFuzzyLogic cannot express the {} term '{}' of '{}'",
                                     detail::shape_kind(t.shape), t.name, v.name));
            return std::nullopt;
        };
        auto check_finite = [&](std::initializer_list<double> values) {
            for (double d : values)
                if (!std::isfinite(d)) return false;
            return true;
        };
        return std::visit(
            [&](const auto& s) -> std::optional<std::string> {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, m::Triangle>) {
                    if (!check_finite({s.a, s.b, s.c})) return bad();
                    return no_height(class_form(t, "TRIAN", {s.a, s.b, s.c}, false));
                } else if constexpr (std::is_same_v<T, m::Trapezoid>) {
                    if (!check_finite({s.a, s.b, s.c, s.d})) return bad();
                    return no_height(class_form(t, "TRAPE", {s.a, s.b, s.c, s.d}, false));
                } else if constexpr (std::is_same_v<T, m::Points>) {
                    return points_form(t, s.x, s.y, t.height);
                } else if constexpr (std::is_same_v<T, m::Ramp>) {
                    if (s.start == s.end || !t.bindings.empty() || !check_finite({s.start, s.end})) return bad();
                    const std::vector<double> x = s.start < s.end ? std::vector{s.start, s.end} : std::vector{s.end, s.start};
                    const std::vector<double> y = s.start < s.end ? std::vector{0.0, 1.0} : std::vector{1.0, 0.0};
                    return points_form(m::Term{}, x, y, t.height);
                } else if constexpr (std::is_same_v<T, m::Singleton>) {
                    return no_height(param(t, 0, s.x));
                } else if constexpr (std::is_same_v<T, m::Constant>) {
                    return no_height(number(s.value));
                } else if constexpr (std::is_same_v<T, m::Singletons>) {
                    return no_height("SINGLETONS " + points_form(t, s.x, s.y, 1.0));
                } else if constexpr (std::is_same_v<T, m::Gaussian>) {
                    return no_height(class_form(t, "GAUSS", {s.mean, s.sd}, false));
                } else if constexpr (std::is_same_v<T, m::Gauss2>) {
                    return no_height(class_form(t, "GAUSS2", {s.mean_a, s.sd_a, s.mean_b, s.sd_b}, false));
                } else if constexpr (std::is_same_v<T, m::GaussianProduct>) {
                    if (!(s.mean_a <= s.mean_b)) return bad();
                    return no_height(class_form(t, "GAUSS2", {s.mean_a, s.sd_a, s.mean_b, s.sd_b}, false));
                } else if constexpr (std::is_same_v<T, m::Bell>) {
                    if (!t.bindings.empty()) return bad();
                    return no_height(fmt::format("GBELL {} {} {}", number(s.width), number(s.slope), number(s.center)));
                } else if constexpr (std::is_same_v<T, m::Cosine>) {
                    if (!t.bindings.empty()) return bad();
                    return no_height(fmt::format("COSINE {} {}", number(s.width / 2), number(s.center)));
                } else if constexpr (std::is_same_v<T, m::Sigmoid>) {
                    if (!t.bindings.empty()) return bad();
                    return no_height(fmt::format("SIGM {} {}", number(s.slope), number(s.inflection)));
                } else if constexpr (std::is_same_v<T, m::SigmoidDifference>) {
                    const bool same = s.rising == s.falling && s.rising > 0 && s.left <= s.right;
                    if ((!s.clamped && !same) || !t.bindings.empty()) return bad();
                    return no_height(fmt::format("DSIGM {} {} {} {}", number(s.rising), number(s.left),
                                                 number(s.falling), number(s.right)));
                } else if constexpr (std::is_same_v<T, m::Function>) {
                    if (e_.dialect != m::Dialect::jfuzzylogic)
                        lossy(t.span, fmt::format("the function text of term '{}' is copied as written", t.name));
                    return no_height("FUNCTION " + s.expr.text);
                } else {
                    return bad();
                }
            },
            t.shape);
    }

    // ----- rule blocks

    static bool uses(const m::RuleBlock& b, Kind kind) {
        for (const auto& r : b.rules)
            for (const auto& n : r.nodes)
                if (n.kind == kind) return true;
        return false;
    }

    void rule_block(const m::RuleBlock& b, std::size_t index) {
        std::string header = "RULEBLOCK";
        if (!b.name.empty()) header += ' ' + b.name;
        else if (!fl()) header += fmt::format(" No{}", index + 1);
        line(0, header);
        if (jfl()) {
            jfl_operators(b);
        } else {
            line(1, stmt(fmt::format("AND : {}", detail::fcl_tnorm(b.conjunction))));
            line(1, stmt(fmt::format("OR : {}", detail::fcl_snorm(b.disjunction))));
            line(1, stmt(fmt::format("ACT : {}", detail::fcl_tnorm(b.activation))));
            if (!fl()) line(1, stmt(fmt::format("ACCU : {}", detail::fcl_snorm(b.accumulation))));
        }
        if (!b.enabled) {
            if (jfl()) fail(b.span, "jFuzzyLogic cannot disable a rule block");
            else line(1, stmt("ENABLED : FALSE"));
        }
        for (std::size_t i = 0; i < b.rules.size(); ++i) rule(b, b.rules[i], i);
        line(0, "END_RULEBLOCK");
        blank();
    }

    void jfl_operators(const m::RuleBlock& b) {
        const bool and_used = uses(b, Kind::conjunction);
        const bool or_used = uses(b, Kind::disjunction);
        const JflPair* pair = nullptr;
        for (const auto& p : jfl_pairs) {
            const bool and_ok = !and_used || p.conjunction == b.conjunction;
            const bool or_ok = !or_used || p.disjunction == b.disjunction;
            if (and_ok && or_ok && (p.conjunction == b.conjunction || p.disjunction == b.disjunction)) {
                pair = &p;
                break;
            }
        }
        if (pair == nullptr && !and_used && !or_used) pair = &jfl_pairs[0];
        if (pair == nullptr) {
            fail(b.span, fmt::format("jFuzzyLogic sets AND and OR as a pair; AND : {} with OR : {} is not one",
                                     detail::fcl_tnorm(b.conjunction), detail::fcl_snorm(b.disjunction)));
            pair = &jfl_pairs[0];
        }
        line(1, stmt(fmt::format("AND : {}", pair->and_name)));
        line(1, stmt(fmt::format("OR : {}", pair->or_name)));
        if (b.activation != m::TNorm::minimum && b.activation != m::TNorm::product)
            fail(b.span, fmt::format("jFuzzyLogic activation is MIN or PROD, not {}", detail::fcl_tnorm(b.activation)));
        line(1, stmt(fmt::format("ACT : {}", b.activation == m::TNorm::product ? "PROD" : "MIN")));
        // the accumulation of the outputs this block writes (a variable's own wins)
        std::optional<m::SNorm> accu;
        for (const auto& r : b.rules)
            for (const auto& c : r.consequents) {
                const auto& v = e_.variable(c.variable);
                if (!m::is_integral(v.defuzzifier)) continue;
                const auto own = v.accumulation.value_or(b.accumulation);
                if (accu && *accu != own)
                    fail(v.span, fmt::format("jFuzzyLogic accumulates per rule block; the outputs of block '{}' "
                                             "accumulate differently",
                                             b.name));
                accu = own;
            }
        if (!accu) accu = b.accumulation;
        const auto name = jfl_accumulation(*accu);
        if (name.empty()) fail(b.span, fmt::format("jFuzzyLogic cannot accumulate with {}", detail::fcl_snorm(*accu)));
        line(1, stmt(fmt::format("ACCU : {}", name.empty() ? "MAX" : name)));
    }

    std::string label(const m::Rule& r, std::size_t i) const {
        if (!r.label.empty() && (is_identifier(r.label, !jfl()) ||
                                 std::all_of(r.label.begin(), r.label.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })))
            return r.label;
        return std::to_string(i + 1);
    }

    /// Folds equal per-conclusion weights into the rule weight; false when they differ.
    bool fold_weights(m::Rule& r) const {
        if (r.consequents.empty()) return true;
        const auto& first = r.consequents.front();
        for (const auto& c : r.consequents)
            if (c.weight != first.weight || c.weight_variable != m::VariableId::none) return false;
        r.weight *= first.weight;
        for (auto& c : r.consequents) c.weight = 1.0;
        return true;
    }

    /// IEC has a WITH per conclusion and one after the whole conclusion, and a trailing WITH is
    /// the rule's. So the last conclusion carries no weight of its own: one without weight goes
    /// last, or the last one's weight moves into the rule weight (the others divided by it).
    void iec_weights(m::Rule& r) const {
        const bool literal = std::all_of(r.consequents.begin(), r.consequents.end(),
                                         [](const m::Consequent& c) { return c.weight_variable == m::VariableId::none; });
        if (!literal || r.consequents.empty() || fold_weights(r)) return;
        if (r.weight_variable != m::VariableId::none) return;
        auto last = std::find_if(r.consequents.begin(), r.consequents.end(),
                                 [](const m::Consequent& c) { return c.weight == 1.0; });
        if (last == r.consequents.end())
            last = std::find_if(r.consequents.begin(), r.consequents.end(),
                                [](const m::Consequent& c) { return c.weight != 0.0; });
        if (last == r.consequents.end()) return;
        std::rotate(last, last + 1, r.consequents.end());
        const double w = r.consequents.back().weight;
        for (auto& c : r.consequents) c.weight /= w;
        r.weight *= w;
    }

    void rule(const m::RuleBlock& b, const m::Rule& original, std::size_t i) {
        m::Rule r = original;
        detail::RuleStyle style;
        bool ok = true;
        auto refuse = [&](std::string why) {
            fail(original.span, fmt::format("{} cannot express rule {}: {}", dialect_name(), label(original, i), why));
            ok = false;
        };
        if (!fl() && !jfl()) iec_weights(r);
        if (fl() || jfl()) {
            if (!fold_weights(r)) refuse("different weights per conclusion");
            if (r.weight_variable != m::VariableId::none) refuse("a variable as the rule weight");
            if (!std::isfinite(r.weight)) refuse("a non-finite weight");
        }
        if (fl()) {
            std::string why;
            if (!detail::push_negations(b, r, why)) refuse(why);
            style.upper_keywords = false;
            style.not_as_hedge = true;
            style.consequent_and = true;
            style.per_consequent_with = false;
        } else if (jfl()) {
            for (const auto& n : r.nodes) {
                if (n.kind == Kind::degree) refuse("a bare variable as a degree");
                if (n.kind == Kind::proposition && !(n.hedges.empty() ||
                                                     (n.hedges.size() == 1 && n.hedges[0] == m::Hedge::negation)))
                    refuse("hedges other than NOT");
            }
            for (const auto& c : r.consequents)
                if (!c.hedges.empty()) refuse("hedges in a conclusion");
            style.per_consequent_with = false;
        }
        if (!ok) {
            line(1, fmt::format("// RULE {} not written: see the error", label(original, i)));
            return;
        }
        const auto text = detail::rule_text(e_, r, style);
        if (fl()) line(1, fmt::format("RULE {} : {}", label(original, i), text));
        else line(1, stmt(fmt::format("RULE {} : {}", label(original, i), text)));
    }

    const m::Engine& e_;
    const FclWriteOptions& o_;
    DiagnosticSink& sink_;
    std::string pad_;
    std::string out_;
};

} // namespace

std::string to_fcl(const m::Engine& engine, const FclWriteOptions& options, DiagnosticSink& sink) {
    const auto named = detail::with_identifier_names(engine, sink, "FCL");
    FclWriter w{named, options, sink};
    return w.run();
}

std::string to_fcl(const m::Library& library, const FclWriteOptions& options, DiagnosticSink& sink) {
    std::string out;
    for (std::size_t i = 0; i < library.engines.size(); ++i) {
        if (i > 0) out += '\n';
        out += to_fcl(library.engines[i], options, sink);
    }
    return out;
}

} // namespace fuzzy::io
