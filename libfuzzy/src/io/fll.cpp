// SPDX-License-Identifier: MIT
#include <fuzzy/io/fll.hpp>

#include "io/io_util.hpp"
#include "syntax/prepare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace fuzzy::io {

namespace m = fuzzy::model;
using detail::number;

namespace {

// ------------------------------------------------------------------- writer

class FllWriter {
public:
    FllWriter(const m::Engine& e, DiagnosticSink& sink) : e_(e), sink_(sink) {}

    std::string run() {
        line(0, fmt::format("Engine: {}", e_.name));
        for (const auto id : e_.inputs) variable(e_.variable(id), id);
        for (const auto id : e_.outputs) variable(e_.variable(id), id);
        for (const auto& b : e_.blocks) block(b);
        return std::move(out_);
    }

private:
    void line(int level, std::string_view text) {
        out_.append(static_cast<std::size_t>(level) * 2, ' ');
        out_ += text;
        out_ += '\n';
    }
    void fail(const SourceSpan& span, std::string message) {
        detail::report_at(sink_, DiagId::not_expressible, span, std::move(message));
    }

    std::optional<m::SNorm> aggregation(m::VariableId id, const m::Variable& v) {
        if (v.accumulation) return v.accumulation;
        std::optional<m::SNorm> found;
        for (const auto& b : e_.blocks)
            for (const auto& r : b.rules)
                for (const auto& c : r.consequents)
                    if (c.variable == id) {
                        if (found && *found != b.accumulation)
                            fail(v.span, fmt::format("rule blocks writing '{}' accumulate differently; FLL has one "
                                                     "aggregation per output",
                                                     v.name));
                        found = b.accumulation;
                    }
        return found ? found : std::optional<m::SNorm>{m::SNorm::maximum};
    }

    void variable(const m::Variable& v, m::VariableId id) {
        const bool output = v.kind == m::VariableKind::output;
        line(0, fmt::format("{}: {}", output ? "OutputVariable" : "InputVariable", v.name));
        line(1, fmt::format("enabled: {}", v.enabled ? "true" : "false"));
        line(1, fmt::format("range: {} {}", number(v.range_low), number(v.range_high)));
        line(1, fmt::format("lock-range: {}", v.lock_range ? "true" : "false"));
        if (!std::isnan(v.initial_value))
            detail::report_at(sink_, DiagId::lossy_conversion, v.span,
                              fmt::format("FLL has no initial value; ':= {}' of '{}' is dropped", number(v.initial_value),
                                          v.name));
        if (output) {
            if (m::is_integral(v.defuzzifier)) {
                line(1, fmt::format("aggregation: {}", detail::fuzzylite_snorm(*aggregation(id, v))));
                if (v.resolution == 0)
                    line(1, fmt::format("defuzzifier: {}", detail::fuzzylite_defuzzifier(v.defuzzifier)));
                else
                    line(1, fmt::format("defuzzifier: {} {}", detail::fuzzylite_defuzzifier(v.defuzzifier), v.resolution));
            } else {
                line(1, "aggregation: none");
                line(1, fmt::format("defuzzifier: {} Automatic", detail::fuzzylite_defuzzifier(v.defuzzifier)));
            }
            line(1, fmt::format("default: {}", number(v.default_value)));
            line(1, fmt::format("lock-previous: {}", v.no_change ? "true" : "false"));
        }
        for (const auto& t : v.terms) term(v, t);
    }

    void term(const m::Variable& v, const m::Term& t) {
        if (!t.bindings.empty()) {
            fail(t.span, fmt::format("FLL cannot bind the parameters of term '{}' to variables", t.name));
            return;
        }
        const bool weighted = v.kind == m::VariableKind::output && !m::is_integral(v.defuzzifier);
        std::string body;
        if (const auto* s = std::get_if<m::Singleton>(&t.shape); s != nullptr && v.kind == m::VariableKind::input) {
            // 1 at exactly x: fuzzylite's Rectangle x x
            body = fmt::format("Rectangle {} {}", number(s->x), number(s->x));
            if (t.height != 1.0) body += ' ' + number(t.height);
        } else if (s != nullptr) {
            if (!weighted || t.height != 1.0) {
                fail(t.span, fmt::format("FLL has no singleton term ('{}' of '{}')", t.name, v.name));
                return;
            }
            body = "Constant " + number(s->x);
        } else if (const auto* f = std::get_if<m::Function>(&t.shape)) {
            body = "Function " + f->expr.text;
        } else {
            const auto shape = detail::fuzzylite_shape(t.shape, e_);
            if (!shape) {
                fail(t.span, fmt::format("FLL cannot express the {} term '{}' of '{}'", detail::shape_kind(t.shape),
                                         t.name, v.name));
                return;
            }
            body = std::string(shape->name);
            for (double p : shape->parameters) body += ' ' + number(p);
            const bool no_height = std::holds_alternative<m::Constant>(t.shape) || std::holds_alternative<m::Linear>(t.shape);
            if (t.height != 1.0) {
                if (no_height) fail(t.span, fmt::format("FLL {} terms take no height ('{}')", shape->name, t.name));
                else body += ' ' + number(t.height);
            }
        }
        line(1, fmt::format("term: {} {}", t.name, body));
    }

