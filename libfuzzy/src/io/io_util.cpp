// SPDX-License-Identifier: MIT
#include "io/io_util.hpp"

#include <fuzzy/syntax/parse.hpp>

#include "syntax/prepare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace fuzzy::io::detail {

namespace m = fuzzy::model;

std::string number(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (value == 0.0) return "0"; // also -0
    return fmt::format("{}", value);
}

std::optional<double> parse_number(std::string_view text) {
    if (text.empty()) return std::nullopt;
    std::string lower;
    for (char c : text) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    if (lower == "nan" || lower == "+nan" || lower == "-nan") return std::numeric_limits<double>::quiet_NaN();
    if (lower == "inf" || lower == "+inf" || lower == "infinity") return std::numeric_limits<double>::infinity();
    if (lower == "-inf" || lower == "-infinity") return -std::numeric_limits<double>::infinity();
    std::string_view t = text;
    if (t.front() == '+') t.remove_prefix(1);
    double value = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc{} || ptr != t.data() + t.size()) return std::nullopt;
    return value;
}

bool is_case_insensitive_equal(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

void report(DiagnosticSink& sink, DiagId id, FileId file, std::size_t begin, std::size_t end, std::string message) {
    SourceSpan span{file, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(std::max(begin, end))};
    sink.report(make_diagnostic(id, span, std::move(message)));
}

bool screen_file(const SourceFile& file, DiagnosticSink& sink) {
    return syntax::parser::screen_text(file, sink, syntax::ParseOptions{}.max_file_bytes);
}

std::size_t report_invalid_utf8(DiagnosticSink& sink, FileId file, std::string_view text, std::size_t offset,
                                std::size_t& reported) {
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    const auto* last = p + text.size();
    std::size_t runs = 0;
    for (const unsigned char* q = p; q != last;) {
        std::uint32_t code = 0;
        if (const std::size_t n = syntax::parser::utf8_length(q, last, code); n != 0) {
            q += n;
            continue;
        }
        const unsigned char* run = q;
        while (q != last && syntax::parser::utf8_length(q, last, code) == 0) ++q;
        ++runs;
        if (reported++ < 20) {
            const auto begin = offset + static_cast<std::size_t>(run - p);
            report(sink, DiagId::invalid_character, file, begin, offset + static_cast<std::size_t>(q - p),
                   fmt::format("invalid UTF-8 byte 0x{:02X}", *run));
        }
    }
    return runs;
}

void report_at(DiagnosticSink& sink, DiagId id, const SourceSpan& span, std::string message) {
    sink.report(make_diagnostic(id, span, std::move(message)));
}

namespace {

std::string identifier_for(std::string_view name) {
    std::string out;
    for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
    if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), 'v');
    return out;
}

