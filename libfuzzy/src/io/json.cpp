// SPDX-License-Identifier: MIT
#include <fuzzy/io/json.hpp>

#include "io/io_util.hpp"
#include "syntax/prepare.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <type_traits>
#include <unordered_map>

namespace fuzzy::io {

namespace m = fuzzy::model;
using json = nlohmann::ordered_json; // keeps the schema's field order in the output
using Kind = m::ConditionNode::Kind;

namespace {

constexpr std::array<std::string_view, 7> tnorm_names{"minimum",          "product",          "bounded_difference",
                                                      "drastic_product",  "einstein_product", "hamacher_product",
                                                      "nilpotent_minimum"};
constexpr std::array<std::string_view, 9> snorm_names{"maximum",           "algebraic_sum",  "bounded_sum",
                                                      "drastic_sum",       "einstein_sum",   "hamacher_sum",
                                                      "nilpotent_maximum", "normalized_sum", "unbounded_sum"};
constexpr std::array<std::string_view, 6> hedge_names{"not", "very", "somewhat", "extremely", "seldom", "any"};
constexpr std::array<std::string_view, 7> defuzzifier_names{
    "centroid", "bisector", "mean_of_maximum", "smallest_of_maximum", "largest_of_maximum", "weighted_average",
    "weighted_sum"};
constexpr std::array<std::string_view, 3> dialect_names{"iec", "jfuzzylogic", "fuzzylite"};
constexpr std::array<std::string_view, 33> op_names{
    "number", "variable", "negate", "add", "subtract", "multiply", "divide", "power", "modulo", "exp", "ln",
    "log10", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "sqrt", "abs", "floor", "ceil",
    "round", "argument", "pow", "atan2", "fmod", "min", "max"};

template <std::size_t N>
std::string name_of(const std::array<std::string_view, N>& names, std::size_t i) {
    return i < N ? std::string(names[i]) : std::string();
}

json real(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
}

json reals(const std::vector<double>& values) {
    json a = json::array();
    for (double v : values) a.push_back(real(v));
    return a;
}

// ------------------------------------------------------------------- writer

class Writer {
public:
    explicit Writer(const m::Engine& e) : e_(e) {}

    json run() const {
        json j;
        j["format"] = "fuzzyc-model";
        j["version"] = 1;
        j["name"] = e_.name;
        j["dialect"] = name_of(dialect_names, static_cast<std::size_t>(e_.dialect));
        j["nsum_mode"] = e_.nsum_mode == m::NormalizedSumMode::global ? "global" : "pointwise";
        j["variables"] = json::array();
        for (const auto& v : e_.variables) j["variables"].push_back(variable(v));
        j["inputs"] = json::array();
        for (const auto id : e_.inputs) j["inputs"].push_back(name(id));
        j["outputs"] = json::array();
        for (const auto id : e_.outputs) j["outputs"].push_back(name(id));
        j["blocks"] = json::array();
        for (const auto& b : e_.blocks) j["blocks"].push_back(block(b));
        return j;
    }

private:
    std::string name(m::VariableId id) const { return e_.variable(id).name; }

    json variable(const m::Variable& v) const {
        json j;
        j["name"] = v.name;
        j["kind"] = v.kind == m::VariableKind::input ? "input" : "output";
        j["range"] = json::array({real(v.range_low), real(v.range_high)});
        j["range_given"] = v.range_given;
        j["enabled"] = v.enabled;
        j["lock_range"] = v.lock_range;
        j["initial_value"] = real(v.initial_value);
        j["terms"] = json::array();
        for (const auto& t : v.terms) j["terms"].push_back(term(t));
        if (v.kind == m::VariableKind::output) {
            j["defuzzifier"] = name_of(defuzzifier_names, static_cast<std::size_t>(v.defuzzifier));
            j["resolution"] = v.resolution;
            j["accumulation"] = v.accumulation ? json(name_of(snorm_names, static_cast<std::size_t>(*v.accumulation)))
                                               : json(nullptr);
            j["default"] = real(v.default_value);
            j["no_change"] = v.no_change;
        }
        return j;
    }

    json term(const m::Term& t) const {
        json j;
        j["name"] = t.name;
        j["shape"] = std::string(detail::shape_kind(t.shape));
        j["parameters"] = parameters(t.shape);
        j["height"] = real(t.height);
        if (!t.bindings.empty()) {
            j["bindings"] = json::array();
            for (const auto& b : t.bindings)
                j["bindings"].push_back({{"slot", b.slot}, {"variable", name(b.variable)}, {"negated", b.negated}});
        }
        return j;
    }