    void block(const m::RuleBlock& b) {
        bool any_weighted = false, any_integral = false;
        for (const auto& r : b.rules)
            for (const auto& c : r.consequents)
                (m::is_integral(e_.variable(c.variable).defuzzifier) ? any_integral : any_weighted) = true;
        line(0, fmt::format("RuleBlock: {}", b.name));
        line(1, fmt::format("enabled: {}", b.enabled ? "true" : "false"));
        line(1, fmt::format("conjunction: {}", detail::fuzzylite_tnorm(b.conjunction)));
        line(1, fmt::format("disjunction: {}", detail::fuzzylite_snorm(b.disjunction)));
        line(1, fmt::format("implication: {}", any_weighted && !any_integral ? std::string_view("none")
                                                                               : detail::fuzzylite_tnorm(b.activation)));
        line(1, "activation: General");
        detail::RuleStyle style;
        style.upper_keywords = false;
        style.not_as_hedge = true;
        style.consequent_and = true;
        style.per_consequent_with = false;
        for (std::size_t i = 0; i < b.rules.size(); ++i) {
            m::Rule r = b.rules[i];
            std::string why;
            if (!prepare(b, r, why)) {
                fail(b.rules[i].span, fmt::format("FLL cannot express rule {}: {}", i + 1, why));
                continue;
            }
            line(1, "rule: " + detail::rule_text(e_, r, style));
        }
    }

    bool prepare(const m::RuleBlock& b, m::Rule& r, std::string& why) const {
        if (r.weight_variable != m::VariableId::none) return why = "a variable as the rule weight", false;
        if (!r.consequents.empty()) {
            const double w = r.consequents.front().weight;
            for (const auto& c : r.consequents)
                if (c.weight != w || c.weight_variable != m::VariableId::none)
                    return why = "different weights per conclusion", false;
            r.weight *= w;
            for (auto& c : r.consequents) c.weight = 1.0;
        }
        return detail::push_negations(b, r, why);
    }

    const m::Engine& e_;
    DiagnosticSink& sink_;
    std::string out_;
};

// ------------------------------------------------------------------- reader

struct Line {
    std::string_view key;   ///< before the first ':'
    std::string_view value; ///< after it, trimmed
    std::size_t key_begin = 0, value_begin = 0, end = 0; ///< offsets in the file
    bool indented = false;
};

std::string_view trim(std::string_view s, std::size_t& begin) {
    std::size_t b = 0;
    while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    std::size_t e = s.size();
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    begin += b;
    return s.substr(b, e - b);
}

std::vector<std::pair<std::string_view, std::size_t>> words(std::string_view s, std::size_t offset) {
    std::vector<std::pair<std::string_view, std::size_t>> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        const std::size_t b = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        if (i > b) out.emplace_back(s.substr(b, i - b), offset + b);
    }
    return out;
}

class FllReader {
public:
    FllReader(const SourceFile& file, DiagnosticSink& sink) : file_(file), sink_(sink) {}