bool is_plain_identifier(std::string_view name) {
    return !name.empty() && std::isalpha(static_cast<unsigned char>(name[0])) &&
           std::all_of(name.begin(), name.end(),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

template <class Taken>
std::string unique(std::string candidate, const Taken& taken) {
    if (!taken(candidate)) return candidate;
    for (int i = 2;; ++i) {
        auto c = fmt::format("{}_{}", candidate, i);
        if (!taken(c)) return c;
    }
}

} // namespace

m::Engine with_identifier_names(const m::Engine& engine, DiagnosticSink& sink, std::string_view format) {
    m::Engine e = engine;
    for (std::size_t i = 0; i < e.variables.size(); ++i) {
        auto& v = e.variables[i];
        if (!is_plain_identifier(v.name)) {
            const auto name = unique(identifier_for(v.name), [&](const std::string& c) {
                return std::any_of(e.variables.begin(), e.variables.end(), [&](const m::Variable& o) { return o.name == c; });
            });
            report_at(sink, DiagId::lossy_conversion, v.name_span,
                      fmt::format("variable '{}' is written as '{}' ({} names are identifiers)", v.name, name, format));
            v.name = name;
        }
        for (auto& t : v.terms) {
            if (is_plain_identifier(t.name)) continue;
            const auto name = unique(identifier_for(t.name), [&](const std::string& c) {
                return std::any_of(v.terms.begin(), v.terms.end(), [&](const m::Term& o) { return o.name == c; });
            });
            report_at(sink, DiagId::lossy_conversion, t.name_span,
                      fmt::format("term '{}' of '{}' is written as '{}' ({} names are identifiers)", t.name, v.name,
                                  name, format));
            t.name = name;
        }
    }
    if (!is_plain_identifier(e.name) && !e.name.empty()) e.name = identifier_for(e.name);
    for (auto& b : e.blocks)
        if (!is_plain_identifier(b.name) && !b.name.empty()) b.name = identifier_for(b.name);
    return e;
}

std::string_view shape_kind(const m::Membership& shape) noexcept {
    static constexpr std::array<std::string_view, std::variant_size_v<m::Membership>> names{
        "triangle", "trapezoid", "rectangle", "ramp", "points", "singleton", "singletons", "gaussian",
        "gaussian_product", "gauss2", "bell", "cosine", "sigmoid", "sigmoid_difference", "sigmoid_product",
        "pi_shape", "s_shape", "z_shape", "spike", "binary", "concave", "constant", "linear", "function"};
    return names[shape.index()];
}

std::optional<ShapeText> fuzzylite_shape(const m::Membership& shape, const m::Engine& engine) {
    return std::visit(
        [&](const auto& s) -> std::optional<ShapeText> {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, m::Triangle>) return ShapeText{"Triangle", {s.a, s.b, s.c}};
            else if constexpr (std::is_same_v<T, m::Trapezoid>) return ShapeText{"Trapezoid", {s.a, s.b, s.c, s.d}};
            else if constexpr (std::is_same_v<T, m::Rectangle>) return ShapeText{"Rectangle", {s.start, s.end}};
            else if constexpr (std::is_same_v<T, m::Ramp>) return ShapeText{"Ramp", {s.start, s.end}};
            else if constexpr (std::is_same_v<T, m::Points>) {
                ShapeText t{"Discrete", {}};
                for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
                    t.parameters.push_back(s.x[i]);
                    t.parameters.push_back(s.y[i]);
                }
                return t;
            } else if constexpr (std::is_same_v<T, m::Gaussian>) return ShapeText{"Gaussian", {s.mean, s.sd}};
            else if constexpr (std::is_same_v<T, m::GaussianProduct>)
                return ShapeText{"GaussianProduct", {s.mean_a, s.sd_a, s.mean_b, s.sd_b}};
            else if constexpr (std::is_same_v<T, m::Gauss2>) {
                // the piecewise form equals fuzzylite's product form only when the means are ordered
                if (!(s.mean_a <= s.mean_b)) return std::nullopt;
                return ShapeText{"GaussianProduct", {s.mean_a, s.sd_a, s.mean_b, s.sd_b}};
            } else if constexpr (std::is_same_v<T, m::Bell>) return ShapeText{"Bell", {s.center, s.width, s.slope}};
            else if constexpr (std::is_same_v<T, m::Cosine>) return ShapeText{"Cosine", {s.center, s.width}};
            else if constexpr (std::is_same_v<T, m::Sigmoid>) return ShapeText{"Sigmoid", {s.inflection, s.slope}};
            else if constexpr (std::is_same_v<T, m::SigmoidDifference>) {
                // |s1 − s2| equals max(0, s1 − s2) when s1 ≥ s2 everywhere: equal positive slopes, left ≤ right
                if (s.clamped && !(s.rising == s.falling && s.rising > 0 && s.left <= s.right)) return std::nullopt;
                return ShapeText{"SigmoidDifference", {s.left, s.rising, s.falling, s.right}};
            } else if constexpr (std::is_same_v<T, m::SigmoidProduct>)
                return ShapeText{"SigmoidProduct", {s.left, s.rising, s.falling, s.right}};
            else if constexpr (std::is_same_v<T, m::PiShape>)
                return ShapeText{"PiShape", {s.bottom_left, s.top_left, s.top_right, s.bottom_right}};
            else if constexpr (std::is_same_v<T, m::SShape>) return ShapeText{"SShape", {s.start, s.end}};
            else if constexpr (std::is_same_v<T, m::ZShape>) return ShapeText{"ZShape", {s.start, s.end}};
            else if constexpr (std::is_same_v<T, m::Spike>) return ShapeText{"Spike", {s.center, s.width}};
            else if constexpr (std::is_same_v<T, m::Binary>) return ShapeText{"Binary", {s.start, s.direction}};
            else if constexpr (std::is_same_v<T, m::Concave>) return ShapeText{"Concave", {s.inflection, s.end}};
            else if constexpr (std::is_same_v<T, m::Constant>) return ShapeText{"Constant", {s.value}};
            else if constexpr (std::is_same_v<T, m::Linear>) {
                ShapeText t{"Linear", std::vector<double>(engine.inputs.size(), 0.0)};
                for (std::size_t i = 0; i < s.inputs.size() && i < s.coefficients.size(); ++i) {
                    const auto it = std::find(engine.inputs.begin(), engine.inputs.end(), s.inputs[i]);
                    if (it == engine.inputs.end()) return std::nullopt;
                    t.parameters[static_cast<std::size_t>(it - engine.inputs.begin())] += s.coefficients[i];
                }
                t.parameters.push_back(s.constant);
                return t;
            } else {
                return std::nullopt; // Singleton, Singletons, Function: the writers decide
            }
        },
        shape);
}

