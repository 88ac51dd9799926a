// SPDX-License-Identifier: MIT
#include <fuzzy/io/fis.hpp>

#include "io/io_util.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <type_traits>

namespace fuzzy::io {

namespace m = fuzzy::model;
using detail::number;
using Kind = m::ConditionNode::Kind;

namespace {

struct NormName {
    std::string_view name;
    int norm; ///< a TNorm or SNorm value
};
constexpr std::array<NormName, 8> fis_tnorms{{
    {"min", static_cast<int>(m::TNorm::minimum)},
    {"prod", static_cast<int>(m::TNorm::product)},
    {"algebraic_product", static_cast<int>(m::TNorm::product)},
    {"bounded_difference", static_cast<int>(m::TNorm::bounded_difference)},
    {"einstein_product", static_cast<int>(m::TNorm::einstein_product)},
    {"hamacher_product", static_cast<int>(m::TNorm::hamacher_product)},
    {"drastic_product", static_cast<int>(m::TNorm::drastic_product)},
    {"nilpotent_minimum", static_cast<int>(m::TNorm::nilpotent_minimum)},
}};
constexpr std::array<NormName, 11> fis_snorms{{
    {"max", static_cast<int>(m::SNorm::maximum)},
    {"probor", static_cast<int>(m::SNorm::algebraic_sum)},
    {"algebraic_sum", static_cast<int>(m::SNorm::algebraic_sum)},
    {"bounded_sum", static_cast<int>(m::SNorm::bounded_sum)},
    {"einstein_sum", static_cast<int>(m::SNorm::einstein_sum)},
    {"hamacher_sum", static_cast<int>(m::SNorm::hamacher_sum)},
    {"drastic_sum", static_cast<int>(m::SNorm::drastic_sum)},
    {"sum", static_cast<int>(m::SNorm::unbounded_sum)},
    {"nilpotent_maximum", static_cast<int>(m::SNorm::nilpotent_maximum)},
    {"normalized_sum", static_cast<int>(m::SNorm::normalized_sum)},
    {"bounded_sum", static_cast<int>(m::SNorm::bounded_sum)},
}};
constexpr std::array<std::pair<std::string_view, m::Defuzzifier>, 7> fis_defuzzifiers{{
    {"centroid", m::Defuzzifier::centroid},
    {"bisector", m::Defuzzifier::bisector},
    {"mom", m::Defuzzifier::mean_of_maximum},
    {"som", m::Defuzzifier::smallest_of_maximum},
    {"lom", m::Defuzzifier::largest_of_maximum},
    {"wtaver", m::Defuzzifier::weighted_average},
    {"wtsum", m::Defuzzifier::weighted_sum},
}};

template <std::size_t N>
std::string_view norm_name(const std::array<NormName, N>& table, int norm) {
    for (const auto& n : table)
        if (n.norm == norm) return n.name;
    return {};
}
template <std::size_t N>
std::optional<int> norm_of(const std::array<NormName, N>& table, std::string_view name) {
    for (const auto& n : table)
        if (detail::is_case_insensitive_equal(n.name, name)) return n.norm;
    return std::nullopt;
}

/// Octave's hedge codes (fractional part of a rule index): .05 somewhat, .2 very, .4 very very.
std::optional<double> hedge_code(const std::vector<m::Hedge>& hedges, bool& negated) {
    std::vector<m::Hedge> h = hedges;
    negated = false;
    if (!h.empty() && h.front() == m::Hedge::negation) {
        negated = true;
        h.erase(h.begin());
    }
    if (h.empty()) return 0.0;
    if (h.size() == 1 && h[0] == m::Hedge::somewhat) return 0.05;
    if (h.size() == 1 && h[0] == m::Hedge::very) return 0.2;
    if (h.size() == 2 && h[0] == m::Hedge::very && h[1] == m::Hedge::very) return 0.4;
    return std::nullopt;
}

std::pair<double, double> estimate_range(const m::Variable& v, const m::Engine& e) {
    double lo = v.range_low, hi = v.range_high;
    if (std::isfinite(lo) && std::isfinite(hi)) return {lo, hi};
    double plo = std::numeric_limits<double>::infinity(), phi = -plo;
    for (const auto& t : v.terms)
        if (const auto s = detail::fuzzylite_shape(t.shape, e))
            for (double p : s->parameters)
                if (std::isfinite(p)) {
                    plo = std::min(plo, p);
                    phi = std::max(phi, p);
                }
    if (!(plo <= phi)) plo = 0, phi = 1;
    return {std::isfinite(lo) ? lo : plo, std::isfinite(hi) ? hi : phi};
}

// ------------------------------------------------------------------- writer

class FisWriter {
public:
    FisWriter(const m::Engine& e, DiagnosticSink& sink) : e_(e), sink_(sink) {}