    json parameters(const m::Membership& shape) const {
        return std::visit(
            [&](const auto& s) -> json {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, m::Triangle>) return {{"a", real(s.a)}, {"b", real(s.b)}, {"c", real(s.c)}};
                else if constexpr (std::is_same_v<T, m::Trapezoid>)
                    return {{"a", real(s.a)}, {"b", real(s.b)}, {"c", real(s.c)}, {"d", real(s.d)}};
                else if constexpr (std::is_same_v<T, m::Rectangle> || std::is_same_v<T, m::Ramp> ||
                                   std::is_same_v<T, m::SShape> || std::is_same_v<T, m::ZShape>)
                    return {{"start", real(s.start)}, {"end", real(s.end)}};
                else if constexpr (std::is_same_v<T, m::Points> || std::is_same_v<T, m::Singletons>)
                    return {{"x", reals(s.x)}, {"y", reals(s.y)}};
                else if constexpr (std::is_same_v<T, m::Singleton>) return {{"x", real(s.x)}};
                else if constexpr (std::is_same_v<T, m::Gaussian>) return {{"mean", real(s.mean)}, {"sd", real(s.sd)}};
                else if constexpr (std::is_same_v<T, m::GaussianProduct> || std::is_same_v<T, m::Gauss2>)
                    return {{"mean_a", real(s.mean_a)}, {"sd_a", real(s.sd_a)}, {"mean_b", real(s.mean_b)}, {"sd_b", real(s.sd_b)}};
                else if constexpr (std::is_same_v<T, m::Bell>)
                    return {{"center", real(s.center)}, {"width", real(s.width)}, {"slope", real(s.slope)}};
                else if constexpr (std::is_same_v<T, m::Cosine> || std::is_same_v<T, m::Spike>)
                    return {{"center", real(s.center)}, {"width", real(s.width)}};
                else if constexpr (std::is_same_v<T, m::Sigmoid>)
                    return {{"inflection", real(s.inflection)}, {"slope", real(s.slope)}};
                else if constexpr (std::is_same_v<T, m::SigmoidDifference>)
                    return {{"left", real(s.left)}, {"rising", real(s.rising)}, {"falling", real(s.falling)},
                            {"right", real(s.right)}, {"clamped", s.clamped}};
                else if constexpr (std::is_same_v<T, m::SigmoidProduct>)
                    return {{"left", real(s.left)}, {"rising", real(s.rising)}, {"falling", real(s.falling)},
                            {"right", real(s.right)}};
                else if constexpr (std::is_same_v<T, m::PiShape>)
                    return {{"bottom_left", real(s.bottom_left)}, {"top_left", real(s.top_left)},
                            {"top_right", real(s.top_right)}, {"bottom_right", real(s.bottom_right)}};
                else if constexpr (std::is_same_v<T, m::Binary>)
                    return {{"start", real(s.start)}, {"direction", real(s.direction)}};
                else if constexpr (std::is_same_v<T, m::Concave>)
                    return {{"inflection", real(s.inflection)}, {"end", real(s.end)}};
                else if constexpr (std::is_same_v<T, m::Constant>) return {{"value", real(s.value)}};
                else if constexpr (std::is_same_v<T, m::Linear>) {
                    json inputs = json::array();
                    for (const auto id : s.inputs) inputs.push_back(name(id));
                    return {{"coefficients", reals(s.coefficients)}, {"inputs", inputs}, {"constant", real(s.constant)}};
                } else {
                    json tape = json::array();
                    for (const auto& n : s.expr.tape) {
                        json node{{"op", name_of(op_names, static_cast<std::size_t>(n.op))}};
                        if (n.op == m::Expression::Op::number) node["value"] = real(n.value);
                        if (n.op == m::Expression::Op::variable) node["variable"] = name(n.variable);
                        tape.push_back(node);
                    }
                    return {{"text", s.expr.text}, {"tape", tape}};
                }
            },
            shape);
    }

    json hedges(const std::vector<m::Hedge>& hs) const {
        json a = json::array();
        for (const auto h : hs) a.push_back(name_of(hedge_names, static_cast<std::size_t>(h)));
        return a;
    }