ShapeResult shape_from_fuzzylite(std::string_view name, const std::vector<double>& p, const m::Engine& engine) {
    ShapeResult r;
    auto fixed = [&](std::size_t n, auto make) {
        if (p.size() != n && p.size() != n + 1) {
            r.error = fmt::format("'{}' takes {} parameters (and an optional height), not {}", name, n, p.size());
            return;
        }
        r.shape = make();
        if (p.size() == n + 1) r.height = p[n];
    };
    if (name == "Triangle") fixed(3, [&] { return m::Membership{m::Triangle{p[0], p[1], p[2]}}; });
    else if (name == "Trapezoid") fixed(4, [&] { return m::Membership{m::Trapezoid{p[0], p[1], p[2], p[3]}}; });
    else if (name == "Rectangle") fixed(2, [&] { return m::Membership{m::Rectangle{p[0], p[1]}}; });
    else if (name == "Ramp") fixed(2, [&] { return m::Membership{m::Ramp{p[0], p[1]}}; });
    else if (name == "Gaussian") fixed(2, [&] { return m::Membership{m::Gaussian{p[0], p[1]}}; });
    else if (name == "GaussianProduct")
        fixed(4, [&] { return m::Membership{m::GaussianProduct{p[0], p[1], p[2], p[3]}}; });
    else if (name == "Bell") fixed(3, [&] { return m::Membership{m::Bell{p[0], p[1], p[2]}}; });
    else if (name == "Cosine") fixed(2, [&] { return m::Membership{m::Cosine{p[0], p[1]}}; });
    else if (name == "Sigmoid") fixed(2, [&] { return m::Membership{m::Sigmoid{p[0], p[1]}}; });
    else if (name == "SigmoidDifference")
        fixed(4, [&] { return m::Membership{m::SigmoidDifference{p[0], p[1], p[2], p[3], false}}; });
    else if (name == "SigmoidProduct")
        fixed(4, [&] { return m::Membership{m::SigmoidProduct{p[0], p[1], p[2], p[3]}}; });
    else if (name == "PiShape") fixed(4, [&] { return m::Membership{m::PiShape{p[0], p[1], p[2], p[3]}}; });
    else if (name == "SShape") fixed(2, [&] { return m::Membership{m::SShape{p[0], p[1]}}; });
    else if (name == "ZShape") fixed(2, [&] { return m::Membership{m::ZShape{p[0], p[1]}}; });
    else if (name == "Spike") fixed(2, [&] { return m::Membership{m::Spike{p[0], p[1]}}; });
    else if (name == "Binary") fixed(2, [&] { return m::Membership{m::Binary{p[0], p[1]}}; });
    else if (name == "Concave") fixed(2, [&] { return m::Membership{m::Concave{p[0], p[1]}}; });
    else if (name == "Constant") {
        if (p.size() != 1) r.error = fmt::format("'Constant' takes 1 parameter, not {}", p.size());
        else r.shape = m::Constant{p[0]};
    } else if (name == "Discrete") {
        if (p.size() < 2) {
            r.error = "'Discrete' needs at least one (x, y) pair";
            return r;
        }
        m::Points pts;
        const std::size_t pairs = p.size() / 2;
        for (std::size_t i = 0; i < pairs; ++i) {
            pts.x.push_back(p[2 * i]);
            pts.y.push_back(p[2 * i + 1]);
        }
        if (p.size() % 2 == 1) r.height = p.back();
        r.shape = std::move(pts);
    } else if (name == "Linear") {
        const std::size_t n = engine.inputs.size();
        if (p.size() != n + 1 && p.size() != n) {
            r.error = fmt::format("'Linear' takes one coefficient per input ({}) and a constant, not {} values", n,
                                  p.size());
            return r;
        }
        m::Linear lin;
        for (std::size_t i = 0; i < n; ++i) {
            lin.coefficients.push_back(p[i]);
            lin.inputs.push_back(engine.inputs[i]);
        }
        lin.constant = p.size() == n + 1 ? p[n] : 0.0;
        r.shape = std::move(lin);
    } else {
        r.error = fmt::format("unknown term class '{}'", name);
    }
    return r;
}