    std::string run() {
        system();
        for (std::size_t i = 0; i < e_.inputs.size(); ++i) variable("Input", i, e_.variable(e_.inputs[i]));
        for (std::size_t i = 0; i < e_.outputs.size(); ++i) variable("Output", i, e_.variable(e_.outputs[i]));
        out_ += "[Rules]\n";
        out_ += rules_;
        return std::move(out_);
    }

private:
    void fail(const SourceSpan& span, std::string message) {
        detail::report_at(sink_, DiagId::not_expressible, span, std::move(message));
    }
    void line(std::string_view s) {
        out_ += s;
        out_ += '\n';
    }
    static std::string quote(std::string_view s) {
        std::string q = "'";
        for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
        return q + "'";
    }

    void system() {
        const m::RuleBlock defaults;
        const m::RuleBlock& b = e_.blocks.empty() ? defaults : e_.blocks.front();
        for (const auto& other : e_.blocks)
            if (other.conjunction != b.conjunction || other.disjunction != b.disjunction ||
                other.activation != b.activation || other.accumulation != b.accumulation)
                fail(other.span, "a FIS has one set of operators; the rule blocks differ");
        for (const auto& other : e_.blocks)
            if (!other.enabled) fail(other.span, "a FIS cannot disable rules");
        // one defuzzifier and one aggregation for the system
        std::optional<m::Defuzzifier> defuzz;
        std::optional<m::SNorm> accu;
        for (const auto id : e_.outputs) {
            const auto& v = e_.variable(id);
            if (defuzz && *defuzz != v.defuzzifier) fail(v.span, "a FIS has one defuzzification method for every output");
            defuzz = v.defuzzifier;
            if (v.accumulation && m::is_integral(v.defuzzifier)) {
                if (accu && *accu != *v.accumulation) fail(v.span, "a FIS has one aggregation method for every output");
                accu = v.accumulation;
            }
            if (v.lock_range || v.no_change || !std::isnan(v.default_value))
                detail::report_at(sink_, DiagId::lossy_conversion, v.span,
                                  fmt::format("a FIS has no default, lock or no-change setting ('{}')", v.name));
        }
        if (!accu) accu = b.accumulation;
        sugeno_ = defuzz && !m::is_integral(*defuzz);
        const auto d = defuzz.value_or(m::Defuzzifier::centroid);
        std::string_view dname;
        for (const auto& [n, v] : fis_defuzzifiers)
            if (v == d) dname = n;
        rules_text();
        line("[System]");
        line(fmt::format("Name={}", quote(e_.name)));
        line(fmt::format("Type={}", quote(sugeno_ ? "sugeno" : "mamdani")));
        line("Version=2.0");
        line(fmt::format("NumInputs={}", e_.inputs.size()));
        line(fmt::format("NumOutputs={}", e_.outputs.size()));
        line(fmt::format("NumRules={}", rule_count_));
        line(fmt::format("AndMethod={}", quote(norm_name(fis_tnorms, static_cast<int>(b.conjunction)))));
        line(fmt::format("OrMethod={}", quote(norm_name(fis_snorms, static_cast<int>(b.disjunction)))));
        line(fmt::format("ImpMethod={}", quote(norm_name(fis_tnorms, static_cast<int>(b.activation)))));
        line(fmt::format("AggMethod={}", quote(norm_name(fis_snorms, static_cast<int>(*accu)))));
        line(fmt::format("DefuzzMethod={}", quote(dname)));
        line("");
        if (e_.nsum_mode == m::NormalizedSumMode::global && *accu == m::SNorm::normalized_sum)
            fail(e_.span, "a FIS cannot express the IEC global NSUM");
    }

    void variable(std::string_view section, std::size_t i, const m::Variable& v) {
        line(fmt::format("[{}{}]", section, i + 1));
        line(fmt::format("Name={}", quote(v.name)));
        auto [lo, hi] = estimate_range(v, e_);
        if (!std::isfinite(v.range_low) || !std::isfinite(v.range_high))
            detail::report_at(sink_, DiagId::lossy_conversion, v.span,
                              fmt::format("a FIS needs a finite range; '{}' gets [{} {}] from its terms", v.name,
                                          number(lo), number(hi)));
        line(fmt::format("Range=[{} {}]", number(lo), number(hi)));
        line(fmt::format("NumMFs={}", v.terms.size()));
        if (!v.enabled) fail(v.span, fmt::format("a FIS cannot disable '{}'", v.name));
        for (std::size_t k = 0; k < v.terms.size(); ++k) {
            const auto& t = v.terms[k];
            auto mf = membership(v, t);
            if (!mf) mf = "'trimf',[0 0 0]";
            line(fmt::format("MF{}={}:{}", k + 1, quote(t.name), *mf));
        }
        line("");
    }

    static std::string vec(std::initializer_list<double> values) {
        std::string s = "[";
        bool first = true;
        for (double d : values) {
            if (!first) s += ' ';
            first = false;
            s += number(d);
        }
        return s + "]";
    }