    json condition(const m::Rule& r, std::uint32_t i) const {
        const auto& n = r.nodes[i];
        switch (n.kind) {
        case Kind::proposition: {
            json j{{"kind", "is"}, {"variable", name(n.variable)}, {"term", term_name(n.variable, n.term)}};
            if (!n.hedges.empty()) j["hedges"] = hedges(n.hedges);
            return j;
        }
        case Kind::degree: return {{"kind", "degree"}, {"variable", name(n.variable)}};
        case Kind::negation: return {{"kind", "not"}, {"operand", condition(r, n.a)}};
        case Kind::conjunction: return {{"kind", "and"}, {"left", condition(r, n.a)}, {"right", condition(r, n.b)}};
        case Kind::disjunction: return {{"kind", "or"}, {"left", condition(r, n.a)}, {"right", condition(r, n.b)}};
        }
        return nullptr;
    }

    std::string term_name(m::VariableId v, m::TermId t) const {
        const auto& var = e_.variable(v);
        return t != m::TermId::none && index(t) < var.terms.size() ? var.terms[index(t)].name : std::string();
    }

    json block(const m::RuleBlock& b) const {
        json j;
        j["name"] = b.name;
        j["conjunction"] = name_of(tnorm_names, static_cast<std::size_t>(b.conjunction));
        j["disjunction"] = name_of(snorm_names, static_cast<std::size_t>(b.disjunction));
        j["activation"] = name_of(tnorm_names, static_cast<std::size_t>(b.activation));
        j["accumulation"] = name_of(snorm_names, static_cast<std::size_t>(b.accumulation));
        j["enabled"] = b.enabled;
        j["rules"] = json::array();
        detail::RuleStyle style;
        for (const auto& r : b.rules) {
            json rj;
            rj["label"] = r.label;
            rj["text"] = detail::rule_text(e_, r, style);
            rj["if"] = r.nodes.empty() ? json(nullptr) : condition(r, static_cast<std::uint32_t>(r.nodes.size() - 1));
            rj["then"] = json::array();
            for (const auto& c : r.consequents) {
                json cj{{"variable", name(c.variable)}, {"term", term_name(c.variable, c.term)}, {"weight", real(c.weight)}};
                if (!c.hedges.empty()) cj["hedges"] = hedges(c.hedges);
                if (c.weight_variable != m::VariableId::none) cj["weight_variable"] = name(c.weight_variable);
                rj["then"].push_back(cj);
            }
            rj["weight"] = real(r.weight);
            if (r.weight_variable != m::VariableId::none) rj["weight_variable"] = name(r.weight_variable);
            j["rules"].push_back(rj);
        }
        return j;
    }

    const m::Engine& e_;
};

// ------------------------------------------------------------------- reader

/// Thrown inside the reader only; caught in from_json and turned into one diagnostic.
struct SchemaError {
    std::string pointer;
    std::string message;
};

/// Where the values of a (valid) JSON text are: byte ranges by JSON pointer ("/variables/0/name"),
/// down to `max_depth` levels, so that diagnostics about the model can name a line. nlohmann-json
/// keeps no positions; this scans the text once more.
class Locator {
public:
    explicit Locator(std::string_view text) : text_(text) {
        pos_ = syntax::parser::bom_length(text_);
        skip_space();
        value(std::string(), 0);
    }

    [[nodiscard]] SourceSpan span(FileId file, const std::string& pointer) const {
        const auto it = at_.find(pointer);
        if (it == at_.end() || file == FileId::none) return SourceSpan::file_only(file);
        return {file, static_cast<std::uint32_t>(it->second.first), static_cast<std::uint32_t>(it->second.second)};
    }

private:
    static constexpr int max_depth = 6;

