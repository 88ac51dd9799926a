// SPDX-License-Identifier: MIT
#include "semantic/terms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace fuzzy::semantic::detail {
namespace {

using model::Membership;
using Fields = std::array<double, 4>;

enum class Family : std::uint8_t { jfl, fuzzylite, matlab };

/// A fixed-arity shape: written parameter i goes to struct field `field[i]`, times `scale[i]`.
struct ShapeSpec {
    std::string_view name;
    Family family;
    std::uint8_t count;
    std::array<std::uint8_t, 4> field;
    std::array<double, 4> scale;
    Membership (*make)(const Fields&);
};

Membership make_triangle(const Fields& f) { return model::Triangle{f[0], f[1], f[2]}; }
Membership make_trapezoid(const Fields& f) { return model::Trapezoid{f[0], f[1], f[2], f[3]}; }
Membership make_rectangle(const Fields& f) { return model::Rectangle{f[0], f[1]}; }
Membership make_ramp(const Fields& f) { return model::Ramp{f[0], f[1]}; }
Membership make_gaussian(const Fields& f) { return model::Gaussian{f[0], f[1]}; }
Membership make_gauss2(const Fields& f) { return model::Gauss2{f[0], f[1], f[2], f[3]}; }
Membership make_gaussian_product(const Fields& f) { return model::GaussianProduct{f[0], f[1], f[2], f[3]}; }
Membership make_bell(const Fields& f) { return model::Bell{f[0], f[1], f[2]}; }
Membership make_cosine(const Fields& f) { return model::Cosine{f[0], f[1]}; }
Membership make_sigmoid(const Fields& f) { return model::Sigmoid{f[0], f[1]}; }
Membership make_dsigm_clamped(const Fields& f) { return model::SigmoidDifference{f[0], f[1], f[2], f[3], true}; }
Membership make_dsigm(const Fields& f) { return model::SigmoidDifference{f[0], f[1], f[2], f[3], false}; }
Membership make_psigm(const Fields& f) { return model::SigmoidProduct{f[0], f[1], f[2], f[3]}; }
Membership make_pi(const Fields& f) { return model::PiShape{f[0], f[1], f[2], f[3]}; }
Membership make_s(const Fields& f) { return model::SShape{f[0], f[1]}; }
Membership make_z(const Fields& f) { return model::ZShape{f[0], f[1]}; }
Membership make_spike(const Fields& f) { return model::Spike{f[0], f[1]}; }
Membership make_binary(const Fields& f) { return model::Binary{f[0], f[1]}; }
Membership make_concave(const Fields& f) { return model::Concave{f[0], f[1]}; }

constexpr std::array<std::uint8_t, 4> ident{0, 1, 2, 3};
constexpr std::array<double, 4> ones{1, 1, 1, 1};

const std::array<ShapeSpec, 37> specs{{
    // jFuzzyLogic (case-insensitive keywords)
    {"TRIAN", Family::jfl, 3, ident, ones, make_triangle},
    {"TRAPE", Family::jfl, 4, ident, ones, make_trapezoid},
    {"GAUSS", Family::jfl, 2, ident, ones, make_gaussian},
    {"GAUSS2", Family::jfl, 4, ident, ones, make_gauss2},
    {"GBELL", Family::jfl, 3, {1, 2, 0, 3}, ones, make_bell},      // a b mean
    {"SIGM", Family::jfl, 2, {1, 0, 2, 3}, ones, make_sigmoid},    // gain center
    {"DSIGM", Family::jfl, 4, {1, 0, 2, 3}, ones, make_dsigm_clamped}, // a1 c1 a2 c2
    {"COSINE", Family::jfl, 2, {1, 0, 2, 3}, {2, 1, 1, 1}, make_cosine}, // w c → width 2w
    // fuzzylite class names (each takes an optional trailing height)
    {"Triangle", Family::fuzzylite, 3, ident, ones, make_triangle},
    {"Trapezoid", Family::fuzzylite, 4, ident, ones, make_trapezoid},
    {"Rectangle", Family::fuzzylite, 2, ident, ones, make_rectangle},
    {"Ramp", Family::fuzzylite, 2, ident, ones, make_ramp},
    {"Bell", Family::fuzzylite, 3, ident, ones, make_bell},
    {"Cosine", Family::fuzzylite, 2, ident, ones, make_cosine},
    {"Gaussian", Family::fuzzylite, 2, ident, ones, make_gaussian},
    {"GaussianProduct", Family::fuzzylite, 4, ident, ones, make_gaussian_product},
    {"PiShape", Family::fuzzylite, 4, ident, ones, make_pi},
    {"SShape", Family::fuzzylite, 2, ident, ones, make_s},
    {"ZShape", Family::fuzzylite, 2, ident, ones, make_z},
    {"Sigmoid", Family::fuzzylite, 2, ident, ones, make_sigmoid},
    {"SigmoidDifference", Family::fuzzylite, 4, ident, ones, make_dsigm},
    {"SigmoidProduct", Family::fuzzylite, 4, ident, ones, make_psigm},
    {"Spike", Family::fuzzylite, 2, ident, ones, make_spike},
    {"Binary", Family::fuzzylite, 2, ident, ones, make_binary},
    {"Concave", Family::fuzzylite, 2, ident, ones, make_concave},
    // MATLAB / Octave names, with MATLAB's parameter orders
    {"trimf", Family::matlab, 3, ident, ones, make_triangle},
    {"trapmf", Family::matlab, 4, ident, ones, make_trapezoid},
    {"gaussmf", Family::matlab, 2, {1, 0, 2, 3}, ones, make_gaussian},      // sd mean
    {"gauss2mf", Family::matlab, 4, {1, 0, 3, 2}, ones, make_gauss2},       // s1 m1 s2 m2
    {"gbellmf", Family::matlab, 3, {1, 2, 0, 3}, ones, make_bell},          // a b c
    {"sigmf", Family::matlab, 2, {1, 0, 2, 3}, ones, make_sigmoid},         // a c
    {"dsigmf", Family::matlab, 4, {1, 0, 2, 3}, ones, make_dsigm_clamped},  // a1 c1 a2 c2
    {"psigmf", Family::matlab, 4, {1, 0, 2, 3}, ones, make_psigm},          // a1 c1 a2 c2
    {"pimf", Family::matlab, 4, ident, ones, make_pi},
    {"smf", Family::matlab, 2, ident, ones, make_s},
    {"zmf", Family::matlab, 2, ident, ones, make_z},
    {"linsmf", Family::matlab, 2, ident, ones, make_ramp},
}};

// Shapes with a variable number of parameters.
enum class Special : std::uint8_t { none, discrete, constant, linear, singletons, linzmf };

struct Found {
    const ShapeSpec* spec = nullptr;
    Special special = Special::none;
    Family family = Family::fuzzylite;
};

Found find_shape(std::string_view name, model::Dialect dialect) {
    auto special = [&](bool exact) -> Found {
        auto eq = [&](std::string_view k) { return exact ? name == k : iequals(name, k); };
        if (eq("Discrete")) return {nullptr, Special::discrete, Family::fuzzylite};
        if (eq("Constant")) return {nullptr, Special::constant, Family::fuzzylite};
        if (eq("Linear")) return {nullptr, Special::linear, Family::fuzzylite};
        return {};
    };
    // fuzzylite class names are case-sensitive and win outside the jFuzzyLogic dialect, which
    // matters only for `Cosine center width` versus jFuzzyLogic's `COSINE w c`.
    if (dialect != model::Dialect::jfuzzylogic) {
        for (const auto& s : specs)
            if (s.family == Family::fuzzylite && s.name == name) return {&s, Special::none, s.family};
        if (auto f = special(true); f.special != Special::none) return f;
    }
    for (const auto& s : specs)
        if (s.family == Family::jfl && iequals(s.name, name)) return {&s, Special::none, s.family};
    if (iequals(name, "SINGLETONS")) return {nullptr, Special::singletons, Family::jfl};
    for (const auto& s : specs)
        if (s.family == Family::matlab && iequals(s.name, name)) return {&s, Special::none, s.family};
    if (iequals(name, "linzmf")) return {nullptr, Special::linzmf, Family::matlab};
    for (const auto& s : specs)
        if (s.family == Family::fuzzylite && iequals(s.name, name)) return {&s, Special::none, s.family};
    if (auto f = special(false); f.special != Special::none) return f;
    return {};
}

std::vector<std::string> shape_names() {
    std::vector<std::string> out;
    for (const auto& s : specs) out.emplace_back(s.name);
    for (std::string_view n : {"Discrete", "Constant", "Linear", "SINGLETONS", "linzmf", "constant", "linear"})
        out.emplace_back(n);
    return out;
}

/// Struct field names, for messages.
std::array<std::string_view, 4> field_names(const Membership& m) {
    return std::visit(
        [](const auto& s) -> std::array<std::string_view, 4> {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle>) return {"a", "b", "c", ""};
            else if constexpr (std::is_same_v<T, model::Trapezoid>) return {"a", "b", "c", "d"};
            else if constexpr (std::is_same_v<T, model::Rectangle> || std::is_same_v<T, model::Ramp> ||
                               std::is_same_v<T, model::SShape> || std::is_same_v<T, model::ZShape>)
                return {"start", "end", "", ""};
            else if constexpr (std::is_same_v<T, model::Gaussian>) return {"mean", "standard deviation", "", ""};
            else if constexpr (std::is_same_v<T, model::Gauss2> || std::is_same_v<T, model::GaussianProduct>)
                return {"first mean", "first standard deviation", "second mean", "second standard deviation"};
            else if constexpr (std::is_same_v<T, model::Bell>) return {"center", "width", "slope", ""};
            else if constexpr (std::is_same_v<T, model::Cosine> || std::is_same_v<T, model::Spike>)
                return {"center", "width", "", ""};
            else if constexpr (std::is_same_v<T, model::Sigmoid>) return {"inflection", "slope", "", ""};
            else if constexpr (std::is_same_v<T, model::SigmoidDifference> ||
                               std::is_same_v<T, model::SigmoidProduct>)
                return {"left", "rising", "falling", "right"};
            else if constexpr (std::is_same_v<T, model::PiShape>)
                return {"bottom left", "top left", "top right", "bottom right"};
            else if constexpr (std::is_same_v<T, model::Binary>) return {"start", "direction", "", ""};
            else if constexpr (std::is_same_v<T, model::Concave>) return {"inflection", "end", "", ""};
            else return {"", "", "", ""};
        },
        m);
}