    std::optional<m::Engine> run() {
        split_lines();
        e_.dialect = m::Dialect::fuzzylite;
        e_.nsum_mode = m::NormalizedSumMode::pointwise;
        e_.span = {file_.id(), 0, static_cast<std::uint32_t>(file_.text().size())};
        bool seen_engine = false;
        // pass 1: sections and every setting except terms and rules
        for (std::size_t i = 0; i < lines_.size(); ++i) {
            const auto& l = lines_[i];
            if (l.key == "Engine") {
                e_.name = std::string(l.value);
                seen_engine = true;
                section_ = Section::engine;
            } else if (l.key == "InputVariable" || l.key == "OutputVariable") {
                const bool output = l.key == "OutputVariable";
                if (e_.find_variable(l.value)) {
                    error(DiagId::duplicate_variable, l.value_begin, l.end, fmt::format("duplicate variable '{}'", l.value));
                    section_ = Section::skip;
                    continue;
                }
                m::Variable v;
                v.name = std::string(l.value);
                v.kind = output ? m::VariableKind::output : m::VariableKind::input;
                v.span = span(l.key_begin, l.end);
                v.name_span = span(l.value_begin, l.end);
                v.block_span = v.span;
                if (output) v.accumulation = std::nullopt;
                const auto id = static_cast<m::VariableId>(e_.variables.size());
                e_.variables.push_back(std::move(v));
                (output ? e_.outputs : e_.inputs).push_back(id);
                current_ = id;
                section_ = output ? Section::output : Section::input;
            } else if (l.key == "RuleBlock") {
                m::RuleBlock b;
                b.name = std::string(l.value);
                b.span = span(l.key_begin, l.end);
                e_.blocks.push_back(std::move(b));
                section_ = Section::block;
            } else if (!l.indented && (l.key == "description")) {
                // engine description: ignored
            } else {
                setting(l, i);
            }
        }
        if (!seen_engine && errors_ == 0 && e_.variables.empty())
            error(DiagId::syntax_error, 0, 0, "expected 'Engine:' (this does not look like an FLL file)");
        // pass 2: terms (Linear and Function refer to variables) then rules
        for (const auto& [id, l] : term_lines_) term(id, l);
        for (const auto& [b, l] : rule_lines_) rule(b, l);
        finish_ranges();
        if (errors_ > 0) return std::nullopt;
        return std::move(e_);
    }

private:
    enum class Section { none, engine, input, output, block, skip };

    SourceSpan span(std::size_t b, std::size_t e) const {
        return {file_.id(), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(std::max(b, e))};
    }
    void error(DiagId id, std::size_t b, std::size_t e, std::string message) {
        ++errors_;
        detail::report(sink_, id, file_.id(), b, e, std::move(message));
    }

    void split_lines() {
        const std::string_view text = file_.text();
        std::size_t pos = syntax::parser::bom_length(text);
        while (pos <= text.size()) {
            std::size_t nl = text.find('\n', pos);
            if (nl == std::string_view::npos) nl = text.size();
            std::string_view raw = text.substr(pos, nl - pos);
            if (const auto hash = raw.find('#'); hash != std::string_view::npos) raw = raw.substr(0, hash);
            // names become identifiers of every format we write: bytes that are not UTF-8 are errors
            // (in comments they are ignored, as in FCL)
            errors_ += detail::report_invalid_utf8(sink_, file_.id(), raw, pos, utf8_reported_);
            std::size_t begin = pos;
            const bool indented = !raw.empty() && std::isspace(static_cast<unsigned char>(raw[0]));
            const auto content = trim(raw, begin);
            if (!content.empty()) {
                Line l;
                l.indented = indented;
                const auto colon = content.find(':');
                if (colon == std::string_view::npos) {
                    error(DiagId::expected_token, begin, begin + content.size(),
                          fmt::format("expected 'key: value', found '{}'", content));
                } else {
                    std::size_t kb = begin;
                    l.key = trim(content.substr(0, colon), kb);
                    l.key_begin = kb;
                    std::size_t vb = begin + colon + 1;
                    l.value = trim(content.substr(colon + 1), vb);
                    l.value_begin = vb;
                    l.end = begin + content.size();
                    lines_.push_back(l);
                }
            }
            if (nl == text.size()) break;
            pos = nl + 1;
        }
    }

    std::optional<bool> boolean(const Line& l) {
        if (l.value == "true") return true;
        if (l.value == "false") return false;
        error(DiagId::invalid_parameter, l.value_begin, l.end, fmt::format("expected true or false, found '{}'", l.value));
        return std::nullopt;
    }
    std::optional<double> real(std::string_view w, std::size_t at) {
        const auto v = detail::parse_number(w);
        if (!v) error(DiagId::invalid_number, at, at + w.size(), fmt::format("invalid number '{}'", w));
        return v;
    }