    void skip_space() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r'))
            ++pos_;
    }
    /// Skips a string starting at its opening quote; returns its raw content (keys have no escapes
    /// in our schema; an escaped key is kept as written, which only loses its location).
    std::string_view string() {
        const std::size_t begin = ++pos_;
        while (pos_ < text_.size() && text_[pos_] != '"') pos_ += text_[pos_] == '\\' ? 2 : 1;
        const std::size_t end = std::min(pos_, text_.size());
        ++pos_;
        return text_.substr(begin, end - begin);
    }
    static bool ends_scalar(char c) noexcept {
        return c == ',' || c == '}' || c == ']' || c == ' ' || c == '\n' || c == '\r' || c == '\t';
    }
    /// Skips any value without recording it (and without recursion: nesting may be deep).
    void skip_value() {
        if (pos_ >= text_.size()) return;
        if (text_[pos_] == '"') {
            (void)string();
        } else if (text_[pos_] == '{' || text_[pos_] == '[') {
            std::size_t depth = 0;
            while (pos_ < text_.size()) {
                const char c = text_[pos_];
                if (c == '"') {
                    (void)string();
                    continue;
                }
                ++pos_;
                if (c == '{' || c == '[') ++depth;
                else if ((c == '}' || c == ']') && --depth == 0) return;
            }
        } else {
            while (pos_ < text_.size() && !ends_scalar(text_[pos_])) ++pos_;
        }
    }
    /// An object's span starts at its first key, so that a pretty-printed object's line says
    /// something more than `{`.
    void value(const std::string& pointer, int depth) {
        std::size_t begin = pos_;
        if (pos_ >= text_.size()) return;
        if (depth > max_depth) {
            skip_value();
        } else if (text_[pos_] == '{') {
            ++pos_;
            skip_space();
            if (pos_ < text_.size() && text_[pos_] == '"') begin = pos_;
            for (;;) {
                skip_space();
                if (pos_ >= text_.size() || text_[pos_] == '}') break;
                if (text_[pos_] != '"') return; // not valid JSON after all: stop locating
                const std::string key(string());
                skip_space();
                if (pos_ < text_.size() && text_[pos_] == ':') ++pos_;
                skip_space();
                value(pointer + "/" + key, depth + 1);
                skip_space();
                if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
            }
            ++pos_;
        } else if (text_[pos_] == '[') {
            ++pos_;
            for (std::size_t i = 0;; ++i) {
                skip_space();
                if (pos_ >= text_.size() || text_[pos_] == ']') break;
                const std::size_t before = pos_;
                value(pointer + "/" + std::to_string(i), depth + 1);
                if (pos_ == before) return; // not valid JSON after all: stop locating
                skip_space();
                if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
            }
            ++pos_;
        } else {
            skip_value();
        }
        at_.emplace(pointer, std::pair{begin, std::min(pos_, text_.size())});
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::unordered_map<std::string, std::pair<std::size_t, std::size_t>> at_;
};

class Reader {
public:
    Reader(const json& root, const Locator& where, FileId file) : root_(root), where_(where), file_(file) {}