/// Per struct field: where it was written, and whether it is bound to a variable.
struct FieldInfo {
    std::array<SourceSpan, 4> span{};
    std::array<bool, 4> bound{};
    std::uint8_t count = 0;
};

/// The fields of `m` that must be non-decreasing, and those that must be positive.
struct Constraints {
    std::vector<std::uint8_t> ordered;
    std::vector<std::uint8_t> positive;
    int infinite_ok = -1; ///< a field allowed to be ±inf
};

Constraints constraints_of(const Membership& m) {
    return std::visit(
        [](const auto& s) -> Constraints {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle>) return {{0, 1, 2}, {}, -1};
            else if constexpr (std::is_same_v<T, model::Trapezoid> || std::is_same_v<T, model::PiShape>)
                return {{0, 1, 2, 3}, {}, -1};
            else if constexpr (std::is_same_v<T, model::Rectangle> || std::is_same_v<T, model::SShape> ||
                               std::is_same_v<T, model::ZShape>)
                return {{0, 1}, {}, -1};
            else if constexpr (std::is_same_v<T, model::Gaussian>) return {{}, {1}, -1};
            else if constexpr (std::is_same_v<T, model::Gauss2> || std::is_same_v<T, model::GaussianProduct>)
                return {{}, {1, 3}, -1};
            else if constexpr (std::is_same_v<T, model::Bell> || std::is_same_v<T, model::Cosine> ||
                               std::is_same_v<T, model::Spike>)
                return {{}, {1}, -1};
            else if constexpr (std::is_same_v<T, model::Binary>) return {{}, {}, 1};
            else return {};
        },
        m);
}