    void setting(const Line& l, std::size_t index) {
        (void)index;
        if (section_ == Section::skip) return;
        const bool var = section_ == Section::input || section_ == Section::output;
        if (section_ == Section::engine && l.key == "description") return;
        if (var) {
            auto& v = e_.variable(current_);
            if (l.key == "enabled") {
                if (auto b = boolean(l)) v.enabled = *b;
            } else if (l.key == "description") {
            } else if (l.key == "range") {
                const auto w = words(l.value, l.value_begin);
                if (w.size() != 2) {
                    error(DiagId::wrong_parameter_count, l.value_begin, l.end, "'range' takes two numbers");
                    return;
                }
                const auto lo = real(w[0].first, w[0].second), hi = real(w[1].first, w[1].second);
                if (lo && hi) {
                    v.range_low = *lo;
                    v.range_high = *hi;
                    v.range_given = true;
                    if (*lo > *hi) error(DiagId::reversed_range, l.value_begin, l.end, fmt::format("the range of '{}' is reversed", v.name));
                }
            } else if (l.key == "lock-range") {
                if (auto b = boolean(l)) v.lock_range = *b;
            } else if (l.key == "term") {
                term_lines_.emplace_back(current_, l);
            } else if (section_ == Section::output && l.key == "aggregation") {
                if (l.value == "none") v.accumulation = std::nullopt;
                else if (auto n = detail::snorm_from_fuzzylite(l.value)) v.accumulation = n;
                else error(DiagId::unknown_operator, l.value_begin, l.end, fmt::format("unknown aggregation '{}'", l.value));
            } else if (section_ == Section::output && l.key == "defuzzifier") {
                const auto w = words(l.value, l.value_begin);
                if (w.empty() || w.front().first == "none") return;
                const auto d = detail::defuzzifier_from_fuzzylite(w[0].first);
                if (!d) {
                    error(DiagId::unknown_method, w[0].second, w[0].second + w[0].first.size(),
                          fmt::format("unknown defuzzifier '{}'", w[0].first));
                    return;
                }
                v.defuzzifier = *d;
                if (w.size() >= 2) {
                    if (m::is_integral(*d)) {
                        const auto r = real(w[1].first, w[1].second);
                        if (r && (*r < 1 || *r != std::floor(*r) || *r > 1e9))
                            error(DiagId::invalid_parameter, w[1].second, w[1].second + w[1].first.size(),
                                  "the resolution must be a positive integer");
                        else if (r) v.resolution = static_cast<std::uint32_t>(*r);
                    } else if (w[1].first != "Automatic" && w[1].first != "TakagiSugeno" && w[1].first != "Tsukamoto") {
                        error(DiagId::unknown_method, w[1].second, w[1].second + w[1].first.size(),
                              fmt::format("unknown weighted defuzzifier type '{}'", w[1].first));
                    }
                }
            } else if (section_ == Section::output && l.key == "default") {
                if (auto d = real(l.value, l.value_begin)) v.default_value = *d;
            } else if (section_ == Section::output && l.key == "lock-previous") {
                if (auto b = boolean(l)) v.no_change = *b;
            } else {
                unknown(l);
            }
            return;
        }
        if (section_ == Section::block) {
            auto& b = e_.blocks.back();
            if (l.key == "enabled") {
                if (auto v = boolean(l)) b.enabled = *v;
            } else if (l.key == "description") {
            } else if (l.key == "conjunction" || l.key == "implication") {
                if (l.value == "none") return;
                const auto n = detail::tnorm_from_fuzzylite(l.value);
                if (!n) error(DiagId::unknown_operator, l.value_begin, l.end, fmt::format("unknown T-norm '{}'", l.value));
                else (l.key == "conjunction" ? b.conjunction : b.activation) = *n;
            } else if (l.key == "disjunction") {
                if (l.value == "none") return;
                const auto n = detail::snorm_from_fuzzylite(l.value);
                if (!n) error(DiagId::unknown_operator, l.value_begin, l.end, fmt::format("unknown S-norm '{}'", l.value));
                else b.disjunction = *n;
            } else if (l.key == "activation") {
                const auto w = words(l.value, l.value_begin);
                if (!w.empty() && w[0].first != "General" && w[0].first != "none")
                    error(DiagId::unknown_method, w[0].second, w[0].second + w[0].first.size(),
                          fmt::format("activation '{}' is not supported (only General)", w[0].first));
            } else if (l.key == "rule") {
                rule_lines_.emplace_back(e_.blocks.size() - 1, l);
            } else {
                unknown(l);
            }
            return;
        }
        unknown(l);
    }