namespace {

/// fuzzylite's class name of each operator.
constexpr std::array<std::pair<m::TNorm, std::string_view>, 7> fl_tnorms{{
    {m::TNorm::minimum, "Minimum"},
    {m::TNorm::product, "AlgebraicProduct"},
    {m::TNorm::bounded_difference, "BoundedDifference"},
    {m::TNorm::drastic_product, "DrasticProduct"},
    {m::TNorm::einstein_product, "EinsteinProduct"},
    {m::TNorm::hamacher_product, "HamacherProduct"},
    {m::TNorm::nilpotent_minimum, "NilpotentMinimum"},
}};
constexpr std::array<std::pair<m::SNorm, std::string_view>, 9> fl_snorms{{
    {m::SNorm::maximum, "Maximum"},
    {m::SNorm::algebraic_sum, "AlgebraicSum"},
    {m::SNorm::bounded_sum, "BoundedSum"},
    {m::SNorm::drastic_sum, "DrasticSum"},
    {m::SNorm::einstein_sum, "EinsteinSum"},
    {m::SNorm::hamacher_sum, "HamacherSum"},
    {m::SNorm::nilpotent_maximum, "NilpotentMaximum"},
    {m::SNorm::normalized_sum, "NormalizedSum"},
    {m::SNorm::unbounded_sum, "UnboundedSum"},
}};
constexpr std::array<std::pair<m::Defuzzifier, std::string_view>, 7> fl_defuzzifiers{{
    {m::Defuzzifier::centroid, "Centroid"},
    {m::Defuzzifier::bisector, "Bisector"},
    {m::Defuzzifier::mean_of_maximum, "MeanOfMaximum"},
    {m::Defuzzifier::smallest_of_maximum, "SmallestOfMaximum"},
    {m::Defuzzifier::largest_of_maximum, "LargestOfMaximum"},
    {m::Defuzzifier::weighted_average, "WeightedAverage"},
    {m::Defuzzifier::weighted_sum, "WeightedSum"},
}};

template <class Table, class Key>
std::string_view lookup(const Table& table, Key key) {
    for (const auto& [k, v] : table)
        if (k == key) return v;
    return {};
}

template <class Table>
auto reverse(const Table& table, std::string_view name) -> std::optional<typename Table::value_type::first_type> {
    for (const auto& [k, v] : table)
        if (v == name) return k;
    return std::nullopt;
}

} // namespace

std::string_view fuzzylite_tnorm(m::TNorm n) noexcept { return lookup(fl_tnorms, n); }
std::string_view fuzzylite_snorm(m::SNorm n) noexcept { return lookup(fl_snorms, n); }
std::string_view fuzzylite_defuzzifier(m::Defuzzifier d) noexcept { return lookup(fl_defuzzifiers, d); }
std::optional<m::TNorm> tnorm_from_fuzzylite(std::string_view name) noexcept { return reverse(fl_tnorms, name); }
std::optional<m::SNorm> snorm_from_fuzzylite(std::string_view name) noexcept { return reverse(fl_snorms, name); }
std::optional<m::Defuzzifier> defuzzifier_from_fuzzylite(std::string_view name) noexcept {
    return reverse(fl_defuzzifiers, name);
}
// the FCL keywords are the model's own (model::keyword)
std::string_view fcl_tnorm(m::TNorm n) noexcept { return m::keyword(n); }
std::string_view fcl_snorm(m::SNorm n) noexcept { return m::keyword(n); }
std::string_view fcl_defuzzifier(m::Defuzzifier d) noexcept { return m::keyword(d); }
std::string_view hedge_word(m::Hedge h) noexcept { return m::keyword(h); }

// ---------------------------------------------------------------------------------------------
// rule text

namespace {

using Kind = m::ConditionNode::Kind;

class ConditionWriter {
public:
    ConditionWriter(const m::Engine& engine, const m::Rule& rule, const RuleStyle& style)
        : engine_(engine), rule_(rule), style_(style) {}

    std::string node(std::uint32_t i) const {
        const auto& n = rule_.nodes[i];
        switch (n.kind) {
        case Kind::proposition: return proposition(n.variable, n.term, n.hedges);
        case Kind::degree: return engine_.variable(n.variable).name;
        case Kind::negation: return fmt::format("{} ({})", kw("NOT"), node(n.a));
        case Kind::conjunction:
        case Kind::disjunction: {
            const auto op = n.kind == Kind::conjunction ? kw("AND") : kw("OR");
            return fmt::format("{} {} {}", operand(n.a, n.kind, false), op, operand(n.b, n.kind, true));
        }
        }
        return {};
    }

    std::string proposition(m::VariableId v, m::TermId t, const std::vector<m::Hedge>& hedges) const {
        const auto& var = engine_.variable(v);
        std::string text = fmt::format("{} {}", var.name, kw("IS"));
        for (const auto h : hedges) {
            text += ' ';
            text += h == m::Hedge::negation && !style_.not_as_hedge ? kw("NOT") : std::string(hedge_word(h));
        }
        // `x is any` takes no term (fuzzylite drops a rule that names one after `any`)
        const bool any_last = !hedges.empty() && hedges.back() == m::Hedge::any;
        if (!any_last && t != m::TermId::none && index(t) < var.terms.size()) {
            text += ' ';
            text += var.terms[index(t)].name;
        }
        return text;
    }

    std::string kw(std::string_view upper) const {
        std::string s(upper);
        if (!style_.upper_keywords)
            for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return s;
    }

private:
    std::string operand(std::uint32_t child, Kind parent, bool right) const {
        const auto k = rule_.nodes[child].kind;
        const bool binary = k == Kind::conjunction || k == Kind::disjunction;
        const bool wrap = binary && (k != parent || right);
        return wrap ? fmt::format("({})", node(child)) : node(child);
    }