    std::optional<std::string> membership(const m::Variable& v, const m::Term& t) {
        auto bad = [&](std::string_view why) -> std::optional<std::string> {
            fail(t.span, fmt::format("a FIS cannot express term '{}' of '{}': {}", t.name, v.name, why));
            return std::nullopt;
        };
        if (t.height != 1.0) return bad("MATLAB terms have no height");
        if (!t.bindings.empty()) return bad("parameters bound to variables");
        const bool output = v.kind == m::VariableKind::output;
        if (output && sugeno_ && !m::is_crisp_value(t.shape)) return bad("a Sugeno output needs constant or linear terms");
        if (output && !sugeno_ && m::is_crisp_value(t.shape) && !std::holds_alternative<m::Singleton>(t.shape))
            return bad("a Mamdani output needs membership functions");
        return std::visit(
            [&](const auto& s) -> std::optional<std::string> {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, m::Triangle>) return "'trimf'," + vec({s.a, s.b, s.c});
                else if constexpr (std::is_same_v<T, m::Trapezoid>) return "'trapmf'," + vec({s.a, s.b, s.c, s.d});
                else if constexpr (std::is_same_v<T, m::Gaussian>) return "'gaussmf'," + vec({s.sd, s.mean});
                else if constexpr (std::is_same_v<T, m::Gauss2>) return "'gauss2mf'," + vec({s.sd_a, s.mean_a, s.sd_b, s.mean_b});
                else if constexpr (std::is_same_v<T, m::GaussianProduct>) {
                    if (!(s.mean_a <= s.mean_b)) return bad("gauss2mf is piecewise; the means are not ordered");
                    return "'gauss2mf'," + vec({s.sd_a, s.mean_a, s.sd_b, s.mean_b});
                } else if constexpr (std::is_same_v<T, m::Bell>) return "'gbellmf'," + vec({s.width, s.slope, s.center});
                else if constexpr (std::is_same_v<T, m::Sigmoid>) return "'sigmf'," + vec({s.slope, s.inflection});
                else if constexpr (std::is_same_v<T, m::SigmoidDifference>) {
                    const bool safe = s.rising == s.falling && s.rising > 0 && s.left <= s.right;
                    if (!s.clamped && !safe) return bad("dsigmf is clamped at 0, this difference is absolute");
                    return "'dsigmf'," + vec({s.rising, s.left, s.falling, s.right});
                } else if constexpr (std::is_same_v<T, m::SigmoidProduct>)
                    return "'psigmf'," + vec({s.rising, s.left, s.falling, s.right});
                else if constexpr (std::is_same_v<T, m::PiShape>)
                    return "'pimf'," + vec({s.bottom_left, s.top_left, s.top_right, s.bottom_right});
                else if constexpr (std::is_same_v<T, m::SShape>) return "'smf'," + vec({s.start, s.end});
                else if constexpr (std::is_same_v<T, m::ZShape>) return "'zmf'," + vec({s.start, s.end});
                else if constexpr (std::is_same_v<T, m::Constant>) return "'constant'," + vec({s.value});
                else if constexpr (std::is_same_v<T, m::Singleton>) {
                    if (!(output && sugeno_)) return bad("MATLAB has no singleton membership function");
                    return "'constant'," + vec({s.x});
                } else if constexpr (std::is_same_v<T, m::Linear>) {
                    const auto p = detail::fuzzylite_shape(t.shape, e_);
                    if (!p) return bad("a linear term over a variable that is not an input");
                    std::vector<std::string> parts;
                    for (double d : p->parameters) parts.push_back(number(d));
                    return fmt::format("'linear',[{}]", fmt::join(parts, " "));
                } else {
                    return bad(fmt::format("MATLAB has no {} membership function", detail::shape_kind(t.shape)));
                }
            },
            t.shape);
    }

    /// Collects the propositions of a flat AND-only or OR-only antecedent.
    bool flatten(const m::Rule& r, std::uint32_t i, Kind& op, std::vector<const m::ConditionNode*>& props,
                 std::vector<bool>& negs, bool neg, std::string& why) const {
        const auto& n = r.nodes[i];
        switch (n.kind) {
        case Kind::proposition:
            props.push_back(&n);
            negs.push_back(neg);
            return true;
        case Kind::negation:
            if (r.nodes[n.a].kind != Kind::proposition) return why = "NOT around a group", false;
            return flatten(r, n.a, op, props, negs, !neg, why);
        case Kind::degree: return why = "a bare variable as a degree", false;
        default:
            if (op != Kind::proposition && op != n.kind) return why = "AND mixed with OR", false;
            op = n.kind;
            return flatten(r, n.a, op, props, negs, neg, why) && flatten(r, n.b, op, props, negs, neg, why);
        }
    }

    static std::string index_text(std::uint32_t term, double code, bool negated) {
        const double v = (term + 1) + code;
        if (code == 0.0) return fmt::format("{}{}", negated ? "-" : "", term + 1);
        return fmt::format("{}{:.2f}", negated ? "-" : "", v);
    }