    void unknown(const Line& l) {
        error(DiagId::unexpected_token, l.key_begin, l.key_begin + l.key.size(),
              section_ == Section::none ? fmt::format("expected 'Engine:' before '{}'", l.key)
                                        : fmt::format("unknown setting '{}' here", l.key));
    }

    void term(m::VariableId id, const Line& l) {
        const auto w = words(l.value, l.value_begin);
        if (w.size() < 2) {
            error(DiagId::wrong_parameter_count, l.value_begin, l.end, "expected 'term: NAME Class parameters...'");
            return;
        }
        auto& v = e_.variable(id);
        m::Term t;
        t.name = std::string(w[0].first);
        t.name_span = span(w[0].second, w[0].second + w[0].first.size());
        t.span = span(l.key_begin, l.end);
        for (const auto& existing : v.terms)
            if (existing.name == t.name) {
                // fuzzylite accepts it and its rules use the first; so do we, with a warning
                auto d = make_diagnostic(DiagId::duplicate_term, span(w[0].second, w[0].second + t.name.size()),
                                         fmt::format("duplicate term '{}' in '{}'; rules use the first", t.name, v.name));
                d.severity = Severity::warning;
                d.notes.push_back({existing.name_span, "first defined here"});
                sink_.report(std::move(d));
                break;
            }
        const auto cls = w[1].first;
        if (cls == "Function") {
            const std::size_t b = w[1].second + cls.size();
            std::size_t begin = b;
            const auto text = trim(std::string_view(file_.text()).substr(b, l.end - b), begin);
            std::string why;
            auto expr = detail::parse_expression(text, e_, why);
            if (!expr) {
                error(DiagId::syntax_error, begin, l.end, fmt::format("in the function of term '{}': {}", t.name, why));
                return;
            }
            t.shape = m::Function{std::move(*expr)};
        } else {
            std::vector<double> p;
            for (std::size_t i = 2; i < w.size(); ++i) {
                const auto r = real(w[i].first, w[i].second);
                if (!r) return;
                p.push_back(*r);
            }
            auto r = detail::shape_from_fuzzylite(cls, p, e_);
            if (!r.shape) {
                error(r.error.rfind("unknown", 0) == 0 ? DiagId::unknown_shape : DiagId::wrong_parameter_count,
                      w[1].second, l.end, r.error);
                return;
            }
            t.shape = std::move(*r.shape);
            t.height = r.height;
        }
        v.terms.push_back(std::move(t));
    }

    void rule(std::size_t b, const Line& l) {
        auto r = detail::parse_rule_text(l.value, static_cast<std::uint32_t>(l.value_begin), e_, file_.id(), sink_);
        if (!r) {
            ++errors_;
            return;
        }
        r->label = std::to_string(e_.blocks[b].rules.size() + 1);
        e_.blocks[b].rules.push_back(std::move(*r));
    }

    /// Outputs without a finite range: estimate it from the terms, as the checker does.
    void finish_ranges() {
        for (const auto id : e_.outputs) {
            auto& v = e_.variable(id);
            if (std::isfinite(v.range_low) && std::isfinite(v.range_high)) continue;
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto& t : v.terms)
                if (const auto s = detail::fuzzylite_shape(t.shape, e_))
                    if (s->name != "Linear")
                        for (double p : s->parameters)
                            if (std::isfinite(p)) {
                                lo = std::min(lo, p);
                                hi = std::max(hi, p);
                            }
            if (lo <= hi) {
                if (!std::isfinite(v.range_low)) v.range_low = lo;
                if (!std::isfinite(v.range_high)) v.range_high = hi;
            }
        }
    }

    const SourceFile& file_;
    DiagnosticSink& sink_;
    std::vector<Line> lines_;
    std::vector<std::pair<m::VariableId, Line>> term_lines_;
    std::vector<std::pair<std::size_t, Line>> rule_lines_;
    Section section_ = Section::none;
    m::VariableId current_ = m::VariableId::none;
    m::Engine e_;
    std::size_t errors_ = 0;
    std::size_t utf8_reported_ = 0;
};

} // namespace

std::string to_fll(const m::Engine& engine, DiagnosticSink& sink) {
    const auto named = detail::with_identifier_names(engine, sink, "FLL");
    FllWriter w{named, sink};
    return w.run();
}

std::optional<m::Engine> from_fll(const SourceFile& file, DiagnosticSink& sink) {
    if (!detail::screen_file(file, sink)) return std::nullopt;
    FllReader r{file, sink};
    return r.run();
}

} // namespace fuzzy::io