    const m::Engine& engine_;
    const m::Rule& rule_;
    const RuleStyle& style_;
};

} // namespace

std::string condition_text(const m::Engine& engine, const m::Rule& rule, const RuleStyle& style) {
    if (rule.nodes.empty()) return {};
    ConditionWriter w{engine, rule, style};
    return w.node(static_cast<std::uint32_t>(rule.nodes.size() - 1));
}

std::string rule_text(const m::Engine& engine, const m::Rule& rule, const RuleStyle& style) {
    ConditionWriter w{engine, rule, style};
    std::string text = fmt::format("{} {} {} ", w.kw("IF"), condition_text(engine, rule, style), w.kw("THEN"));
    for (std::size_t i = 0; i < rule.consequents.size(); ++i) {
        const auto& c = rule.consequents[i];
        if (i > 0) text += style.consequent_and ? fmt::format(" {} ", w.kw("AND")) : std::string(", ");
        text += w.proposition(c.variable, c.term, c.hedges);
        if (style.per_consequent_with) {
            if (c.weight_variable != m::VariableId::none)
                text += fmt::format(" {} {}", w.kw("WITH"), engine.variable(c.weight_variable).name);
            else if (c.weight != 1.0)
                text += fmt::format(" {} {}", w.kw("WITH"), number(c.weight));
        }
    }
    if (rule.weight_variable != m::VariableId::none)
        text += fmt::format(" {} {}", w.kw("WITH"), engine.variable(rule.weight_variable).name);
    else if (rule.weight != 1.0)
        text += fmt::format(" {} {}", w.kw("WITH"), number(rule.weight));
    return text;
}

// ---------------------------------------------------------------------------------------------
// fuzzylite rule text parser

namespace {

struct Token {
    std::string_view text;
    std::size_t begin = 0; ///< offset within the rule text
};

std::vector<Token> tokenize(std::string_view text) {
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (c == '(' || c == ')') {
            tokens.push_back({text.substr(i, 1), i});
            ++i;
        } else {
            const std::size_t start = i;
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '(' &&
                   text[i] != ')')
                ++i;
            tokens.push_back({text.substr(start, i - start), start});
        }
    }
    return tokens;
}

std::optional<m::Hedge> hedge_from_word(std::string_view w) {
    if (is_case_insensitive_equal(w, "not")) return m::Hedge::negation;
    if (is_case_insensitive_equal(w, "very")) return m::Hedge::very;
    if (is_case_insensitive_equal(w, "somewhat")) return m::Hedge::somewhat;
    if (is_case_insensitive_equal(w, "extremely")) return m::Hedge::extremely;
    if (is_case_insensitive_equal(w, "seldom")) return m::Hedge::seldom;
    if (is_case_insensitive_equal(w, "any")) return m::Hedge::any;
    return std::nullopt;
}

class RuleParser {
public:
    RuleParser(std::string_view text, std::uint32_t offset, const m::Engine& engine, FileId file, DiagnosticSink& sink)
        : text_(text), offset_(offset), tokens_(tokenize(text)), engine_(engine), file_(file), sink_(sink) {}

    std::optional<m::Rule> parse() {
        rule_.span = {file_, offset_, static_cast<std::uint32_t>(offset_ + text_.size())};
        if (!expect("if")) return std::nullopt;
        const auto root = disjunction(0);
        if (!root) return std::nullopt;
        if (!expect("then")) return std::nullopt;
        while (true) {
            if (!consequent()) return std::nullopt;
            if (accept("and")) continue;
            break;
        }
        if (accept("with")) {
            if (at_end()) return fail("expected a weight after 'with'");
            const auto w = parse_number(peek().text);
            if (!w) return fail(fmt::format("expected a number after 'with', found '{}'", peek().text));
            rule_.weight = *w;
            ++pos_;
        }
        if (!at_end()) return fail(fmt::format("unexpected '{}' after the rule", peek().text));
        return std::move(rule_);
    }

private:
    bool at_end() const { return pos_ >= tokens_.size(); }
    const Token& peek() const { return tokens_[pos_]; }
    bool is(std::string_view word) const { return !at_end() && is_case_insensitive_equal(peek().text, word); }
    bool accept(std::string_view word) {
        if (!is(word)) return false;
        ++pos_;
        return true;
    }
    bool expect(std::string_view word) {
        if (accept(word)) return true;
        fail(at_end() ? fmt::format("expected '{}' at the end of the rule", word)
                      : fmt::format("expected '{}', found '{}'", word, peek().text));
        return false;
    }
    std::nullopt_t fail(std::string message) {
        const std::size_t b = at_end() ? text_.size() : peek().begin;
        const std::size_t e = at_end() ? text_.size() : peek().begin + peek().text.size();
        report(sink_, DiagId::syntax_error, file_, offset_ + b, offset_ + e, std::move(message));
        return std::nullopt;
    }
    SourceSpan span_of(std::size_t first_token, std::size_t last_token) const {
        const auto& a = tokens_[first_token];
        const auto& b = tokens_[last_token];
        return {file_, static_cast<std::uint32_t>(offset_ + a.begin),
                static_cast<std::uint32_t>(offset_ + b.begin + b.text.size())};
    }
    std::uint32_t push(m::ConditionNode node) {
        rule_.nodes.push_back(std::move(node));
        return static_cast<std::uint32_t>(rule_.nodes.size() - 1);
    }