    m::Engine run() {
        const auto& j = object(root_, "");
        if (j.contains("format") && str(j, "format", "") != "fuzzyc-model")
            throw SchemaError{"/format", "expected \"fuzzyc-model\""};
        e_.span = SourceSpan::file_only(file_);
        e_.name = opt_str(j, "name", "", "");
        e_.dialect = static_cast<m::Dialect>(pick(dialect_names, opt_str(j, "dialect", "", "iec"), "/dialect"));
        const auto mode = opt_str(j, "nsum_mode", "", "global");
        if (mode != "global" && mode != "pointwise") throw SchemaError{"/nsum_mode", "expected \"global\" or \"pointwise\""};
        e_.nsum_mode = mode == "global" ? m::NormalizedSumMode::global : m::NormalizedSumMode::pointwise;
        const auto& vars = array(j, "variables", "");
        // names first: terms and rules refer to variables declared later
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const auto p = fmt::format("/variables/{}", i);
            const auto& vj = object(vars[i], p);
            m::Variable v;
            v.name = str(vj, "name", p);
            v.span = v.block_span = at(p);
            v.name_span = at(p + "/name");
            if (e_.find_variable(v.name)) throw SchemaError{p + "/name", fmt::format("duplicate variable '{}'", v.name)};
            const auto kind = str(vj, "kind", p);
            if (kind != "input" && kind != "output") throw SchemaError{p + "/kind", "expected \"input\" or \"output\""};
            v.kind = kind == "input" ? m::VariableKind::input : m::VariableKind::output;
            e_.variables.push_back(std::move(v));
        }
        for (std::size_t i = 0; i < vars.size(); ++i) variable(vars[i], e_.variables[i], fmt::format("/variables/{}", i));
        if (j.contains("inputs")) {
            for (const auto& n : array(j, "inputs", "")) e_.inputs.push_back(var_ref(n, "/inputs"));
        } else {
            for (std::size_t i = 0; i < e_.variables.size(); ++i)
                if (e_.variables[i].kind == m::VariableKind::input) e_.inputs.push_back(static_cast<m::VariableId>(i));
        }
        if (j.contains("outputs")) {
            for (const auto& n : array(j, "outputs", "")) e_.outputs.push_back(var_ref(n, "/outputs"));
        } else {
            for (std::size_t i = 0; i < e_.variables.size(); ++i)
                if (e_.variables[i].kind == m::VariableKind::output) e_.outputs.push_back(static_cast<m::VariableId>(i));
        }
        // Linear terms may name inputs; they were resolved in variable()
        if (j.contains("blocks")) {
            const auto& blocks = array(j, "blocks", "");
            for (std::size_t i = 0; i < blocks.size(); ++i) e_.blocks.push_back(block(blocks[i], fmt::format("/blocks/{}", i)));
        }
        return std::move(e_);
    }

private:
    static const json& object(const json& j, const std::string& p) {
        if (!j.is_object()) throw SchemaError{p.empty() ? "/" : p, "expected an object"};
        return j;
    }
    static const json& member(const json& j, const char* key, const std::string& p) {
        const auto it = j.find(key);
        if (it == j.end()) throw SchemaError{p.empty() ? "/" : p, fmt::format("missing \"{}\"", key)};
        return *it;
    }
    static const json& array(const json& j, const char* key, const std::string& p) {
        const auto& a = member(j, key, p);
        if (!a.is_array()) throw SchemaError{p + "/" + key, "expected an array"};
        return a;
    }
    static std::string str(const json& j, const char* key, const std::string& p) {
        const auto& s = member(j, key, p);
        if (!s.is_string()) throw SchemaError{p + "/" + key, "expected a string"};
        return s.get<std::string>();
    }
    static std::string opt_str(const json& j, const char* key, const std::string& p, const char* fallback) {
        return j.contains(key) ? str(j, key, p) : std::string(fallback);
    }
    static double to_real(const json& v, const std::string& p) {
        if (v.is_number()) return v.get<double>();
        if (v.is_string()) {
            const auto s = v.get<std::string>();
            if (s == "nan" || s == "inf" || s == "-inf") return *detail::parse_number(s);
        }
        if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
        throw SchemaError{p, "expected a number (or \"nan\", \"inf\", \"-inf\")"};
    }
    static double real_of(const json& j, const char* key, const std::string& p) {
        return to_real(member(j, key, p), p + "/" + key);
    }
    static double opt_real(const json& j, const char* key, const std::string& p, double fallback) {
        return j.contains(key) ? real_of(j, key, p) : fallback;
    }
    static bool opt_bool(const json& j, const char* key, const std::string& p, bool fallback) {
        if (!j.contains(key)) return fallback;
        const auto& b = j.at(key);
        if (!b.is_boolean()) throw SchemaError{p + "/" + key, "expected true or false"};
        return b.get<bool>();
    }
    static std::vector<double> real_array(const json& j, const char* key, const std::string& p) {
        const auto& a = array(j, key, p);
        std::vector<double> out;
        for (std::size_t i = 0; i < a.size(); ++i) out.push_back(to_real(a[i], fmt::format("{}/{}/{}", p, key, i)));
        return out;
    }
    template <std::size_t N>
    static std::size_t pick(const std::array<std::string_view, N>& names, const std::string& value, const std::string& p) {
        for (std::size_t i = 0; i < N; ++i)
            if (names[i] == value) return i;
        std::string expected;
        for (std::size_t i = 0; i < N; ++i) expected += (i ? ", " : "") + std::string(names[i]);
        throw SchemaError{p, fmt::format("unknown value '{}' (expected one of {})", value, expected)};
    }

    m::VariableId var_ref(const json& n, const std::string& p) const {
        if (!n.is_string()) throw SchemaError{p, "expected a variable name"};
        const auto id = e_.find_variable(n.get<std::string>());
        if (!id) throw SchemaError{p, fmt::format("unknown variable '{}'", n.get<std::string>())};
        return *id;
    }
    m::VariableId var_named(const json& j, const char* key, const std::string& p) const {
        return var_ref(member(j, key, p), p + "/" + key);
    }