    void rules_text() {
        for (const auto& b : e_.blocks) {
            for (std::size_t ri = 0; ri < b.rules.size(); ++ri) {
                const auto& r = b.rules[ri];
                std::string why;
                Kind op = Kind::proposition;
                std::vector<const m::ConditionNode*> props;
                std::vector<bool> negs;
                std::vector<std::string> in(e_.inputs.size(), "0"), out(e_.outputs.size(), "0");
                bool ok = r.nodes.empty() ? (why = "a rule without condition", false)
                                          : flatten(r, static_cast<std::uint32_t>(r.nodes.size() - 1), op, props, negs,
                                                    false, why);
                for (std::size_t k = 0; ok && k < props.size(); ++k) {
                    const auto& p = *props[k];
                    const auto it = std::find(e_.inputs.begin(), e_.inputs.end(), p.variable);
                    if (it == e_.inputs.end()) {
                        ok = false;
                        why = fmt::format("'{}' is not an input", e_.variable(p.variable).name);
                        break;
                    }
                    const auto slot = static_cast<std::size_t>(it - e_.inputs.begin());
                    if (in[slot] != "0") {
                        ok = false;
                        why = fmt::format("'{}' appears twice", e_.variable(p.variable).name);
                        break;
                    }
                    std::vector<m::Hedge> hedges = p.hedges;
                    if (negs[k]) hedges.insert(hedges.begin(), m::Hedge::negation);
                    bool negated = false;
                    const auto code = hedge_code(hedges, negated);
                    if (!code) {
                        ok = false;
                        why = "a hedge other than somewhat, very or very very";
                        break;
                    }
                    in[slot] = index_text(index(p.term), *code, negated);
                }
                double weight = r.weight;
                if (r.weight_variable != m::VariableId::none) ok = false, why = "a variable as the rule weight";
                for (std::size_t k = 0; ok && k < r.consequents.size(); ++k) {
                    const auto& c = r.consequents[k];
                    if (c.weight != r.consequents.front().weight || c.weight_variable != m::VariableId::none) {
                        ok = false;
                        why = "different weights per conclusion";
                        break;
                    }
                    const auto it = std::find(e_.outputs.begin(), e_.outputs.end(), c.variable);
                    const auto slot = static_cast<std::size_t>(it - e_.outputs.begin());
                    if (it == e_.outputs.end() || out[slot] != "0") {
                        ok = false;
                        why = "two conclusions for one output";
                        break;
                    }
                    bool negated = false;
                    const auto code = hedge_code(c.hedges, negated);
                    if (!code) {
                        ok = false;
                        why = "a hedge other than somewhat, very or very very";
                        break;
                    }
                    out[slot] = index_text(index(c.term), *code, negated);
                }
                if (ok && !r.consequents.empty()) weight *= r.consequents.front().weight;
                if (!ok) {
                    fail(r.span, fmt::format("a FIS cannot express rule {}: {}", ri + 1, why));
                    continue;
                }
                rules_ += fmt::format("{}, {} ({}) : {}\n", fmt::join(in, " "), fmt::join(out, " "), number(weight),
                                      op == Kind::disjunction ? 2 : 1);
                ++rule_count_;
            }
        }
    }

    const m::Engine& e_;
    DiagnosticSink& sink_;
    std::string out_;
    std::string rules_;
    std::size_t rule_count_ = 0;
    bool sugeno_ = false;
};

// ------------------------------------------------------------------- reader

class FisReader {
public:
    FisReader(const SourceFile& file, DiagnosticSink& sink) : file_(file), text_(file.text()), sink_(sink) {}

    std::optional<m::Engine> run() {
        e_.span = {file_.id(), 0, static_cast<std::uint32_t>(text_.size())};
        scan();
        if (errors_ == 0) build();
        if (errors_ > 0) return std::nullopt;
        return std::move(e_);
    }

private:
    struct Entry {
        std::string key;
        std::string_view value;
        std::size_t begin = 0, value_begin = 0, end = 0;
    };
    struct Section {
        std::string name;
        std::size_t begin = 0, end = 0;
        std::vector<Entry> entries;
        std::vector<Entry> lines; ///< [Rules] lines
    };

    void error(DiagId id, std::size_t b, std::size_t e, std::string message) {
        ++errors_;
        detail::report(sink_, id, file_.id(), b, e, std::move(message));
    }
    SourceSpan span(std::size_t b, std::size_t e) const {
        return {file_.id(), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(std::max(b, e))};
    }