    std::optional<std::uint32_t> disjunction(int depth) {
        auto left = conjunction(depth);
        if (!left) return std::nullopt;
        while (accept("or")) {
            auto right = conjunction(depth);
            if (!right) return std::nullopt;
            m::ConditionNode n;
            n.kind = Kind::disjunction;
            n.a = *left;
            n.b = *right;
            n.span = rule_.nodes[*left].span.merge(rule_.nodes[*right].span);
            left = push(std::move(n));
        }
        return left;
    }
    std::optional<std::uint32_t> conjunction(int depth) {
        auto left = primary(depth);
        if (!left) return std::nullopt;
        while (accept("and")) {
            auto right = primary(depth);
            if (!right) return std::nullopt;
            m::ConditionNode n;
            n.kind = Kind::conjunction;
            n.a = *left;
            n.b = *right;
            n.span = rule_.nodes[*left].span.merge(rule_.nodes[*right].span);
            left = push(std::move(n));
        }
        return left;
    }
    std::optional<std::uint32_t> primary(int depth) {
        if (depth > 64) return fail("the condition is nested too deeply");
        if (accept("(")) {
            auto inner = disjunction(depth + 1);
            if (!inner) return std::nullopt;
            if (!expect(")")) return std::nullopt;
            return inner;
        }
        m::ConditionNode n;
        n.kind = Kind::proposition;
        if (!proposition(n.variable, n.term, n.hedges, n.span, false)) return std::nullopt;
        return push(std::move(n));
    }

    bool proposition(m::VariableId& variable, m::TermId& term, std::vector<m::Hedge>& hedges, SourceSpan& span,
                     bool output) {
        if (at_end()) return fail("expected a variable name"), false;
        const std::size_t first = pos_;
        const auto id = engine_.find_variable(peek().text);
        if (!id) {
            std::vector<std::string> names;
            for (const auto& v : engine_.variables) names.push_back(v.name);
            std::string msg = fmt::format("unknown variable '{}'", peek().text);
            if (auto close = closest_match(peek().text, names)) msg += fmt::format("; did you mean '{}'?", *close);
            const auto& t = peek();
            report(sink_, DiagId::unknown_variable, file_, offset_ + t.begin, offset_ + t.begin + t.text.size(), msg);
            return false;
        }
        if (output && engine_.variable(*id).kind != m::VariableKind::output) {
            const auto& t = peek();
            report(sink_, DiagId::not_an_output, file_, offset_ + t.begin, offset_ + t.begin + t.text.size(),
                   fmt::format("'{}' is not an output variable", t.text));
            return false;
        }
        variable = *id;
        ++pos_;
        if (!expect("is")) return false;
        const auto& var = engine_.variable(*id);
        while (!at_end()) {
            const auto h = hedge_from_word(peek().text);
            if (!h) break;
            // a word that names a term of the variable is the term, even when it spells a hedge
            const bool names_term = std::any_of(var.terms.begin(), var.terms.end(),
                                                [&](const m::Term& t) { return t.name == peek().text; });
            const bool last = pos_ + 1 >= tokens_.size() || is_delimiter(tokens_[pos_ + 1].text);
            if (names_term && last) break;
            hedges.push_back(*h);
            ++pos_;
        }
        if (at_end() || is_delimiter(peek().text)) {
            if (!hedges.empty() && hedges.back() == m::Hedge::any && !var.terms.empty()) {
                term = m::TermId{0}; // `x is any`: the term does not matter
                span = span_of(first, pos_ - 1);
                return true;
            }
            return fail(fmt::format("expected a term of '{}'", var.name)), false;
        }
        const auto& t = peek();
        const auto it = std::find_if(var.terms.begin(), var.terms.end(),
                                     [&](const m::Term& term_) { return term_.name == t.text; });
        if (it == var.terms.end()) {
            std::vector<std::string> names;
            for (const auto& term_ : var.terms) names.push_back(term_.name);
            std::string msg = fmt::format("unknown term '{}' for variable '{}'", t.text, var.name);
            if (auto close = closest_match(t.text, names)) msg += fmt::format("; did you mean '{}'?", *close);
            report(sink_, DiagId::unknown_term, file_, offset_ + t.begin, offset_ + t.begin + t.text.size(), msg);
            return false;
        }
        term = static_cast<m::TermId>(it - var.terms.begin());
        span = span_of(first, pos_);
        ++pos_;
        return true;
    }