bool validate_fields(Context& cx, std::string_view shape, const Membership& m, const Fields& f,
                     const FieldInfo& info) {
    bool ok = true;
    const auto names = field_names(m);
    const Constraints c = constraints_of(m);
    for (std::uint8_t i = 0; i < info.count; ++i) {
        if (info.bound[i]) continue;
        const double v = f[i];
        if (std::isnan(v) || (std::isinf(v) && c.infinite_ok != i)) {
            cx.error(DiagId::invalid_parameter, info.span[i],
                     fmt::format("the {} of '{}' must be a finite number, not {}", names[i], shape, number_text(v)));
            ok = false;
        }
    }
    if (!ok) return false;
    for (std::uint8_t i : c.positive) {
        if (!info.bound[i] && !(f[i] > 0)) {
            cx.error(DiagId::invalid_parameter, info.span[i],
                     fmt::format("the {} of '{}' must be greater than 0, not {}", names[i], shape, number_text(f[i])));
            ok = false;
        }
    }
    // Each ordered field must not be smaller than the closest earlier numeric one.
    for (std::size_t k = 1; k < c.ordered.size(); ++k) {
        const std::uint8_t i = c.ordered[k];
        if (info.bound[i]) continue;
        for (std::size_t j = k; j-- > 0;) {
            const std::uint8_t p = c.ordered[j];
            if (info.bound[p]) continue;
            if (f[i] < f[p]) {
                std::string order;
                for (std::size_t q = 0; q < c.ordered.size(); ++q) {
                    if (q) order += " <= ";
                    order += names[c.ordered[q]];
                }
                Diagnostic d = make_diagnostic(
                    DiagId::parameters_out_of_order, info.span[i],
                    fmt::format("parameters of '{}' out of order: {} {} is less than {} {} (need {})", shape,
                                names[i], number_text(f[i]), names[p], number_text(f[p]), order));
                d.notes.push_back({info.span[p], fmt::format("{} is {} here", names[p], number_text(f[p]))});
                cx.report(std::move(d));
                ok = false;
            }
            break;
        }
    }
    return ok;
}

struct TermBuilder {
    Context& cx;
    EngineState& state;
    const syntax::TermDecl& decl;
    const model::Variable& owner;
    model::Term term;
    bool ok = true;