    void scan() {
        std::size_t pos = 0;
        while (pos <= text_.size()) {
            std::size_t nl = text_.find('\n', pos);
            if (nl == std::string_view::npos) nl = text_.size();
            std::string_view raw = text_.substr(pos, nl - pos);
            std::size_t b = 0;
            while (b < raw.size() && std::isspace(static_cast<unsigned char>(raw[b]))) ++b;
            std::size_t e = raw.size();
            while (e > b && std::isspace(static_cast<unsigned char>(raw[e - 1]))) --e;
            const std::string_view content = raw.substr(b, e - b);
            const std::size_t at = pos + b;
            if (!content.empty() && content[0] != '%' && content[0] != '#') {
                errors_ += detail::report_invalid_utf8(sink_, file_.id(), content, at, utf8_reported_);
                if (content.front() == '[' && content.back() == ']' && content.find('=') == std::string_view::npos &&
                    (sections_.empty() || sections_.back().name != "Rules" || !std::isdigit(static_cast<unsigned char>(content[1])))) {
                    sections_.push_back({std::string(content.substr(1, content.size() - 2)), at, at + content.size(), {}, {}});
                } else if (sections_.empty()) {
                    error(DiagId::syntax_error, at, at + content.size(), "expected '[System]' before this line");
                } else if (sections_.back().name == "Rules") {
                    sections_.back().lines.push_back({"", content, at, at, at + content.size()});
                } else {
                    const auto eq = content.find('=');
                    if (eq == std::string_view::npos) {
                        error(DiagId::expected_token, at, at + content.size(), fmt::format("expected 'Key=value', found '{}'", content));
                    } else {
                        std::string_view key = content.substr(0, eq);
                        while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.remove_suffix(1);
                        std::size_t vb = eq + 1;
                        while (vb < content.size() && std::isspace(static_cast<unsigned char>(content[vb]))) ++vb;
                        sections_.back().entries.push_back(
                            {std::string(key), content.substr(vb), at, at + vb, at + content.size()});
                    }
                }
            }
            if (nl == text_.size()) break;
            pos = nl + 1;
        }
    }

    const Section* find(std::string_view name) const {
        for (const auto& s : sections_)
            if (s.name == name) return &s;
        return nullptr;
    }
    static const Entry* entry(const Section& s, std::string_view key) {
        for (const auto& e : s.entries)
            if (detail::is_case_insensitive_equal(e.key, key)) return &e;
        return nullptr;
    }
    std::optional<std::string> string_value(const Entry& e) {
        std::string_view v = e.value;
        if (v.size() >= 2 && v.front() == '\'' && v.back() == '\'') {
            std::string out;
            for (std::size_t i = 1; i + 1 < v.size(); ++i) {
                out += v[i];
                if (v[i] == '\'' && i + 2 < v.size() && v[i + 1] == '\'') ++i;
            }
            return out;
        }
        error(DiagId::expected_token, e.value_begin, e.end, fmt::format("expected a quoted string for '{}'", e.key));
        return std::nullopt;
    }
    std::optional<std::string> required_string(const Section& s, std::string_view key, std::string fallback = {}) {
        const auto* e = entry(s, key);
        if (!e) {
            if (!fallback.empty()) return fallback;
            error(DiagId::expected_token, s.begin, s.end, fmt::format("[{}] has no '{}'", s.name, key));
            return std::nullopt;
        }
        return string_value(*e);
    }
    std::optional<double> number_value(const Section& s, std::string_view key) {
        const auto* e = entry(s, key);
        if (!e) {
            error(DiagId::expected_token, s.begin, s.end, fmt::format("[{}] has no '{}'", s.name, key));
            return std::nullopt;
        }
        const auto v = detail::parse_number(e->value);
        if (!v) error(DiagId::invalid_number, e->value_begin, e->end, fmt::format("expected a number for '{}'", key));
        return v;
    }
    std::optional<std::vector<double>> vector_value(std::string_view v, std::size_t at, std::size_t end) {
        const auto open = v.find('['), close = v.rfind(']');
        if (open == std::string_view::npos || close == std::string_view::npos || close < open) {
            error(DiagId::expected_token, at, end, "expected '[numbers]'");
            return std::nullopt;
        }
        std::vector<double> out;
        std::string_view inner = v.substr(open + 1, close - open - 1);
        std::size_t i = 0;
        while (i < inner.size()) {
            while (i < inner.size() && (std::isspace(static_cast<unsigned char>(inner[i])) || inner[i] == ',')) ++i;
            const std::size_t b = i;
            while (i < inner.size() && !std::isspace(static_cast<unsigned char>(inner[i])) && inner[i] != ',') ++i;
            if (i > b) {
                const auto d = detail::parse_number(inner.substr(b, i - b));
                const std::size_t off = at + open + 1 + b;
                if (!d) {
                    error(DiagId::invalid_number, off, off + (i - b), fmt::format("invalid number '{}'", inner.substr(b, i - b)));
                    return std::nullopt;
                }
                out.push_back(*d);
            }
        }
        return out;
    }