    static bool is_delimiter(std::string_view w) {
        return w == "(" || w == ")" || is_case_insensitive_equal(w, "and") || is_case_insensitive_equal(w, "or") ||
               is_case_insensitive_equal(w, "then") || is_case_insensitive_equal(w, "with");
    }

    bool consequent() {
        m::Consequent c;
        if (!proposition(c.variable, c.term, c.hedges, c.span, true)) return false;
        rule_.consequents.push_back(std::move(c));
        return true;
    }

    std::string_view text_;
    std::uint32_t offset_;
    std::vector<Token> tokens_;
    std::size_t pos_ = 0;
    const m::Engine& engine_;
    FileId file_;
    DiagnosticSink& sink_;
    m::Rule rule_;
};

} // namespace

std::optional<m::Rule> parse_rule_text(std::string_view text, std::uint32_t offset, const m::Engine& engine,
                                       FileId file, DiagnosticSink& sink) {
    RuleParser p{text, offset, engine, file, sink};
    return p.parse();
}

// ---------------------------------------------------------------------------------------------
// expressions

namespace {

using Op = m::Expression::Op;

class ExpressionParser {
public:
    ExpressionParser(std::string_view text, const m::Engine& engine, std::string& error)
        : text_(text), engine_(engine), error_(error) {}

    bool run(std::vector<m::Expression::Node>& tape) {
        if (!sum(0)) return false;
        skip();
        if (pos_ != text_.size()) return fail(fmt::format("unexpected '{}'", text_.substr(pos_, 1)));
        tape = std::move(tape_);
        return true;
    }

private:
    void skip() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    bool accept(char c) {
        skip();
        if (pos_ < text_.size() && text_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }
    bool fail(std::string message) {
        if (error_.empty()) error_ = std::move(message);
        return false;
    }
    void emit(Op op, double value = 0.0, m::VariableId v = m::VariableId::none) { tape_.push_back({op, value, v}); }

    bool sum(int depth) {
        if (!product(depth)) return false;
        while (true) {
            if (accept('+')) {
                if (!product(depth)) return false;
                emit(Op::add);
            } else if (accept('-')) {
                if (!product(depth)) return false;
                emit(Op::subtract);
            } else {
                return true;
            }
        }
    }
    bool product(int depth) {
        if (!unary(depth)) return false;
        while (true) {
            Op op;
            if (accept('*')) op = Op::multiply;
            else if (accept('/')) op = Op::divide;
            else if (accept('%')) op = Op::modulo;
            else return true;
            if (!unary(depth)) return false;
            emit(op);
        }
    }
    bool unary(int depth) {
        if (accept('-')) {
            if (!unary(depth)) return false;
            emit(Op::negate);
            return true;
        }
        if (accept('+')) return unary(depth);
        return power(depth);
    }
    bool power(int depth) {
        if (!atom(depth)) return false;
        if (accept('^')) {
            if (!unary(depth)) return false; // right-associative
            emit(Op::power);
        }
        return true;
    }
    bool atom(int depth) {
        if (depth > 64) return fail("the expression is nested too deeply");
        skip();
        if (pos_ >= text_.size()) return fail("unexpected end of the expression");
        if (accept('(')) {
            if (!sum(depth + 1)) return false;
            if (!accept(')')) return fail("expected ')'");
            return true;
        }
        const char c = text_[pos_];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            const std::size_t start = pos_;
            while (pos_ < text_.size() &&
                   (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.' ||
                    ((text_[pos_] == 'e' || text_[pos_] == 'E') && pos_ + 1 < text_.size()) ||
                    ((text_[pos_] == '+' || text_[pos_] == '-') && (text_[pos_ - 1] == 'e' || text_[pos_ - 1] == 'E'))))
                ++pos_;
            const auto v = parse_number(text_.substr(start, pos_ - start));
            if (!v) return fail(fmt::format("invalid number '{}'", text_.substr(start, pos_ - start)));
            emit(Op::number, *v);
            return true;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            const std::size_t start = pos_;
            while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_' ||
                                           text_[pos_] == '.'))
                ++pos_;
            const std::string_view name = text_.substr(start, pos_ - start);
            if (accept('(')) return call(name, depth);
            if (const auto id = engine_.find_variable(name)) {
                emit(Op::variable, 0.0, *id);
                return true;
            }
            if (name == "x") {
                emit(Op::argument);
                return true;
            }
            if (name == "pi") {
                emit(Op::number, 3.14159265358979323846);
                return true;
            }
            if (name == "e") {
                emit(Op::number, 2.71828182845904523536);
                return true;
            }
            if (const auto v = parse_number(name)) {
                emit(Op::number, *v);
                return true;
            }
            return fail(fmt::format("unknown variable '{}' in the expression", name));
        }
        return fail(fmt::format("unexpected '{}'", text_.substr(pos_, 1)));
    }
    bool call(std::string_view name, int depth) {
        struct Fn {
            std::string_view name;
            Op op;
            int arity;
        };
        static constexpr std::array<Fn, 31> fns{{
            {"exp", Op::exp, 1},     {"ln", Op::ln, 1},       {"log", Op::ln, 1},       {"log10", Op::log10, 1},
            {"sin", Op::sin, 1},     {"cos", Op::cos, 1},     {"tan", Op::tan, 1},      {"asin", Op::asin, 1},
            {"acos", Op::acos, 1},   {"atan", Op::atan, 1},   {"sinh", Op::sinh, 1},    {"cosh", Op::cosh, 1},
            {"tanh", Op::tanh, 1},   {"sqrt", Op::sqrt, 1},   {"abs", Op::abs, 1},      {"fabs", Op::abs, 1},
            {"floor", Op::floor, 1}, {"ceil", Op::ceil, 1},   {"round", Op::round, 1},  {"pow", Op::pow, 2},
            {"atan2", Op::atan2, 2}, {"fmod", Op::fmod, 2},   {"min", Op::min, 2},      {"max", Op::max, 2},
            {"EXP", Op::exp, 1},     {"LN", Op::ln, 1},       {"LOG", Op::ln, 1},       {"SIN", Op::sin, 1},
            {"COS", Op::cos, 1},     {"TAN", Op::tan, 1},     {"ABS", Op::abs, 1},
        }};
        const auto it = std::find_if(fns.begin(), fns.end(), [&](const Fn& f) { return f.name == name; });
        if (it == fns.end()) return fail(fmt::format("unknown function '{}'", name));
        for (int i = 0; i < it->arity; ++i) {
            if (i > 0 && !accept(',')) return fail(fmt::format("'{}' takes {} arguments", name, it->arity));
            if (!sum(depth + 1)) return false;
        }
        if (!accept(')')) return fail(fmt::format("expected ')' after the arguments of '{}'", name));
        emit(it->op);
        return true;
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    const m::Engine& engine_;
    std::string& error_;
    std::vector<m::Expression::Node> tape_;
};

} // namespace