    void variable(const json& vj, m::Variable& v, const std::string& p) {
        if (vj.contains("range")) {
            const auto r = real_array(vj, "range", p);
            if (r.size() != 2) throw SchemaError{p + "/range", "expected [low, high]"};
            v.range_low = r[0];
            v.range_high = r[1];
        }
        v.range_given = opt_bool(vj, "range_given", p, vj.contains("range"));
        v.enabled = opt_bool(vj, "enabled", p, true);
        v.lock_range = opt_bool(vj, "lock_range", p, false);
        v.initial_value = opt_real(vj, "initial_value", p, std::numeric_limits<double>::quiet_NaN());
        if (v.kind == m::VariableKind::output) {
            v.defuzzifier = static_cast<m::Defuzzifier>(
                pick(defuzzifier_names, opt_str(vj, "defuzzifier", p, "centroid"), p + "/defuzzifier"));
            if (vj.contains("resolution")) {
                const auto& r = vj.at("resolution");
                if (!r.is_number_unsigned()) throw SchemaError{p + "/resolution", "expected a non-negative integer"};
                v.resolution = r.get<std::uint32_t>();
            }
            if (vj.contains("accumulation") && !vj.at("accumulation").is_null())
                v.accumulation = static_cast<m::SNorm>(pick(snorm_names, str(vj, "accumulation", p), p + "/accumulation"));
            v.default_value = opt_real(vj, "default", p, std::numeric_limits<double>::quiet_NaN());
            v.no_change = opt_bool(vj, "no_change", p, false);
        }
        if (vj.contains("terms")) {
            const auto& terms = array(vj, "terms", p);
            for (std::size_t i = 0; i < terms.size(); ++i) {
                const auto tp = fmt::format("{}/terms/{}", p, i);
                // duplicate names are kept (fuzzylite allows them; rules name the first)
                v.terms.push_back(term(object(terms[i], tp), tp));
                // the name's line is the term's most telling place in a pretty-printed file
                v.terms.back().span = v.terms.back().name_span = at(tp + "/name");
            }
        }
    }

    m::Term term(const json& tj, const std::string& p) {
        m::Term t;
        t.name = str(tj, "name", p);
        t.height = opt_real(tj, "height", p, 1.0);
        const auto kind = str(tj, "shape", p);
        const auto& pj = object(member(tj, "parameters", p), p + "/parameters");
        const auto pp = p + "/parameters";
        auto r = [&](const char* key) { return real_of(pj, key, pp); };
        if (kind == "triangle") t.shape = m::Triangle{r("a"), r("b"), r("c")};
        else if (kind == "trapezoid") t.shape = m::Trapezoid{r("a"), r("b"), r("c"), r("d")};
        else if (kind == "rectangle") t.shape = m::Rectangle{r("start"), r("end")};
        else if (kind == "ramp") t.shape = m::Ramp{r("start"), r("end")};
        else if (kind == "s_shape") t.shape = m::SShape{r("start"), r("end")};
        else if (kind == "z_shape") t.shape = m::ZShape{r("start"), r("end")};
        else if (kind == "points" || kind == "singletons") {
            auto x = real_array(pj, "x", pp);
            auto y = real_array(pj, "y", pp);
            if (x.size() != y.size()) throw SchemaError{pp, "\"x\" and \"y\" differ in length"};
            if (kind == "points") t.shape = m::Points{std::move(x), std::move(y)};
            else t.shape = m::Singletons{std::move(x), std::move(y)};
        } else if (kind == "singleton") t.shape = m::Singleton{r("x")};
        else if (kind == "gaussian") t.shape = m::Gaussian{r("mean"), r("sd")};
        else if (kind == "gaussian_product") t.shape = m::GaussianProduct{r("mean_a"), r("sd_a"), r("mean_b"), r("sd_b")};
        else if (kind == "gauss2") t.shape = m::Gauss2{r("mean_a"), r("sd_a"), r("mean_b"), r("sd_b")};
        else if (kind == "bell") t.shape = m::Bell{r("center"), r("width"), r("slope")};
        else if (kind == "cosine") t.shape = m::Cosine{r("center"), r("width")};
        else if (kind == "spike") t.shape = m::Spike{r("center"), r("width")};
        else if (kind == "sigmoid") t.shape = m::Sigmoid{r("inflection"), r("slope")};
        else if (kind == "sigmoid_difference")
            t.shape = m::SigmoidDifference{r("left"), r("rising"), r("falling"), r("right"), opt_bool(pj, "clamped", pp, false)};
        else if (kind == "sigmoid_product") t.shape = m::SigmoidProduct{r("left"), r("rising"), r("falling"), r("right")};
        else if (kind == "pi_shape") t.shape = m::PiShape{r("bottom_left"), r("top_left"), r("top_right"), r("bottom_right")};
        else if (kind == "binary") t.shape = m::Binary{r("start"), r("direction")};
        else if (kind == "concave") t.shape = m::Concave{r("inflection"), r("end")};
        else if (kind == "constant") t.shape = m::Constant{r("value")};
        else if (kind == "linear") {
            m::Linear lin;
            lin.coefficients = real_array(pj, "coefficients", pp);
            for (const auto& n : array(pj, "inputs", pp)) lin.inputs.push_back(var_ref(n, pp + "/inputs"));
            if (lin.inputs.size() != lin.coefficients.size())
                throw SchemaError{pp, "\"coefficients\" and \"inputs\" differ in length"};
            lin.constant = opt_real(pj, "constant", pp, 0.0);
            t.shape = std::move(lin);
        } else if (kind == "function") {
            m::Function f;
            f.expr.text = str(pj, "text", pp);
            if (pj.contains("tape")) {
                const auto& tape = array(pj, "tape", pp);
                for (std::size_t i = 0; i < tape.size(); ++i) {
                    const auto np = fmt::format("{}/tape/{}", pp, i);
                    const auto& nj = object(tape[i], np);
                    m::Expression::Node n{static_cast<m::Expression::Op>(pick(op_names, str(nj, "op", np), np + "/op")),
                                          0.0, m::VariableId::none};
                    if (n.op == m::Expression::Op::number) n.value = real_of(nj, "value", np);
                    if (n.op == m::Expression::Op::variable) n.variable = var_named(nj, "variable", np);
                    f.expr.tape.push_back(n);
                }
            } else {
                std::string error;
                auto expr = detail::parse_expression(f.expr.text, e_, error);
                if (!expr) throw SchemaError{pp + "/text", error};
                f.expr = std::move(*expr);
            }
            t.shape = std::move(f);
        } else {
            throw SchemaError{p + "/shape", fmt::format("unknown shape '{}'", kind)};
        }
        if (tj.contains("bindings")) {
            const auto& bs = array(tj, "bindings", p);
            for (std::size_t i = 0; i < bs.size(); ++i) {
                const auto bp = fmt::format("{}/bindings/{}", p, i);
                const auto& bj = object(bs[i], bp);
                m::ParameterBinding b;
                const auto& slot = member(bj, "slot", bp);
                if (!slot.is_number_unsigned()) throw SchemaError{bp + "/slot", "expected a non-negative integer"};
                b.slot = slot.get<std::uint32_t>();
                b.variable = var_named(bj, "variable", bp);
                b.negated = opt_bool(bj, "negated", bp, false);
                t.bindings.push_back(b);
            }
        }
        return t;
    }