    void build() {
        const auto* sys = find("System");
        if (!sys) {
            error(DiagId::syntax_error, 0, 0, "the file has no [System] section (this does not look like a .fis file)");
            return;
        }
        e_.name = required_string(*sys, "Name", "fis").value_or("fis");
        const auto type = required_string(*sys, "Type", "mamdani").value_or("mamdani");
        const bool sugeno = detail::is_case_insensitive_equal(type, "sugeno");
        if (!sugeno && !detail::is_case_insensitive_equal(type, "mamdani"))
            error(DiagId::unsupported_type, entry(*sys, "Type")->value_begin, entry(*sys, "Type")->end,
                  fmt::format("unsupported FIS type '{}' (mamdani or sugeno)", type));
        const auto ni = number_value(*sys, "NumInputs"), no = number_value(*sys, "NumOutputs");
        if (!ni || !no) return;
        m::RuleBlock block;
        block.name = "rules";
        block.span = sys->entries.empty() ? span(sys->begin, sys->end) : span(sys->begin, sys->entries.back().end);
        // a t-norm or s-norm setting, looked up in `names`
        auto norm = [&](std::string_view key, const auto& names, auto& out) {
            const auto* en = entry(*sys, key);
            if (!en) return;
            const auto s = string_value(*en);
            if (!s) return;
            if (const auto n = norm_of(names, *s)) out = static_cast<std::remove_reference_t<decltype(out)>>(*n);
            else error(DiagId::unknown_operator, en->value_begin, en->end, fmt::format("unknown {} '{}'", key, *s));
        };
        norm("AndMethod", fis_tnorms, block.conjunction);
        norm("OrMethod", fis_snorms, block.disjunction);
        norm("ImpMethod", fis_tnorms, block.activation);
        norm("AggMethod", fis_snorms, block.accumulation);
        m::Defuzzifier defuzz = sugeno ? m::Defuzzifier::weighted_average : m::Defuzzifier::centroid;
        if (const auto* en = entry(*sys, "DefuzzMethod")) {
            if (const auto s = string_value(*en)) {
                const auto it = std::find_if(fis_defuzzifiers.begin(), fis_defuzzifiers.end(),
                                             [&](const auto& p) { return detail::is_case_insensitive_equal(p.first, *s); });
                if (it == fis_defuzzifiers.end())
                    error(DiagId::unknown_method, en->value_begin, en->end, fmt::format("unknown DefuzzMethod '{}'", *s));
                else defuzz = it->second;
            }
        }
        const auto inputs = static_cast<std::size_t>(*ni), outputs = static_cast<std::size_t>(*no);
        // declare every variable first: linear terms refer to the inputs
        std::vector<const Section*> secs;
        for (std::size_t k = 0; k < inputs + outputs; ++k) {
            const bool output = k >= inputs;
            const auto name = fmt::format("{}{}", output ? "Output" : "Input", output ? k - inputs + 1 : k + 1);
            const auto* s = find(name);
            if (!s) {
                error(DiagId::expected_token, sys->begin, sys->end, fmt::format("the file has no [{}] section", name));
                return;
            }
            secs.push_back(s);
            m::Variable v;
            v.kind = output ? m::VariableKind::output : m::VariableKind::input;
            v.name = required_string(*s, "Name").value_or(name);
            v.span = span(s->begin, s->end);
            const auto* name_entry = entry(*s, "Name");
            v.name_span = name_entry != nullptr ? span(name_entry->value_begin, name_entry->end) : v.span;
            v.block_span = v.span;
            if (output) v.defuzzifier = defuzz;
            if (e_.find_variable(v.name))
                error(DiagId::duplicate_variable, s->begin, s->end, fmt::format("duplicate variable '{}'", v.name));
            const auto id = static_cast<m::VariableId>(e_.variables.size());
            e_.variables.push_back(std::move(v));
            (output ? e_.outputs : e_.inputs).push_back(id);
        }
        for (std::size_t k = 0; k < secs.size(); ++k) variable(*secs[k], e_.variables[k], sugeno);
        if (const auto* rules = find("Rules")) {
            for (const auto& l : rules->lines) rule(l, block);
        }
        e_.blocks.push_back(std::move(block));
    }

    void variable(const Section& s, m::Variable& v, bool sugeno) {
        if (const auto* r = entry(s, "Range")) {
            if (const auto range = vector_value(r->value, r->value_begin, r->end)) {
                if (range->size() != 2) {
                    error(DiagId::wrong_parameter_count, r->value_begin, r->end, "Range takes two numbers");
                } else {
                    v.range_low = (*range)[0];
                    v.range_high = (*range)[1];
                    v.range_given = true;
                    if (v.range_low > v.range_high)
                        error(DiagId::reversed_range, r->value_begin, r->end, fmt::format("the range of '{}' is reversed", v.name));
                }
            }
        } else {
            error(DiagId::expected_token, s.begin, s.end, fmt::format("[{}] has no 'Range'", s.name));
        }
        const auto n = number_value(s, "NumMFs");
        if (!n) return;
        for (std::size_t k = 0; k < static_cast<std::size_t>(*n); ++k) {
            const auto* e = entry(s, fmt::format("MF{}", k + 1));
            if (!e) {
                error(DiagId::expected_token, s.begin, s.end, fmt::format("[{}] has no 'MF{}'", s.name, k + 1));
                continue;
            }
            term(*e, v, sugeno);
        }
    }