    /// Resolves an atom: its number, or a binding at `slot`. Returns the value (NaN if bound).
    double atom(const syntax::Atom& a, std::uint32_t slot, bool& bound) {
        bound = false;
        if (a.number) return a.negated ? -a.number->value : a.number->value;
        if (!a.name) {
            ok = false;
            return std::nan("");
        }
        const model::VariableId id = state.find_id(a.name->text);
        if (id == model::VariableId::none) {
            cx.unknown_name(DiagId::unknown_variable, a.name->span,
                            fmt::format("unknown variable '{}' in term '{}'", a.name->text, decl.name.text),
                            a.name->text, state.variable_names(),
                            [&](const std::string& n) { return state.declaration_of(n); });
            ok = false;
            return std::nan("");
        }
        state.info[index(id)].used_in_rules = true;
        term.bindings.push_back({slot, id, a.negated});
        bound = true;
        return std::nan("");
    }

    void wrong_count(std::string_view shape, std::size_t got, std::string expected, SourceSpan span) {
        cx.error(DiagId::wrong_parameter_count, span,
                 fmt::format("'{}' takes {}, got {}", shape, expected, got));
        ok = false;
    }

    void check_degree(double y, SourceSpan span, std::string_view what) {
        if (std::isnan(y) || y < 0 || y > 1) {
            cx.error(DiagId::degree_out_of_range, span,
                     fmt::format("{} {} is outside [0, 1]", what, number_text(y)));
            ok = false;
        }
    }

    void check_limit(std::size_t n, SourceSpan span) {
        if (n > cx.options().max_points_per_term) {
            cx.error(DiagId::too_many_items, span,
                     fmt::format("term '{}' of '{}' has {} points, more than the limit of {}", decl.name.text,
                                 owner.name, n, cx.options().max_points_per_term));
            ok = false;
        }
    }

    /// x/y pairs, as points or singletons: ascending x (when `ascending`) and degrees in [0, 1].
    void pairs(const std::vector<const syntax::Atom*>& xs, const std::vector<const syntax::Atom*>& ys,
               std::vector<double>& x_out, std::vector<double>& y_out, bool ascending) {
        double last_x = -std::numeric_limits<double>::infinity();
        SourceSpan last_span;
        bool have_last = false;
        for (std::size_t i = 0; i < xs.size(); ++i) {
            bool bx = false, by = false;
            const double x = atom(*xs[i], static_cast<std::uint32_t>(2 * i), bx);
            const double y = atom(*ys[i], static_cast<std::uint32_t>(2 * i + 1), by);
            if (!bx && !std::isfinite(x)) {
                cx.error(DiagId::invalid_parameter, xs[i]->span,
                         fmt::format("point x must be a finite number, not {}", number_text(x)));
                ok = false;
            } else if (!bx && ascending && have_last && x < last_x) {
                Diagnostic d = make_diagnostic(
                    DiagId::points_not_ascending, xs[i]->span,
                    fmt::format("points of term '{}' not ascending in x: {} comes after {}", decl.name.text,
                                number_text(x), number_text(last_x)));
                d.notes.push_back({last_span, "the previous point is here"});
                cx.report(std::move(d));
                ok = false;
            }
            if (!bx && std::isfinite(x)) {
                last_x = x;
                last_span = xs[i]->span;
                have_last = true;
            }
            if (!by) check_degree(y, ys[i]->span, "membership degree");
            x_out.push_back(x);
            y_out.push_back(y);
        }
    }

    void height_param(const syntax::Atom& a) {
        if (!a.number) {
            cx.error(DiagId::invalid_parameter, a.span, "the height of a term must be a number");
            ok = false;
            return;
        }
        const double h = a.negated ? -a.number->value : a.number->value;
        check_degree(h, a.span, "height");
        term.height = h;
    }

    /// The x and y of (x, y) points (a points body, or SINGLETONS), checked by pairs().
    template <class Shape>
    Shape from_points(const std::vector<syntax::Point>& points, bool ascending) {
        check_limit(points.size(), decl.span);
        std::vector<const syntax::Atom*> xs, ys;
        for (const auto& p : points) {
            xs.push_back(&p.x);
            ys.push_back(&p.y);
        }
        Shape shape;
        pairs(xs, ys, shape.x, shape.y, ascending);
        return shape;
    }

    void points(const syntax::PointsBody& body) {
        model::Points pts = from_points<model::Points>(body.points, true);
        if (body.points.empty()) {
            cx.error(DiagId::wrong_parameter_count, decl.span, fmt::format("term '{}' has no points", decl.name.text));
            ok = false;
        }
        term.shape = std::move(pts);
    }