    std::vector<m::Hedge> hedges(const json& j, const std::string& p) const {
        std::vector<m::Hedge> out;
        if (!j.contains("hedges")) return out;
        const auto& a = array(j, "hedges", p);
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (!a[i].is_string()) throw SchemaError{fmt::format("{}/hedges/{}", p, i), "expected a hedge name"};
            out.push_back(static_cast<m::Hedge>(pick(hedge_names, a[i].get<std::string>(), fmt::format("{}/hedges/{}", p, i))));
        }
        return out;
    }

    m::TermId term_ref(m::VariableId v, const json& j, const std::string& p) const {
        const auto name = str(j, "term", p);
        const auto& var = e_.variable(v);
        for (std::size_t i = 0; i < var.terms.size(); ++i)
            if (var.terms[i].name == name) return static_cast<m::TermId>(i);
        throw SchemaError{p + "/term", fmt::format("unknown term '{}' for variable '{}'", name, var.name)};
    }

    std::uint32_t condition(const json& cj, const std::string& p, m::Rule& r, int depth) const {
        if (depth > 256) throw SchemaError{p, "the condition is nested too deeply"};
        const auto& j = object(cj, p);
        const auto kind = str(j, "kind", p);
        m::ConditionNode n;
        if (kind == "is") {
            n.kind = Kind::proposition;
            n.variable = var_named(j, "variable", p);
            n.term = term_ref(n.variable, j, p);
            n.hedges = hedges(j, p);
        } else if (kind == "degree") {
            n.kind = Kind::degree;
            n.variable = var_named(j, "variable", p);
        } else if (kind == "not") {
            n.kind = Kind::negation;
            n.a = condition(member(j, "operand", p), p + "/operand", r, depth + 1);
        } else if (kind == "and" || kind == "or") {
            n.kind = kind == "and" ? Kind::conjunction : Kind::disjunction;
            n.a = condition(member(j, "left", p), p + "/left", r, depth + 1);
            n.b = condition(member(j, "right", p), p + "/right", r, depth + 1);
        } else {
            throw SchemaError{p + "/kind", fmt::format("unknown condition kind '{}' (expected is, degree, not, and, or)", kind)};
        }
        r.nodes.push_back(std::move(n));
        return static_cast<std::uint32_t>(r.nodes.size() - 1);
    }

    m::RuleBlock block(const json& bj_, const std::string& p) const {
        const auto& bj = object(bj_, p);
        m::RuleBlock b;
        b.name = opt_str(bj, "name", p, "");
        b.span = bj.contains("name") ? at(p + "/name") : at(p);
        b.conjunction = static_cast<m::TNorm>(pick(tnorm_names, opt_str(bj, "conjunction", p, "minimum"), p + "/conjunction"));
        b.disjunction = static_cast<m::SNorm>(pick(snorm_names, opt_str(bj, "disjunction", p, "maximum"), p + "/disjunction"));
        b.activation = static_cast<m::TNorm>(pick(tnorm_names, opt_str(bj, "activation", p, "minimum"), p + "/activation"));
        b.accumulation = static_cast<m::SNorm>(pick(snorm_names, opt_str(bj, "accumulation", p, "maximum"), p + "/accumulation"));
        b.enabled = opt_bool(bj, "enabled", p, true);
        const auto& rules = array(bj, "rules", p);
        for (std::size_t i = 0; i < rules.size(); ++i) {
            const auto rp = fmt::format("{}/rules/{}", p, i);
            const auto& rj = object(rules[i], rp);
            m::Rule r;
            r.label = opt_str(rj, "label", rp, "");
            r.span = at(rp);
            if (rj.contains("if") && !rj.at("if").is_null()) condition(rj.at("if"), rp + "/if", r, 0);
            const auto& then = array(rj, "then", rp);
            for (std::size_t k = 0; k < then.size(); ++k) {
                const auto cp = fmt::format("{}/then/{}", rp, k);
                const auto& cj = object(then[k], cp);
                m::Consequent c;
                c.variable = var_named(cj, "variable", cp);
                if (e_.variable(c.variable).kind != m::VariableKind::output)
                    throw SchemaError{cp + "/variable", fmt::format("'{}' is not an output", e_.variable(c.variable).name)};
                c.term = term_ref(c.variable, cj, cp);
                c.hedges = hedges(cj, cp);
                c.weight = opt_real(cj, "weight", cp, 1.0);
                if (cj.contains("weight_variable")) c.weight_variable = var_named(cj, "weight_variable", cp);
                r.consequents.push_back(std::move(c));
            }
            r.weight = opt_real(rj, "weight", rp, 1.0);
            if (rj.contains("weight_variable")) r.weight_variable = var_named(rj, "weight_variable", rp);
            b.rules.push_back(std::move(r));
        }
        return b;
    }

    [[nodiscard]] SourceSpan at(const std::string& pointer) const { return where_.span(file_, pointer); }

    const json& root_;
    const Locator& where_;
    FileId file_;
    m::Engine e_;
};