    void term(const Entry& en, m::Variable& v, bool sugeno) {
        // 'name':'type',[params]
        const std::string_view val = en.value;
        const auto q1 = val.find('\'');
        const auto q2 = q1 == std::string_view::npos ? q1 : val.find('\'', q1 + 1);
        const auto q3 = q2 == std::string_view::npos ? q2 : val.find('\'', q2 + 1);
        const auto q4 = q3 == std::string_view::npos ? q3 : val.find('\'', q3 + 1);
        if (q4 == std::string_view::npos) {
            error(DiagId::expected_token, en.value_begin, en.end, "expected 'name':'type',[parameters]");
            return;
        }
        m::Term t;
        t.name = std::string(val.substr(q1 + 1, q2 - q1 - 1));
        const std::string type(val.substr(q3 + 1, q4 - q3 - 1));
        t.span = span(en.begin, en.end);
        t.name_span = span(en.value_begin + q1, en.value_begin + q2 + 1);
        const auto type_begin = en.value_begin + q3, type_end = en.value_begin + q4 + 1;
        const auto params = vector_value(val.substr(q4 + 1), en.value_begin + q4 + 1, en.end);
        if (!params) return;
        const auto& p = *params;
        auto need = [&](std::size_t count) {
            if (p.size() == count) return true;
            error(DiagId::wrong_parameter_count, en.value_begin + q4 + 1, en.end,
                  fmt::format("'{}' takes {} parameters, not {}", type, count, p.size()));
            return false;
        };
        if (type == "trimf") {
            if (need(3)) t.shape = m::Triangle{p[0], p[1], p[2]};
        } else if (type == "trapmf") {
            if (need(4)) t.shape = m::Trapezoid{p[0], p[1], p[2], p[3]};
        } else if (type == "gaussmf") {
            if (need(2)) t.shape = m::Gaussian{p[1], p[0]};
        } else if (type == "gauss2mf") {
            if (need(4)) t.shape = m::Gauss2{p[1], p[0], p[3], p[2]};
        } else if (type == "gbellmf") {
            if (need(3)) t.shape = m::Bell{p[2], p[0], p[1]};
        } else if (type == "sigmf") {
            if (need(2)) t.shape = m::Sigmoid{p[1], p[0]};
        } else if (type == "dsigmf") {
            if (need(4)) t.shape = m::SigmoidDifference{p[1], p[0], p[2], p[3], true};
        } else if (type == "psigmf") {
            if (need(4)) t.shape = m::SigmoidProduct{p[1], p[0], p[2], p[3]};
        } else if (type == "pimf") {
            if (need(4)) t.shape = m::PiShape{p[0], p[1], p[2], p[3]};
        } else if (type == "smf") {
            if (need(2)) t.shape = m::SShape{p[0], p[1]};
        } else if (type == "zmf") {
            if (need(2)) t.shape = m::ZShape{p[0], p[1]};
        } else if (type == "constant") {
            if (need(1)) t.shape = m::Constant{p[0]};
        } else if (type == "linear") {
            const std::size_t n = e_.inputs.size();
            if (p.size() != n + 1) {
                error(DiagId::wrong_parameter_count, en.value_begin + q4 + 1, en.end,
                      fmt::format("'linear' takes {} coefficients and a constant, not {} values", n, p.size()));
                return;
            }
            m::Linear lin;
            for (std::size_t i = 0; i < n; ++i) {
                lin.coefficients.push_back(p[i]);
                lin.inputs.push_back(e_.inputs[i]);
            }
            lin.constant = p[n];
            t.shape = std::move(lin);
        } else {
            error(DiagId::unknown_shape, type_begin, type_end, fmt::format("unknown membership function '{}'", type));
            return;
        }
        if ((type == "constant" || type == "linear") && (!sugeno || v.kind != m::VariableKind::output))
            error(DiagId::invalid_parameter, type_begin, type_end,
                  fmt::format("'{}' is only for the outputs of a Sugeno system", type));
        for (const auto& existing : v.terms)
            if (existing.name == t.name) {
                // MATLAB refers to terms by index, so a repeated name is harmless here
                auto d = make_diagnostic(DiagId::duplicate_term, t.name_span,
                                         fmt::format("duplicate term '{}' in '{}'", t.name, v.name));
                d.severity = Severity::warning;
                d.notes.push_back({existing.name_span, "first defined here"});
                sink_.report(std::move(d));
                break;
            }
        v.terms.push_back(std::move(t));
    }

    /// One index of a rule: the term, its NOT and Octave's hedge code.
    bool decode(double value, const m::Variable& v, std::size_t at, std::size_t end, m::TermId& term,
                std::vector<m::Hedge>& hedges) {
        const bool negated = value < 0;
        const double a = std::fabs(value);
        const double whole = std::floor(a + 1e-9);
        const double frac = a - whole;
        const auto k = static_cast<std::size_t>(whole);
        if (k < 1 || k > v.terms.size()) {
            error(DiagId::unknown_term, at, end,
                  fmt::format("'{}' has no term {} (it has {})", v.name, k, v.terms.size()));
            return false;
        }
        term = static_cast<m::TermId>(k - 1);
        if (negated) hedges.push_back(m::Hedge::negation);
        if (std::fabs(frac) < 1e-6) return true;
        if (std::fabs(frac - 0.05) < 1e-6) hedges.push_back(m::Hedge::somewhat);
        else if (std::fabs(frac - 0.2) < 1e-6) hedges.push_back(m::Hedge::very);
        else if (std::fabs(frac - 0.4) < 1e-6) hedges.insert(hedges.end(), {m::Hedge::very, m::Hedge::very});
        else {
            ++errors_;
            detail::report(sink_, DiagId::unknown_hedge, file_.id(), at, end,
                           std::fabs(frac - 0.3) < 1e-6
                               ? std::string("the hedge 'extremely' (mu^3, code .3) has no fuzzyc equivalent")
                               : fmt::format("unknown hedge code {:.2f}", frac));
            return false;
        }
        return true;
    }