    void singleton(const syntax::SingletonBody& body) {
        bool bound = false;
        const double x = atom(body.value, 0, bound);
        if (!bound && !std::isfinite(x)) {
            cx.error(DiagId::invalid_parameter, body.value.span,
                     fmt::format("singleton '{}' must be a finite number, not {}", decl.name.text, number_text(x)));
            ok = false;
        }
        // fuzzylite reads `TERM t := 5;` as a Constant; IEC and jFuzzyLogic as a singleton.
        if (cx.dialect() == model::Dialect::fuzzylite && !bound) term.shape = model::Constant{x};
        else term.shape = model::Singleton{x};
    }

    void shape(const syntax::ShapeBody& body) {
        const std::string& kind = body.kind.text;
        const Found found = find_shape(kind, cx.dialect());
        SourceSpan all = body.kind.span;
        for (const auto& p : body.params) all = all.merge(p.span);
        for (const auto& p : body.points) all = all.merge(p.span);
        if (!found.spec && found.special == Special::none) {
            cx.unknown_name(DiagId::unknown_shape, body.kind.span, fmt::format("unknown shape '{}'", kind), kind,
                            shape_names(), [](const std::string&) { return SourceSpan{}; });
            ok = false;
            return;
        }
        if (found.special == Special::singletons) {
            if (!body.params.empty()) {
                wrong_count(kind, body.params.size(), "(x, y) points, not plain numbers", body.params.front().span);
                return;
            }
            term.shape = from_points<model::Singletons>(body.points, false);
            return;
        }
        if (!body.points.empty()) {
            cx.error(DiagId::wrong_parameter_count, body.points.front().span,
                     fmt::format("'{}' takes numbers, not (x, y) points", kind));
            ok = false;
            return;
        }
        const std::size_t n = body.params.size();
        if (found.special == Special::discrete) {
            const bool height = n % 2 == 1;
            const std::size_t pairs_n = n / 2;
            if (pairs_n == 0) {
                wrong_count(kind, n, "pairs of x y values (and an optional height)", all);
                return;
            }
            check_limit(pairs_n, decl.span);
            std::vector<const syntax::Atom*> xs, ys;
            for (std::size_t i = 0; i < pairs_n; ++i) {
                xs.push_back(&body.params[2 * i]);
                ys.push_back(&body.params[2 * i + 1]);
            }
            model::Points pts;
            pairs(xs, ys, pts.x, pts.y, true);
            term.shape = std::move(pts);
            if (height) height_param(body.params.back());
            return;
        }
        if (found.special == Special::constant) {
            if (n != 1) {
                wrong_count(kind, n, "1 parameter", all);
                return;
            }
            bool bound = false;
            const double v = atom(body.params[0], 0, bound);
            if (!bound && !std::isfinite(v)) {
                cx.error(DiagId::invalid_parameter, body.params[0].span,
                         fmt::format("a constant must be a finite number, not {}", number_text(v)));
                ok = false;
            }
            term.shape = model::Constant{v};
            return;
        }
        if (found.special == Special::linear) {
            const std::size_t inputs = state.engine.inputs.size();
            if (n != inputs && n != inputs + 1) {
                wrong_count(kind, n,
                            fmt::format("one coefficient per input variable ({}) and an optional constant", inputs),
                            all);
                return;
            }
            model::Linear lin;
            lin.inputs = state.engine.inputs;
            lin.constant = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                const auto& a = body.params[i];
                if (!a.number) {
                    cx.error(DiagId::invalid_parameter, a.span, "a coefficient of 'Linear' must be a number");
                    ok = false;
                    continue;
                }
                const double v = a.negated ? -a.number->value : a.number->value;
                if (!std::isfinite(v)) {
                    cx.error(DiagId::invalid_parameter, a.span,
                             fmt::format("a coefficient of 'Linear' must be a finite number, not {}", number_text(v)));
                    ok = false;
                }
                if (i < inputs) lin.coefficients.push_back(v);
                else lin.constant = v;
            }
            for (auto id : lin.inputs) state.info[index(id)].used_in_rules = true;
            term.shape = std::move(lin);
            return;
        }
        // Fixed-arity shapes (linzmf is linsmf with its two points swapped).
        static const ShapeSpec linzmf{"linzmf", Family::matlab, 2, {1, 0, 2, 3}, ones, make_ramp};
        const ShapeSpec& spec = found.spec ? *found.spec : linzmf;
        const bool height_allowed = spec.family == Family::fuzzylite;
        if (n != spec.count && !(height_allowed && n == spec.count + 1u)) {
            std::string expected = fmt::format("{} parameter{}", spec.count, spec.count == 1 ? "" : "s");
            if (height_allowed) expected += fmt::format(" (or {} with a height)", spec.count + 1);
            SourceSpan where = all;
            if (n > spec.count) {
                where = body.params[spec.count + (height_allowed ? 1 : 0)].span.merge(body.params.back().span);
            }
            wrong_count(kind, n, expected, where);
            return;
        }
        Fields fields{0, 0, 0, 0};
        FieldInfo info;
        info.count = spec.count;
        for (std::size_t i = 0; i < spec.count; ++i) {
            const std::uint8_t f = spec.field[i];
            bool bound = false;
            const double v = atom(body.params[i], f, bound);
            if (bound && spec.scale[i] != 1.0) {
                cx.error(DiagId::invalid_parameter, body.params[i].span,
                         fmt::format("this parameter of '{}' cannot be a variable", kind));
                ok = false;
            }
            fields[f] = v * spec.scale[i];
            info.span[f] = body.params[i].span;
            info.bound[f] = bound;
        }
        if (n == spec.count + 1u) height_param(body.params.back());
        term.shape = spec.make(fields);
        if (!validate_fields(cx, kind, term.shape, fields, info)) ok = false;
    }

    bool compile_expr(const syntax::Expr& e, model::Expression& out);
    void function(const syntax::Expr& e, std::string text) {
        model::Expression expr;
        expr.text = std::move(text);
        if (!compile_expr(e, expr)) ok = false;
        term.shape = model::Function{std::move(expr)};
    }

    void expression(const syntax::ExpressionBody& body);
};