std::optional<m::Engine> read(std::string_view text, FileId file, DiagnosticSink& sink) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        const auto at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        std::string what = e.what();
        // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
        if (const auto colon = what.find("syntax error"); colon != std::string::npos) what = what.substr(colon);
        detail::report(sink, DiagId::syntax_error, file, at, at + 1, fmt::format("invalid JSON: {}", what));
        return std::nullopt;
    }
    const Locator where{text};
    try {
        Reader r{root, where, file};
        return r.run();
    } catch (const SchemaError& e) {
        // located on the value the pointer names (or the object missing a member)
        sink.report(make_diagnostic(DiagId::syntax_error, where.span(file, e.pointer == "/" ? std::string() : e.pointer),
                                    fmt::format("at {}: {}", e.pointer, e.message)));
    } catch (const json::exception& e) {
        sink.report(make_diagnostic(DiagId::syntax_error, SourceSpan::file_only(file),
                                    fmt::format("unexpected JSON value: {}", e.what())));
    }
    return std::nullopt;
}

} // namespace

std::string to_json_text(const m::Engine& engine) {
    return Writer{engine}.run().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n';
}

std::optional<m::Engine> from_json_text(std::string_view text, DiagnosticSink& sink) {
    return read(text, FileId::none, sink);
}

std::optional<m::Engine> from_json(const SourceFile& file, DiagnosticSink& sink) {
    return read(file.text(), file.id(), sink);
}

} // namespace fuzzy::io