    void rule(const Entry& l, m::RuleBlock& block) {
        // "i1 i2 ..., o1 o2 ... (w) : c"  (the comma is optional in old files)
        struct Num {
            double v;
            std::size_t b, e;
        };
        std::vector<Num> before, after;
        std::optional<double> weight;
        std::optional<int> connection;
        bool comma = false, in_weight = false, colon = false;
        const std::string_view s = l.value;
        std::size_t i = 0;
        while (i < s.size()) {
            const char c = s[i];
            if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
            if (c == ',') { comma = true; ++i; continue; }
            if (c == '(') { in_weight = true; ++i; continue; }
            if (c == ')') { in_weight = false; ++i; continue; }
            if (c == ':') { colon = true; ++i; continue; }
            const std::size_t b = i;
            while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != ',' && s[i] != '(' &&
                   s[i] != ')' && s[i] != ':')
                ++i;
            const auto d = detail::parse_number(s.substr(b, i - b));
            if (!d) {
                error(DiagId::invalid_number, l.begin + b, l.begin + i, fmt::format("invalid number '{}'", s.substr(b, i - b)));
                return;
            }
            if (colon) connection = static_cast<int>(*d);
            else if (in_weight) weight = *d;
            else (comma ? after : before).push_back({*d, l.begin + b, l.begin + i});
        }
        const std::size_t ni = e_.inputs.size(), no = e_.outputs.size();
        if (!comma) { // split the numbers by count
            if (before.size() >= ni) {
                after.assign(before.begin() + static_cast<std::ptrdiff_t>(ni), before.end());
                before.resize(ni);
            }
        }
        if (before.size() != ni || after.size() != no || !weight || !connection) {
            error(DiagId::syntax_error, l.begin, l.end,
                  fmt::format("expected {} input indices, {} output indices, '(weight)' and ': 1|2'", ni, no));
            return;
        }
        if (*connection != 1 && *connection != 2) {
            error(DiagId::invalid_parameter, l.begin, l.end, "the connection is 1 (AND) or 2 (OR)");
            return;
        }
        m::Rule r;
        r.span = span(l.begin, l.end);
        r.label = std::to_string(block.rules.size() + 1);
        r.weight = *weight;
        for (std::size_t k = 0; k < ni; ++k) {
            if (before[k].v == 0) continue;
            m::ConditionNode n;
            n.kind = Kind::proposition;
            n.variable = e_.inputs[k];
            n.span = span(before[k].b, before[k].e);
            if (!decode(before[k].v, e_.variable(n.variable), before[k].b, before[k].e, n.term, n.hedges)) return;
            r.nodes.push_back(std::move(n));
            if (r.nodes.size() >= 2) {
                m::ConditionNode join;
                join.kind = *connection == 1 ? Kind::conjunction : Kind::disjunction;
                // left operand: the previous root; right: the proposition just pushed
                join.a = static_cast<std::uint32_t>(r.nodes.size() == 2 ? 0 : r.nodes.size() - 2);
                join.b = static_cast<std::uint32_t>(r.nodes.size() - 1);
                join.span = r.nodes[join.a].span.merge(r.nodes[join.b].span);
                r.nodes.push_back(std::move(join));
            }
        }
        if (r.nodes.empty()) {
            error(DiagId::syntax_error, l.begin, l.end, "the rule has no condition (every input index is 0)");
            return;
        }
        for (std::size_t k = 0; k < no; ++k) {
            if (after[k].v == 0) continue;
            m::Consequent c;
            c.variable = e_.outputs[k];
            c.span = span(after[k].b, after[k].e);
            if (!decode(after[k].v, e_.variable(c.variable), after[k].b, after[k].e, c.term, c.hedges)) return;
            r.consequents.push_back(std::move(c));
        }
        if (r.consequents.empty()) {
            error(DiagId::syntax_error, l.begin, l.end, "the rule has no conclusion (every output index is 0)");
            return;
        }
        block.rules.push_back(std::move(r));
    }

    const SourceFile& file_;
    std::string_view text_;
    DiagnosticSink& sink_;
    std::vector<Section> sections_;
    m::Engine e_;
    std::size_t errors_ = 0;
    std::size_t utf8_reported_ = 0;
};

} // namespace

std::string to_fis(const m::Engine& engine, DiagnosticSink& sink) {
    FisWriter w{engine, sink};
    return w.run();
}

std::optional<m::Engine> from_fis(const SourceFile& file, DiagnosticSink& sink) {
    if (!detail::screen_file(file, sink)) return std::nullopt;
    FisReader r{file, sink};
    return r.run();
}

} // namespace fuzzy::io