using Op = model::Expression::Op;

struct FunctionSpec {
    std::string_view name;
    Op op;
    std::uint8_t arity;
};

constexpr std::array<FunctionSpec, 25> functions{{
    {"exp", Op::exp, 1},     {"ln", Op::ln, 1},       {"log10", Op::log10, 1}, {"sin", Op::sin, 1},
    {"cos", Op::cos, 1},     {"tan", Op::tan, 1},     {"asin", Op::asin, 1},   {"acos", Op::acos, 1},
    {"atan", Op::atan, 1},   {"sinh", Op::sinh, 1},   {"cosh", Op::cosh, 1},   {"tanh", Op::tanh, 1},
    {"sqrt", Op::sqrt, 1},   {"abs", Op::abs, 1},     {"fabs", Op::abs, 1},    {"floor", Op::floor, 1},
    {"ceil", Op::ceil, 1},   {"round", Op::round, 1}, {"pow", Op::pow, 2},     {"atan2", Op::atan2, 2},
    {"fmod", Op::fmod, 2},   {"min", Op::min, 2},     {"max", Op::max, 2},     {"log", Op::ln, 1},
    {"mod", Op::fmod, 2},
}};

bool TermBuilder::compile_expr(const syntax::Expr& e, model::Expression& out) {
    using K = syntax::Expr::Kind;
    auto push = [&](Op op, double value = 0.0, model::VariableId v = model::VariableId::none) {
        out.tape.push_back({op, value, v});
    };
    switch (e.kind) {
    case K::number: push(Op::number, e.value); return true;
    case K::name: {
        const model::VariableId id = state.find_id(e.name);
        if (id != model::VariableId::none) {
            state.info[index(id)].used_in_rules = true;
            push(Op::variable, 0.0, id);
            return true;
        }
        if (e.name == "x") {
            push(Op::argument);
            return true;
        }
        if (iequals(e.name, "pi")) {
            push(Op::number, 3.14159265358979323846);
            return true;
        }
        if (e.name == "e") {
            push(Op::number, 2.71828182845904523536);
            return true;
        }
        const SourceSpan span = e.name_span.is_valid() ? e.name_span : e.span;
        cx.unknown_name(DiagId::unknown_variable, span,
                        fmt::format("unknown variable '{}' in term '{}'", e.name, decl.name.text), e.name,
                        state.variable_names(), [&](const std::string& n) { return state.declaration_of(n); });
        return false;
    }
    case K::negate:
        if (e.args.size() != 1) return false;
        if (!compile_expr(e.args[0], out)) return false;
        push(Op::negate);
        return true;
    case K::add: case K::subtract: case K::multiply: case K::divide: case K::power: case K::modulo: {
        if (e.args.size() != 2) return false;
        const bool a = compile_expr(e.args[0], out);
        const bool b = compile_expr(e.args[1], out);
        if (!a || !b) return false;
        static constexpr std::array<Op, 6> ops{Op::add, Op::subtract, Op::multiply, Op::divide, Op::power, Op::modulo};
        push(ops[static_cast<std::size_t>(e.kind) - static_cast<std::size_t>(K::add)]);
        return true;
    }
    case K::call: {
        std::string name = to_lower(e.name);
        // jFuzzyLogic's LOG is the decimal logarithm; fuzzylite's and C's log is natural.
        const FunctionSpec* spec = nullptr;
        if (name == "log" && cx.dialect() == model::Dialect::jfuzzylogic) name = "log10";
        for (const auto& f : functions)
            if (f.name == name) spec = &f;
        const SourceSpan span = e.name_span.is_valid() ? e.name_span : e.span;
        if (!spec) {
            std::vector<std::string> names;
            for (const auto& f : functions) names.emplace_back(f.name);
            cx.unknown_name(DiagId::unknown_function, span, fmt::format("unknown function '{}'", e.name), e.name,
                            names, [](const std::string&) { return SourceSpan{}; });
            for (const auto& arg : e.args) compile_expr(arg, out); // report errors inside too
            return false;
        }
        if (e.args.size() != spec->arity) {
            cx.error(DiagId::wrong_parameter_count, e.span,
                     fmt::format("function '{}' takes {} argument{}, got {}", e.name, spec->arity,
                                 spec->arity == 1 ? "" : "s", e.args.size()));
            return false;
        }
        bool good = true;
        for (const auto& arg : e.args) good = compile_expr(arg, out) && good;
        if (good) push(spec->op);
        return good;
    }
    }
    return false;
}