std::optional<m::Expression> parse_expression(std::string_view text, const m::Engine& engine, std::string& error) {
    m::Expression e;
    e.text = std::string(text);
    ExpressionParser p{text, engine, error};
    if (!p.run(e.tape)) return std::nullopt;
    return e;
}

namespace {

bool push_node(const model::RuleBlock& b, const model::Rule& in, std::uint32_t i, bool negated,
               std::vector<model::ConditionNode>& out, std::string& why) {
    using Kind = model::ConditionNode::Kind;
    const auto& n = in.nodes[i];
    switch (n.kind) {
    case Kind::proposition: {
        auto copy = n;
        if (negated) {
            if (!copy.hedges.empty() && copy.hedges.front() == model::Hedge::negation) copy.hedges.erase(copy.hedges.begin());
            else copy.hedges.insert(copy.hedges.begin(), model::Hedge::negation);
        }
        out.push_back(std::move(copy));
        return true;
    }
    case Kind::degree: why = "a bare variable as a degree"; return false;
    case Kind::negation: return push_node(b, in, n.a, !negated, out, why);
    case Kind::conjunction:
    case Kind::disjunction: {
        auto kind = n.kind;
        if (negated) {
            const bool dual = kind == Kind::conjunction ? model::dual(b.conjunction) == b.disjunction
                                                        : model::dual(b.disjunction) == b.conjunction;
            if (!dual) {
                why = "NOT around AND/OR without a De Morgan pair of operators";
                return false;
            }
            kind = kind == Kind::conjunction ? Kind::disjunction : Kind::conjunction;
        }
        if (!push_node(b, in, n.a, negated, out, why)) return false;
        const auto a = static_cast<std::uint32_t>(out.size() - 1);
        if (!push_node(b, in, n.b, negated, out, why)) return false;
        auto copy = n;
        copy.kind = kind;
        copy.a = a;
        copy.b = static_cast<std::uint32_t>(out.size() - 1);
        out.push_back(std::move(copy));
        return true;
    }
    }
    return false;
}

} // namespace

bool push_negations(const model::RuleBlock& block, model::Rule& rule, std::string& why) {
    if (rule.nodes.empty()) return true;
    std::vector<model::ConditionNode> nodes;
    nodes.reserve(rule.nodes.size());
    if (!push_node(block, rule, static_cast<std::uint32_t>(rule.nodes.size() - 1), false, nodes, why)) return false;
    rule.nodes = std::move(nodes);
    return true;
}

} // namespace fuzzy::io::detail