/// Σ coefficient·variable + constant, when the expression is linear in variables.
struct LinearForm {
    std::map<std::uint32_t, double> coefficients;
    double constant = 0.0;
    [[nodiscard]] bool is_constant() const { return coefficients.empty(); }
};

std::optional<LinearForm> linear_form(const syntax::Expr& e, const EngineState& state) {
    using K = syntax::Expr::Kind;
    switch (e.kind) {
    case K::number: return LinearForm{{}, e.value};
    case K::name: {
        const model::VariableId id = state.find_id(e.name);
        if (id == model::VariableId::none) return std::nullopt;
        return LinearForm{{{index(id), 1.0}}, 0.0};
    }
    case K::negate: {
        if (e.args.size() != 1) return std::nullopt;
        auto a = linear_form(e.args[0], state);
        if (!a) return std::nullopt;
        for (auto& [k, c] : a->coefficients) c = -c;
        a->constant = -a->constant;
        return a;
    }
    case K::add: case K::subtract: {
        if (e.args.size() != 2) return std::nullopt;
        auto a = linear_form(e.args[0], state);
        auto b = linear_form(e.args[1], state);
        if (!a || !b) return std::nullopt;
        const double sign = e.kind == K::add ? 1.0 : -1.0;
        for (const auto& [k, c] : b->coefficients) a->coefficients[k] += sign * c;
        a->constant += sign * b->constant;
        return a;
    }
    case K::multiply: {
        if (e.args.size() != 2) return std::nullopt;
        auto a = linear_form(e.args[0], state);
        auto b = linear_form(e.args[1], state);
        if (!a || !b) return std::nullopt;
        if (!a->is_constant() && !b->is_constant()) return std::nullopt;
        if (a->is_constant()) std::swap(a, b);
        const double k = b->constant;
        for (auto& [v, c] : a->coefficients) c *= k;
        a->constant *= k;
        return a;
    }
    case K::divide: {
        if (e.args.size() != 2) return std::nullopt;
        auto a = linear_form(e.args[0], state);
        auto b = linear_form(e.args[1], state);
        if (!a || !b || !b->is_constant() || b->constant == 0.0) return std::nullopt;
        for (auto& [v, c] : a->coefficients) c /= b->constant;
        a->constant /= b->constant;
        return a;
    }
    default: return std::nullopt;
    }
}

void TermBuilder::expression(const syntax::ExpressionBody& body) {
    std::string text = expression_text(body.expr);
    model::Expression expr;
    expr.text = text;
    if (!compile_expr(body.expr, expr)) {
        ok = false;
        term.shape = model::Function{std::move(expr)};
        return;
    }
    if (auto lin = linear_form(body.expr, state)) {
        model::Linear out;
        out.constant = lin->constant;
        for (const auto& [v, c] : lin->coefficients) {
            out.inputs.push_back(static_cast<model::VariableId>(v));
            out.coefficients.push_back(c);
        }
        if (!std::isfinite(out.constant) ||
            std::any_of(out.coefficients.begin(), out.coefficients.end(), [](double c) { return !std::isfinite(c); })) {
            cx.error(DiagId::invalid_parameter, body.expr.span,
                     fmt::format("term '{}' has a coefficient that is not a finite number", decl.name.text));
            ok = false;
        }
        term.shape = std::move(out);
        return;
    }
    term.shape = model::Function{std::move(expr)};
}

int precedence(syntax::Expr::Kind k) {
    using K = syntax::Expr::Kind;
    switch (k) {
    case K::add: case K::subtract: return 1;
    case K::multiply: case K::divide: case K::modulo: return 2;
    case K::negate: return 3;
    case K::power: return 4;
    default: return 5;
    }
}

void print(const syntax::Expr& e, std::string& out) {
    using K = syntax::Expr::Kind;
    auto child = [&](const syntax::Expr& c, bool right) {
        const bool paren = precedence(c.kind) < precedence(e.kind) ||
                           (right && precedence(c.kind) == precedence(e.kind) && e.kind != K::negate);
        if (paren) out += '(';
        print(c, out);
        if (paren) out += ')';
    };
    switch (e.kind) {
    case K::number: out += number_text(e.value); return;
    case K::name: out += e.name; return;
    case K::negate:
        out += '-';
        if (!e.args.empty()) child(e.args[0], false);
        return;
    case K::call:
        out += e.name;
        out += '(';
        for (std::size_t i = 0; i < e.args.size(); ++i) {
            if (i) out += ", ";
            print(e.args[i], out);
        }
        out += ')';
        return;
    default: {
        if (e.args.size() != 2) return;
        static constexpr std::array<std::string_view, 6> ops{" + ", " - ", " * ", " / ", " ^ ", " % "};
        child(e.args[0], false);
        out += ops[static_cast<std::size_t>(e.kind) - static_cast<std::size_t>(K::add)];
        child(e.args[1], true);
    }
    }
}

} // namespace

std::string expression_text(const syntax::Expr& expr) {
    std::string out;
    print(expr, out);
    return out;
}

std::optional<model::Term> build_term(Context& context, EngineState& state, const syntax::TermDecl& decl,
                                      const model::Variable& owner) {
    TermBuilder b{context, state, decl, owner, {}, true};
    b.term.name = decl.name.text;
    b.term.span = decl.span;
    b.term.name_span = decl.name.span;
    std::visit(
        [&](const auto& body) {
            using T = std::decay_t<decltype(body)>;
            if constexpr (std::is_same_v<T, syntax::PointsBody>) b.points(body);
            else if constexpr (std::is_same_v<T, syntax::SingletonBody>) b.singleton(body);
            else if constexpr (std::is_same_v<T, syntax::ShapeBody>) b.shape(body);
            else if constexpr (std::is_same_v<T, syntax::FunctionBody>) b.function(body.expr, body.text);
            else b.expression(body);
        },
        decl.body);
    if (!b.ok) return std::nullopt;
    return std::move(b.term);
}

std::optional<std::pair<double, double>> term_universe(const model::Term& term) {
    if (!term.bindings.empty()) return std::nullopt;
    using P = std::pair<double, double>;
    auto span2 = [](double a, double b) -> P { return {std::min(a, b), std::max(a, b)}; };
    auto sig = [](double t, double g) -> P {
        const double w = 9.0 / std::abs(g);
        return {t - w, t + w};
    };
    auto join = [](P a, P b) -> P { return {std::min(a.first, b.first), std::max(a.second, b.second)}; };
    std::optional<P> out = std::visit(
        [&](const auto& s) -> std::optional<P> {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle>) return span2(s.a, s.c);
            else if constexpr (std::is_same_v<T, model::Trapezoid>) return span2(s.a, s.d);
            else if constexpr (std::is_same_v<T, model::Rectangle> || std::is_same_v<T, model::Ramp> ||
                               std::is_same_v<T, model::SShape> || std::is_same_v<T, model::ZShape>)
                return span2(s.start, s.end);
            else if constexpr (std::is_same_v<T, model::Points> || std::is_same_v<T, model::Singletons>) {
                if (s.x.empty()) return std::nullopt;
                auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
                return P{*lo, *hi};
            } else if constexpr (std::is_same_v<T, model::Singleton>) return P{s.x, s.x};
            else if constexpr (std::is_same_v<T, model::Gaussian>) return P{s.mean - 4 * s.sd, s.mean + 4 * s.sd};
            else if constexpr (std::is_same_v<T, model::Gauss2> || std::is_same_v<T, model::GaussianProduct>)
                return join(P{s.mean_a - 4 * s.sd_a, s.mean_a + 4 * s.sd_a}, P{s.mean_b - 4 * s.sd_b, s.mean_b + 4 * s.sd_b});
            else if constexpr (std::is_same_v<T, model::Bell>) {
                const double w = std::abs(s.width) * std::pow(999.0, 1.0 / (2.0 * s.slope));
                return P{s.center - w, s.center + w};
            } else if constexpr (std::is_same_v<T, model::Cosine>) return P{s.center - s.width / 2, s.center + s.width / 2};
            else if constexpr (std::is_same_v<T, model::Sigmoid>) return sig(s.inflection, s.slope);
            else if constexpr (std::is_same_v<T, model::SigmoidDifference> || std::is_same_v<T, model::SigmoidProduct>)
                return join(sig(s.left, s.rising), sig(s.right, s.falling));
            else if constexpr (std::is_same_v<T, model::PiShape>) return span2(s.bottom_left, s.bottom_right);
            else if constexpr (std::is_same_v<T, model::Spike>) return P{s.center - s.width, s.center + s.width};
            else if constexpr (std::is_same_v<T, model::Binary>) return P{s.start, s.start};
            else if constexpr (std::is_same_v<T, model::Concave>) return span2(s.inflection, s.end);
            else return std::nullopt;
        },
        term.shape);
    if (out && std::isfinite(out->first) && std::isfinite(out->second)) return out;
    return std::nullopt;
}

} // namespace fuzzy::semantic::detail
