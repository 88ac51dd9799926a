// SPDX-License-Identifier: MIT
#include "eval/defuzzify.hpp"
#include "eval/defuzzify_pl.hpp"
#include "eval/max_tracker.hpp"

#include "eval/defuzzify_curved.hpp"
#include "eval/membership.hpp"
#include "eval/norms.hpp"
#include "eval/quadrature.hpp"
#include "eval/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <variant>

namespace fuzzy::eval {
namespace {

using model::Defuzzifier;
using model::SNorm;
using model::TNorm;
using detail::MaxTracker;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
/// Below this a curved shape is treated as 0 (its tails are cut there and the cut is a breakpoint).
constexpr double negligible = 1e-17;
/// Gaussian tail cut: exp(−c²/2) = 1e-17.
const double gauss_cut = std::sqrt(2.0 * std::log(1.0 / negligible));

// ---------------------------------------------------------------------------------------------
// Per-shape facts: breakpoints (kinks, tail cuts, helpful splits) and effective support.

bool zero_measure(const model::Membership& m) noexcept {
    return std::holds_alternative<model::Singleton>(m) || std::holds_alternative<model::Singletons>(m) ||
           std::holds_alternative<model::Linear>(m);
}

/// Shapes that are straight segments between their breakpoints.
bool linear_pieces(const model::Membership& m) noexcept {
    return std::holds_alternative<model::Triangle>(m) || std::holds_alternative<model::Trapezoid>(m) ||
           std::holds_alternative<model::Rectangle>(m) || std::holds_alternative<model::Ramp>(m) ||
           std::holds_alternative<model::Points>(m) || std::holds_alternative<model::Binary>(m) ||
           std::holds_alternative<model::Constant>(m) || zero_measure(m);
}

constexpr std::size_t function_splits = 15;

std::size_t kink_capacity(const model::Membership& m) noexcept {
    return std::visit(
        [](const auto& s) -> std::size_t {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle>) return 3;
            else if constexpr (std::is_same_v<T, model::Trapezoid>) return 4;
            else if constexpr (std::is_same_v<T, model::Rectangle> || std::is_same_v<T, model::Ramp>) return 2;
            else if constexpr (std::is_same_v<T, model::Points>) return s.x.size();
            else if constexpr (std::is_same_v<T, model::Binary>) return 1;
            else if constexpr (std::is_same_v<T, model::Gaussian>) return 7;
            else if constexpr (std::is_same_v<T, model::GaussianProduct> || std::is_same_v<T, model::Gauss2>) return 8;
            else if constexpr (std::is_same_v<T, model::Bell>) return 9;
            else if constexpr (std::is_same_v<T, model::Cosine>) return 5;
            else if constexpr (std::is_same_v<T, model::Sigmoid>) return 5;
            else if constexpr (std::is_same_v<T, model::SigmoidDifference> ||
                               std::is_same_v<T, model::SigmoidProduct>) return 11;
            else if constexpr (std::is_same_v<T, model::PiShape>) return 6;
            else if constexpr (std::is_same_v<T, model::SShape> || std::is_same_v<T, model::ZShape>) return 3;
            else if constexpr (std::is_same_v<T, model::Spike>) return 7;
            else if constexpr (std::is_same_v<T, model::Concave>) return 5;
            else if constexpr (std::is_same_v<T, model::Function>) return function_splits;
            else return 0;
        },
        m);
}

/// Writes the shape's breakpoints (any order, possibly outside the range) to `out`; returns
/// how many (≤ kink_capacity).
std::size_t kinks(const model::Membership& m, double low, double high, double* out) noexcept {
    std::size_t n = 0;
    const auto put = [&](double x) { if (std::isfinite(x)) out[n++] = x; };
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle>) { put(s.a); put(s.b); put(s.c); }
            else if constexpr (std::is_same_v<T, model::Trapezoid>) { put(s.a); put(s.b); put(s.c); put(s.d); }
            else if constexpr (std::is_same_v<T, model::Rectangle>) { put(s.start); put(s.end); }
            else if constexpr (std::is_same_v<T, model::Ramp>) { put(s.start); put(s.end); }
            else if constexpr (std::is_same_v<T, model::Points>) { for (double x : s.x) put(x); }
            else if constexpr (std::is_same_v<T, model::Binary>) { put(s.start); }
            else if constexpr (std::is_same_v<T, model::Gaussian>) {
                const double sd = std::abs(s.sd);
                put(s.mean);
                put(s.mean - gauss_cut * sd);
                put(s.mean + gauss_cut * sd);
            } else if constexpr (std::is_same_v<T, model::GaussianProduct> || std::is_same_v<T, model::Gauss2>) {
                put(s.mean_a); put(s.mean_b);
                for (double k : {2.0, gauss_cut}) {
                    put(s.mean_a - k * std::abs(s.sd_a));
                    put(s.mean_b + k * std::abs(s.sd_b));
                }
            } else if constexpr (std::is_same_v<T, model::Bell>) {
                const double w = std::abs(s.width);
                put(s.center);
                put(s.center - 4.0 * w);
                put(s.center + 4.0 * w);
            } else if constexpr (std::is_same_v<T, model::Cosine>) {
                put(s.center); put(s.center - 0.5 * s.width); put(s.center + 0.5 * s.width);
                put(s.center - 0.25 * s.width); put(s.center + 0.25 * s.width);
            } else if constexpr (std::is_same_v<T, model::Sigmoid>) {
                put(s.inflection);
                if (s.slope != 0.0) {
                    const double k = 1.0 / std::abs(s.slope);
                    put(s.inflection - 3.0 * k); put(s.inflection + 3.0 * k);
                    put(s.inflection - 39.0 * k); put(s.inflection + 39.0 * k);
                }
            } else if constexpr (std::is_same_v<T, model::SigmoidDifference> ||
                                 std::is_same_v<T, model::SigmoidProduct>) {
                put(s.left); put(s.right); put(0.5 * (s.left + s.right));
                if (s.rising != 0.0) {
                    const double k = 1.0 / std::abs(s.rising);
                    put(s.left - 3.0 * k); put(s.left + 3.0 * k); put(s.left - 39.0 * k); put(s.left + 39.0 * k);
                }
                if (s.falling != 0.0) {
                    const double k = 1.0 / std::abs(s.falling);
                    put(s.right - 3.0 * k); put(s.right + 3.0 * k); put(s.right - 39.0 * k); put(s.right + 39.0 * k);
                }
            } else if constexpr (std::is_same_v<T, model::PiShape>) {
                put(s.bottom_left); put(s.top_left); put(s.top_right); put(s.bottom_right);
                put(0.5 * (s.bottom_left + s.top_left)); put(0.5 * (s.top_right + s.bottom_right));
            } else if constexpr (std::is_same_v<T, model::SShape> || std::is_same_v<T, model::ZShape>) {
                put(s.start); put(s.end); put(0.5 * (s.start + s.end));
            } else if constexpr (std::is_same_v<T, model::Spike>) {
                const double w = std::abs(s.width) / 10.0; // decay length
                put(s.center);
                for (double k : {1.0, 4.0, 39.2}) { put(s.center - k * w); put(s.center + k * w); }
            } else if constexpr (std::is_same_v<T, model::Concave>) {
                const double d = std::abs(s.end - s.inflection);
                put(s.end);
                for (double k : {1.0, 4.0}) { put(s.end - k * d); put(s.end + k * d); }
            } else if constexpr (std::is_same_v<T, model::Function>) {
                for (std::size_t k = 1; k <= function_splits; ++k)
                    put(low + (high - low) * static_cast<double>(k) / (function_splits + 1));
            }
        },
        m);
    return n;
}

struct Support { double lo = -inf, hi = inf; };

/// Where μ may exceed `negligible` (curved tails are cut there; the cut is one of the kinks).
Support support(const model::Membership& m) noexcept {
    return std::visit(
        [](const auto& s) -> Support {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle>) return {s.a, s.c};
            else if constexpr (std::is_same_v<T, model::Trapezoid>) return {s.a, s.d};
            else if constexpr (std::is_same_v<T, model::Rectangle>) return {s.start, s.end};
            else if constexpr (std::is_same_v<T, model::Ramp>) {
                if (s.start < s.end) return {s.start, inf};
                if (s.start > s.end) return {-inf, s.start};
                return {0.0, 0.0};
            } else if constexpr (std::is_same_v<T, model::Points>) {
                if (s.x.empty() || s.y.size() < s.x.size()) return {};
                return {s.y.front() != 0.0 ? -inf : s.x.front(), s.y.back() != 0.0 ? inf : s.x.back()};
            } else if constexpr (std::is_same_v<T, model::Binary>) {
                if (s.direction > s.start) return {s.start, inf};
                if (s.direction < s.start) return {-inf, s.start};
                return {0.0, 0.0};
            } else if constexpr (std::is_same_v<T, model::Gaussian>) {
                const double sd = std::abs(s.sd);
                return {s.mean - gauss_cut * sd, s.mean + gauss_cut * sd};
            } else if constexpr (std::is_same_v<T, model::GaussianProduct>) {
                return {s.mean_a - gauss_cut * std::abs(s.sd_a), s.mean_b + gauss_cut * std::abs(s.sd_b)};
            } else if constexpr (std::is_same_v<T, model::Cosine>) {
                return {s.center - 0.5 * std::abs(s.width), s.center + 0.5 * std::abs(s.width)};
            } else if constexpr (std::is_same_v<T, model::PiShape>) {
                return {s.bottom_left, s.bottom_right};
            } else if constexpr (std::is_same_v<T, model::SShape>) {
                return {s.start, inf};
            } else if constexpr (std::is_same_v<T, model::ZShape>) {
                return {-inf, s.end};
            } else if constexpr (std::is_same_v<T, model::Spike>) {
                const double w = 39.2 * std::abs(s.width) / 10.0;
                return {s.center - w, s.center + w};
            } else if constexpr (std::is_same_v<T, model::Sigmoid>) {
                if (s.slope > 0.0) return {s.inflection - 39.0 / s.slope, inf};
                if (s.slope < 0.0) return {-inf, s.inflection - 39.0 / s.slope};
                return {};
            } else {
                return {};
            }
        },
        m);
}

/// Shapes with cut tails: μ is forced to 0 outside the support so the integrand is exactly
/// the one the breakpoints describe.
bool has_cut_tails(const model::Membership& m) noexcept {
    return std::holds_alternative<model::Gaussian>(m) || std::holds_alternative<model::GaussianProduct>(m) ||
           std::holds_alternative<model::Spike>(m) || std::holds_alternative<model::Sigmoid>(m);
}

/// Shapes monotonic between consecutive breakpoints of their own (their modes are breakpoints).
bool monotonic_on_pieces(const model::Membership& m) noexcept {
    if (const auto* g = std::get_if<model::GaussianProduct>(&m)) return g->mean_a <= g->mean_b;
    return !std::holds_alternative<model::SigmoidDifference>(m) &&
           !std::holds_alternative<model::SigmoidProduct>(m) && !std::holds_alternative<model::Function>(m);
}

// ---------------------------------------------------------------------------------------------
// The aggregate and its switch functions.

/// Accumulations whose fold is piecewise linear in linear arguments.
bool linear_accumulation(SNorm s) noexcept {
    return s == SNorm::maximum || s == SNorm::bounded_sum || s == SNorm::normalized_sum ||
           s == SNorm::nilpotent_maximum || s == SNorm::drastic_sum || s == SNorm::unbounded_sum;
}

bool linear_activation(TNorm t) noexcept {
    return t == TNorm::minimum || t == TNorm::product || t == TNorm::bounded_difference ||
           t == TNorm::drastic_product || t == TNorm::nilpotent_minimum;
}

constexpr std::size_t switches_per_item = 4;

// fuzzylite 6.0 compares with Op::isEq (|a − b| < 1e-6); its norms branch on those comparisons.
// The sampled mode uses these so that it reproduces fuzzylite even where a tail is below 1e-6.
constexpr double fl_eps = 1e-6;
bool fl_eq(double a, double b) noexcept { return a == b || std::abs(a - b) < fl_eps; }
bool fl_gt(double a, double b) noexcept { return !fl_eq(a, b) && a > b; }
bool fl_lt(double a, double b) noexcept { return !fl_eq(a, b) && a < b; }
bool fl_le(double a, double b) noexcept { return fl_eq(a, b) || a < b; }
bool fl_ge(double a, double b) noexcept { return fl_eq(a, b) || a > b; }

double fl_t_norm(TNorm n, double a, double b) noexcept {
    switch (n) {
    case TNorm::drastic_product: return fl_eq(std::max(a, b), 1.0) ? std::min(a, b) : 0.0;
    case TNorm::hamacher_product: return fl_eq(a + b, 0.0) ? 0.0 : a * b / (a + b - a * b);
    case TNorm::nilpotent_minimum: return fl_gt(a + b, 1.0) ? std::min(a, b) : 0.0;
    default: return t_norm(n, a, b);
    }
}

double fl_s_norm(SNorm n, double a, double b) noexcept {
    switch (n) {
    case SNorm::drastic_sum: return fl_eq(std::min(a, b), 0.0) ? std::max(a, b) : 1.0;
    case SNorm::hamacher_sum: return fl_eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case SNorm::nilpotent_maximum: return fl_lt(a + b, 1.0) ? std::max(a, b) : 1.0;
    default: return s_norm(n, a, b);
    }
}

struct Workspace {
    std::span<const Activated> terms;
    TNorm act = TNorm::minimum;
    SNorm acc = SNorm::maximum;
    std::span<const double> vars;
    std::span<double> stack;
    double* lo = nullptr;       // per term: support
    double* hi = nullptr;
    double* active = nullptr;   // indices (as doubles) of the terms active on the current interval
    std::size_t n_active = 0;
    double* sig_l = nullptr;    // switch signs at the left/right end of an interval
    double* sig_r = nullptr;
    double* f_l = nullptr;      // activated values at the two ends (for pruning under MAX)
    double* f_r = nullptr;
    double* kept = nullptr;     // the active terms that can reach the MAX envelope on a piece

    [[nodiscard]] const Activated& term(std::size_t j) const noexcept {
        return terms[static_cast<std::size_t>(active[j])];
    }

    [[nodiscard]] double value_of(std::size_t j, double x) const noexcept {
        const Activated& t = term(j);
        const std::size_t i = static_cast<std::size_t>(active[j]);
        if (x < lo[i] || x > hi[i]) return 0.0;
        return t.height * shapes::evaluate(*t.shape, x, vars, stack);
    }

    bool fuzzylite_norms = false; // sampled mode: fuzzylite's epsilon comparisons

    /// Only these operators branch on fuzzylite's 1e-6 comparisons; the others are the same.
    [[nodiscard]] bool fuzzylite_differs() const noexcept {
        return act == TNorm::drastic_product || act == TNorm::hamacher_product ||
               act == TNorm::nilpotent_minimum || acc == SNorm::drastic_sum ||
               acc == SNorm::hamacher_sum || acc == SNorm::nilpotent_maximum;
    }

    /// The aggregate at x (the active terms only).
    [[nodiscard]] double value(double x) const noexcept {
        double g = 0.0;
        if (fuzzylite_norms && fuzzylite_differs()) {
            // fuzzylite: Activated = implication(μ, degree); Aggregated folds from 0.
            for (std::size_t j = 0; j < n_active; ++j)
                g = fl_s_norm(acc, g, fl_t_norm(act, value_of(j, x), term(j).degree));
            return g;
        }
        // The common Mamdani pairs get their own loops (no operator dispatch per term).
        if (act == TNorm::minimum && acc == SNorm::maximum) {
            for (std::size_t j = 0; j < n_active; ++j) g = nan_max(g, nan_min(term(j).degree, value_of(j, x)));
            return g;
        }
        if (act == TNorm::product && acc == SNorm::maximum) {
            for (std::size_t j = 0; j < n_active; ++j) g = nan_max(g, term(j).degree * value_of(j, x));
            return g;
        }
        for (std::size_t j = 0; j < n_active; ++j)
            g = s_norm(acc, g, t_norm(act, term(j).degree, value_of(j, x)));
        return g;
    }

    [[nodiscard]] double activation_switch(std::size_t slot, double v, double d) const noexcept {
        switch (act) {
        case TNorm::minimum: return slot == 0 ? v - d : 0.0;
        case TNorm::bounded_difference: return slot == 0 ? v + d - 1.0 : 0.0;
        case TNorm::nilpotent_minimum: return slot == 0 ? v + d - 1.0 : v - d;
        default: return 0.0;
        }
    }

    [[nodiscard]] double fold_switch(std::size_t slot, double g, double f) const noexcept {
        switch (acc) {
        case SNorm::maximum: return slot == 2 ? g - f : 0.0;
        case SNorm::bounded_sum: case SNorm::normalized_sum: return slot == 2 ? g + f - 1.0 : 0.0;
        case SNorm::nilpotent_maximum: return slot == 2 ? g + f - 1.0 : g - f;
        default: return 0.0;
        }
    }

    /// Writes the switch values at x into `sig` (switches_per_item per active term: two for
    /// the activation, two for the accumulation step). A switch changes sign where the
    /// aggregate has a kink or a jump.
    void switches(double x, double* sig, double* f_out = nullptr) const noexcept {
        double g = 0.0;
        for (std::size_t j = 0; j < n_active; ++j) {
            const double d = term(j).degree;
            const double v = value_of(j, x);
            double* s = sig + switches_per_item * j;
            s[0] = activation_switch(0, v, d);
            s[1] = activation_switch(1, v, d);
            const double f = t_norm(act, d, v);
            if (f_out) f_out[j] = f;
            s[2] = fold_switch(2, g, f);
            s[3] = fold_switch(3, g, f);
            g = s_norm(acc, g, f);
        }
    }

    /// Under MAX, writes to `out` (which may be `active` itself: the order is kept) the active
    /// terms that can reach the envelope on an interval whose activated values just inside the
    /// ends are in f_l and f_r, and returns how many. Every term is monotonic there (its mode is
    /// a breakpoint), so a term whose larger end value is below another's smaller end value never
    /// reaches the envelope.
    [[nodiscard]] std::size_t reaching_envelope(double* out) const noexcept {
        double floor = -inf;
        for (std::size_t j = 0; j < n_active; ++j)
            if (monotonic_on_pieces(*term(j).shape)) floor = std::max(floor, std::min(f_l[j], f_r[j]));
        const double margin = 1e-12 * std::abs(floor);
        std::size_t n_kept = 0;
        for (std::size_t j = 0; j < n_active; ++j) {
            const bool below = monotonic_on_pieces(*term(j).shape) && std::max(f_l[j], f_r[j]) < floor - margin;
            if (!below) out[n_kept++] = active[j];
        }
        return n_kept;
    }

    /// One switch value (index k of the layout above) at x: an activation switch needs its own
    /// term only, an accumulation switch the fold up to its term.
    [[nodiscard]] double switch_value(std::size_t k, double x) const noexcept {
        const std::size_t j = k / switches_per_item, slot = k % switches_per_item;
        const double d = term(j).degree;
        const double v = value_of(j, x);
        if (slot < 2) return activation_switch(slot, v, d);
        double g = 0.0;
        for (std::size_t i = 0; i < j; ++i) g = s_norm(acc, g, t_norm(act, term(i).degree, value_of(i, x)));
        return fold_switch(slot, g, t_norm(act, d, v));
    }
};

/// Finds a root of s on [a, b] given s(a)·s(b) < 0 (Illinois variant of regula falsi; exact in
/// one step when s is linear).
template <class S>
double find_root(S&& s, double a, double b, double fa, double fb) noexcept {
    const double scale = std::abs(fa) + std::abs(fb);
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        double x = b - fb * (b - a) / (fb - fa);
        if (!(x > std::min(a, b) && x < std::max(a, b))) x = 0.5 * (a + b);
        const double fx = s(x);
        if (fx == 0.0 || std::abs(fx) <= 4e-16 * scale) return x;
        if ((fx > 0.0) == (fb > 0.0)) {
            b = x; fb = fx;
            if (side == -1) fa *= 0.5;
            side = -1;
        } else {
            a = b; fa = fb;
            b = x; fb = fx;
            if (side == +1) fa *= 0.5;
            side = +1;
        }
        if (std::abs(b - a) <= 1e-15 * std::max(std::abs(a), std::abs(b)) || std::abs(b - a) < 1e-300)
            return 0.5 * (a + b);
    }
    return 0.5 * (a + b);
}

// ---------------------------------------------------------------------------------------------
// Accumulators fed with the smooth pieces in increasing x.

/// What a consumer needs to know about a smooth piece [a, b].
enum class PieceKind { linear, polynomial, curved };

struct Moments {
    double area = 0.0;
    double moment = 0.0;
    double error = 0.0;
};

struct Integrator {
    const Workspace* ws;
    double tol_density; // absolute tolerance per unit length for ∫μ
    double moment_scale;
    std::uint32_t pieces = 0;
    bool exact = true;

    Moments gk15(double a, double b) const noexcept {
        return quadrature::gk15<Moments>([this](double x) { return ws->value(x); }, a, b, moment_scale);
    }

    /// Globally adaptive Gauss–Kronrod (QUADPACK's QAG strategy): the segment with the largest
    /// error estimate is bisected until the estimates sum below the tolerance. The number of
    /// segments is bounded, so no integrand (a jump the breakpoints missed, a tolerance below
    /// rounding noise) can make evaluation take unbounded time; when the bound is reached the
    /// work has gone where the error was, and the remaining estimate is carried by the report.
    /// (A depth-first subdivision with a cap on its rules instead accepted every segment still
    /// waiting on its stack, however large its error: a wrong bisector on curved HSUM sets.)
    Moments adaptive(double a, double b) const noexcept {
        return quadrature::adaptive<Moments>([this](double u, double v) { return gk15(u, v); }, a, b,
                                             tol_density * (b - a));
    }

    Moments gauss_legendre(double a, double b, std::size_t n) const noexcept {
        const auto& t = quadrature::legendre();
        const double c = 0.5 * (a + b), h = 0.5 * (b - a);
        Moments r;
        for (std::size_t i = 0; i < n; ++i) {
            const double x = c + h * t.nodes[n][i];
            const double f = ws->value(x);
            r.area += t.weights[n][i] * f;
            r.moment += t.weights[n][i] * f * x;
        }
        r.area *= h;
        r.moment *= h;
        return r;
    }

    Moments integrate(double a, double b, PieceKind kind) noexcept {
        ++pieces;
        switch (kind) {
        case PieceKind::linear: return gauss_legendre(a, b, 2);
        case PieceKind::polynomial: {
            // ∫x·μ has degree n_active + 1; an m-point rule is exact to degree 2m − 1.
            const std::size_t m = (ws->n_active + 3) / 2;
            if (m <= quadrature::max_legendre) return gauss_legendre(a, b, std::max<std::size_t>(m, 2));
            exact = false;
            return adaptive(a, b);
        }
        case PieceKind::curved: exact = false; return adaptive(a, b);
        }
        return {};
    }
};


/// Extracts (x, μ) events from a smooth piece for the MaxTracker. x_scale is max(|low|, |high|,
/// high − low), the scale of the rounding of a piece's ends.
void max_events(const Workspace& ws, double a, double b, PieceKind kind, double x_scale, MaxTracker& tracker) noexcept {
    const double da = (b - a) * 1e-13;
    if (kind == PieceKind::linear) {
        // μ is linear on (a, b): its one-sided end values by extrapolation from two inner points.
        const double t1 = a + 0.25 * (b - a), t2 = b - 0.25 * (b - a);
        const double f1 = ws.value(t1), f2 = ws.value(t2);
        const double slope = (f2 - f1) / (t2 - t1);
        // An end that is a switch root (a clip, an envelope crossing) is placed only to rounding
        // (find_root stops at 1e-15 relative in x, or at 4e-16 of the switch's range), and a
        // steep line moves by |slope|·δx there: a side falling from a clip at 0.05, extrapolated
        // to the clip, rose above it by more than the tracker's 1e-12 and the maximum started at
        // the plateau's end. So a value within that rounding of μ(end) is μ(end), where the
        // aggregate is continuous; a jump at a vertex is larger and keeps its one-sided value.
        const double slack = std::abs(slope) * 8e-15 * x_scale + 1e-14 * std::max(std::abs(f1), std::abs(f2));
        const auto end_value = [&](double x, double extrapolated) {
            const double at = ws.value(x);
            return std::abs(at - extrapolated) <= slack ? at : extrapolated;
        };
        tracker.event(a, end_value(a, f1 + slope * (a - t1)));
        tracker.event(b, end_value(b, f2 + slope * (b - t2)));
        return;
    }
    // Sample; every interior local maximum is refined by golden section. All samples become
    // events, so dips between maxima close a plateau.
    constexpr std::size_t samples = 17;
    std::array<double, samples> xs{}, ys{};
    for (std::size_t i = 0; i < samples; ++i) {
        const double t = static_cast<double>(i) / (samples - 1);
        xs[i] = i == 0 ? a + da : (i + 1 == samples ? b - da : a + t * (b - a));
        ys[i] = ws.value(xs[i]);
    }
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    const auto refine_peak = [&](double lo, double hi, double& xm, double& ym) {
        double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
        double y1 = ws.value(x1), y2 = ws.value(x2);
        for (int it = 0; it < 100 && (hi - lo) > 1e-14 * std::max({std::abs(lo), std::abs(hi), 1e-300}); ++it) {
            if (y1 < y2) { lo = x1; x1 = x2; y1 = y2; x2 = lo + r * (hi - lo); y2 = ws.value(x2); }
            else { hi = x2; x2 = x1; y2 = y1; x1 = hi - r * (hi - lo); y1 = ws.value(x1); }
        }
        xm = y1 >= y2 ? x1 : x2;
        ym = std::max(y1, y2);
    };
    for (std::size_t i = 0; i < samples; ++i) {
        const double x_event = i == 0 ? a : (i + 1 == samples ? b : xs[i]);
        const bool left_ok = i == 0 || ys[i] >= ys[i - 1];
        const bool right_ok = i + 1 == samples || ys[i] >= ys[i + 1];
        const bool strict = (i > 0 && ys[i] > ys[i - 1]) || (i + 1 < samples && ys[i] > ys[i + 1]);
        if (!(left_ok && right_ok && strict)) {
            tracker.event(x_event, ys[i]);
            continue;
        }
        // A local maximum among the samples: the true one lies within a step of it (also next
        // to an end, where the piece may stop just after the peak).
        double xm = 0.0, ym = -inf;
        refine_peak(i == 0 ? xs[0] : xs[i - 1], i + 1 == samples ? xs[i] : xs[i + 1], xm, ym);
        if (i + 1 == samples) {
            if (ym > ys[i]) tracker.event(xm, ym);
            tracker.event(x_event, ys[i]);
        } else {
            if (i == 0) tracker.event(x_event, ys[i]);
            if (ym >= ys[i]) tracker.event(xm, ym);
            else if (i != 0) tracker.event(x_event, ys[i]);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Breakpoint sweep.

struct Sweep {
    Workspace ws;
    double low, high;
    double* breaks = nullptr;
    std::size_t n_breaks = 0;

    PieceKind kind_of_active() const noexcept {
        bool pl = linear_activation(ws.act);
        for (std::size_t j = 0; j < ws.n_active && pl; ++j) pl = linear_pieces(*ws.term(j).shape);
        if (!pl) return PieceKind::curved;
        if (linear_accumulation(ws.acc)) return PieceKind::linear;
        if (ws.acc == SNorm::algebraic_sum) return PieceKind::polynomial;
        return PieceKind::curved;
    }

    double* dominated = nullptr; // per term: 1 when a copy of it with a larger degree exists (MAX)

    /// Under MAX, a term activated by several rules counts once, with its largest degree: every
    /// T-norm is monotonic in the degree, so MAX(ACT(d₁, μ), ACT(d₂, μ)) = ACT(max(d₁, d₂), μ).
    void mark_duplicates() noexcept {
        const std::size_t n = ws.terms.size();
        for (std::size_t i = 0; i < n; ++i) {
            dominated[i] = 0.0;
            if (ws.acc != SNorm::maximum) continue;
            const Activated& t = ws.terms[i];
            for (std::size_t j = 0; j < n && dominated[i] == 0.0; ++j) {
                const Activated& u = ws.terms[j];
                if (j == i || u.shape != t.shape || u.height != t.height) continue;
                if (u.degree > t.degree || (u.degree == t.degree && j < i)) dominated[i] = 1.0;
            }
        }
    }

    void select_active(double a, double b) noexcept {
        ws.n_active = 0;
        for (std::size_t i = 0; i < ws.terms.size(); ++i) {
            if (!(ws.terms[i].degree > 0.0) || zero_measure(*ws.terms[i].shape) || dominated[i] != 0.0) continue;
            if (ws.lo[i] < b && ws.hi[i] > a) ws.active[ws.n_active++] = static_cast<double>(i);
        }
    }

    /// Under MAX, drops (in place, keeping the order) the active terms that stay below the
    /// envelope on (a, b).
    void prune_below_envelope(double a, double b) noexcept {
        const double len = b - a;
        ws.switches(a + len * 1e-12, ws.sig_l, ws.f_l);
        ws.switches(b - len * 1e-12, ws.sig_r, ws.f_r);
        ws.n_active = ws.reaching_envelope(ws.active);
    }

    /// Calls piece(a, b, kind) for every smooth piece of the aggregate, in increasing x.
    template <class Piece>
    void run(Piece&& piece) noexcept {
        for (std::size_t k = 0; k + 1 < n_breaks; ++k) {
            const double a = breaks[k], b = breaks[k + 1];
            if (!(b > a)) continue;
            select_active(a, b);
            if (ws.acc == SNorm::maximum && ws.n_active > 1) prune_below_envelope(a, b);
            if (ws.n_active == 0) { piece(a, b, PieceKind::linear, true); continue; }
            const PieceKind kind = kind_of_active();
            refine(a, b, kind, piece);
        }
    }

    template <class Piece>
    void refine(double a, double b, PieceKind kind, Piece& piece) noexcept {
        struct Seg { double a, b; };
        std::array<Seg, 96> stack; // uninitialised: only pushed entries are read
        std::size_t top = 0;
        stack[top++] = {a, b};
        const std::size_t n_sw = switches_per_item * ws.n_active;
        std::size_t splits = 0;
        const std::size_t max_splits = 16 + 8 * ws.n_active;
        while (top > 0) {
            const Seg s = stack[--top];
            const double len = s.b - s.a;
            if (!(len > 0.0)) continue;
            bool split = false, evaluated = false;
            if (splits < max_splits && top + 2 <= stack.size() &&
                len > 1e-14 * std::max({std::abs(s.a), std::abs(s.b), 1e-300})) {
                const double l = s.a + len * 1e-12, r = s.b - len * 1e-12;
                ws.switches(l, ws.sig_l, ws.f_l);
                ws.switches(r, ws.sig_r, ws.f_r);
                evaluated = true;
                for (std::size_t k = 0; k < n_sw; ++k) {
                    const double sl = ws.sig_l[k], sr = ws.sig_r[k];
                    if (!((sl < 0.0 && sr > 0.0) || (sl > 0.0 && sr < 0.0))) continue;
                    const double x = find_root([&](double t) { return ws.switch_value(k, t); }, l, r, sl, sr);
                    if (!(x > s.a && x < s.b)) continue;
                    ++splits;
                    stack[top++] = {x, s.b};
                    stack[top++] = {s.a, x};
                    split = true;
                    break;
                }
            }
            if (split) continue;
            if (ws.acc == SNorm::maximum && ws.n_active > 1 && len > 0.0) {
                // integrate without the terms that cannot reach the envelope on this piece
                if (!evaluated) {
                    ws.switches(s.a + len * 1e-12, ws.sig_l, ws.f_l);
                    ws.switches(s.b - len * 1e-12, ws.sig_r, ws.f_r);
                }
                const std::size_t n_kept = ws.reaching_envelope(ws.kept);
                double* const saved = ws.active;
                const std::size_t saved_n = ws.n_active;
                ws.active = ws.kept;
                ws.n_active = n_kept;
                piece(s.a, s.b, kind_of_active(), false);
                ws.active = saved;
                ws.n_active = saved_n;
                continue;
            }
            piece(s.a, s.b, kind, false);
        }
    }
};

std::size_t prepare_breaks(std::span<const Activated> terms, double low, double high, double* out) noexcept {
    std::size_t n = 0;
    out[n++] = low;
    for (const Activated& t : terms) {
        if (!(t.degree > 0.0) || zero_measure(*t.shape)) continue;
        const std::size_t k = kinks(*t.shape, low, high, out + n);
        std::size_t w = n;
        for (std::size_t i = 0; i < k; ++i) {
            const double x = out[n + i];
            if (x > low && x < high) out[w++] = x;
        }
        n = w;
    }
    out[n++] = high;
    std::sort(out, out + n);
    return static_cast<std::size_t>(std::unique(out, out + n) - out);
}

// ---------------------------------------------------------------------------------------------
// fuzzylite 6.0 sampled algorithms (its Op::isEq tolerance on the comparisons).

double sampled(Defuzzifier d, const Workspace& ws, double low, double high, std::uint32_t resolution) noexcept {
    const double dx = (high - low) / resolution;
    const auto mu = [&](double x) { return ws.value(x); };
    switch (d) {
    case Defuzzifier::centroid: {
        double area = 0.0, xc = 0.0;
        for (std::uint32_t i = 0; i < resolution; ++i) {
            const double x = low + (i + 0.5) * dx;
            const double y = mu(x);
            xc += y * x;
            area += y;
        }
        return xc / area;
    }
    case Defuzzifier::bisector: {
        // Two running sums meeting in the middle, then an inverse-weighted average.
        std::int64_t counter = resolution, left = 0, right = 0;
        double left_area = 0.0, right_area = 0.0, x_left = low, x_right = high;
        while (counter-- > 0) {
            if (fl_le(left_area, right_area)) {
                x_left = low + (static_cast<double>(left) + 0.5) * dx;
                left_area += mu(x_left);
                ++left;
            } else {
                x_right = high - (static_cast<double>(right) + 0.5) * dx;
                right_area += mu(x_right);
                ++right;
            }
        }
        return (left_area * x_right + right_area * x_left) / (left_area + right_area);
    }
    case Defuzzifier::smallest_of_maximum: {
        double ymax = -1.0, xs = low;
        for (std::uint32_t i = 0; i < resolution; ++i) {
            const double x = low + (i + 0.5) * dx;
            const double y = mu(x);
            if (fl_gt(y, ymax)) { xs = x; ymax = y; }
        }
        return ymax > 0.0 ? xs : nan;
    }
    case Defuzzifier::largest_of_maximum: {
        double ymax = -1.0, xl = high;
        for (std::uint32_t i = 0; i < resolution; ++i) {
            const double x = low + (i + 0.5) * dx;
            const double y = mu(x);
            if (fl_ge(y, ymax)) { ymax = y; xl = x; }
        }
        return ymax > 0.0 ? xl : nan;
    }
    case Defuzzifier::mean_of_maximum: {
        // The first maximal plateau only (fuzzylite 6.0).
        double ymax = -1.0, xs = low, xl = high;
        bool same_plateau = false;
        for (std::uint32_t i = 0; i < resolution; ++i) {
            const double x = low + (i + 0.5) * dx;
            const double y = mu(x);
            if (fl_gt(y, ymax)) {
                ymax = y; xs = x; xl = x; same_plateau = true;
            } else if (same_plateau && fl_eq(y, ymax)) {
                xl = x;
            } else if (fl_lt(y, ymax)) {
                same_plateau = false;
            }
        }
        return ymax > 0.0 ? 0.5 * (xl + xs) : nan;
    }
    default: return nan;
    }
}

std::size_t max_stack(std::span<const Activated> terms) noexcept {
    std::size_t s = 1;
    for (const Activated& t : terms)
        if (const auto* f = std::get_if<model::Function>(t.shape)) s = std::max(s, stack_size(f->expr));
    return s;
}

std::size_t layout_size(std::size_t n_terms, std::size_t total_kinks, std::size_t stack) noexcept {
    // breaks + (lo, hi, active, f_l, f_r, kept, dominated) + 2 switch arrays + expression stack + slack
    return (total_kinks + 2) + 7 * n_terms + 2 * switches_per_item * n_terms + stack + 8;
}

} // namespace

std::size_t scratch_size(std::span<const Activated> terms) noexcept {
    std::size_t kinks_total = 0;
    for (const Activated& t : terms) kinks_total += kink_capacity(*t.shape);
    return layout_size(terms.size(), kinks_total, max_stack(terms));
}

std::size_t scratch_size(std::span<const model::Term> output_terms, std::size_t max_activated) noexcept {
    if (max_activated == 0) max_activated = output_terms.size();
    std::size_t k_max = 0, stack = 1;
    for (const model::Term& t : output_terms) {
        k_max = std::max(k_max, kink_capacity(t.shape));
        if (const auto* f = std::get_if<model::Function>(&t.shape)) stack = std::max(stack, stack_size(f->expr));
    }
    return layout_size(max_activated, max_activated * k_max, stack);
}

namespace {

/// EPROD(d, v) = dv/((2 − d) + (d − 1)v) for v = h·μ between 0 and the height h: the denominator
/// is linear in v, so it stays > 0 there exactly when it is at v = 0 and v = h. Otherwise (a degree
/// ≥ 2 or a height above 2, reachable only with term heights above 1) the activated term is
/// negative or has a pole inside the range, its integral does not exist, and no defuzzified value
/// does (docs/numerics.md): the output takes its DEFAULT, as `fuzzyc check` warns
/// (undefined-activation).
bool einstein_pole(std::span<const Activated> terms) noexcept {
    for (const Activated& t : terms) {
        const double d = t.degree, h = t.height;
        if (!(d > 0.0)) continue;
        if (!(d < 2.0) || !((2.0 - d) + h * (d - 1.0) > 0.0)) return true;
    }
    return false;
}

} // namespace

double defuzzify(Defuzzifier defuzzifier, std::span<const Activated> terms, const Aggregation& agg,
                 std::span<double> scratch, DefuzzifyReport* report) noexcept {
    if (report) *report = {};
    if (!model::is_integral(defuzzifier)) return nan;
    const double low = agg.low, high = agg.high;
    if (!std::isfinite(low) || !std::isfinite(high) || !(high > low)) return nan;
    if (scratch.size() < scratch_size(terms)) return nan;
    if (agg.activation == TNorm::einstein_product && agg.resolution == 0 && einstein_pole(terms)) return nan;
    if (const auto fast = pl::try_defuzzify(defuzzifier, terms, agg, report)) return *fast;
    if (double r = nan; detail::defuzzify_curved(defuzzifier, terms, agg, report, r)) return r;

    const std::size_t n = terms.size();
    double* p = scratch.data();
    Sweep sweep;
    Workspace& ws = sweep.ws;
    ws.terms = terms;
    ws.act = agg.activation;
    // IEC's global NSUM divides the unbounded sum by a constant: every defuzzifier is invariant
    // under that scaling. The pointwise NSUM (a+b)/max(1, a+b) equals the bounded sum for a, b ≥ 0.
    ws.acc = agg.accumulation;
    if (ws.acc == SNorm::normalized_sum && agg.nsum == model::NormalizedSumMode::global)
        ws.acc = SNorm::unbounded_sum;
    ws.vars = agg.variable_values;
    ws.lo = p; p += n;
    ws.hi = p; p += n;
    ws.active = p; p += n;
    ws.sig_l = p; p += switches_per_item * n;
    ws.sig_r = p; p += switches_per_item * n;
    ws.f_l = p; p += n;
    ws.f_r = p; p += n;
    ws.kept = p; p += n;
    const std::size_t stack = max_stack(terms);
    ws.stack = {p, stack}; p += stack;
    sweep.breaks = p;
    sweep.low = low;
    sweep.high = high;

    bool any = false;
    double height = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Support s = has_cut_tails(*terms[i].shape) || linear_pieces(*terms[i].shape)
                              ? support(*terms[i].shape) : Support{};
        ws.lo[i] = s.lo;
        ws.hi[i] = s.hi;
        if (terms[i].degree > 0.0 && !zero_measure(*terms[i].shape)) {
            any = true;
            // A bound on the activated term, the scale of the quadrature tolerance: |h|·max(1, d),
            // and d·max(1, |h|) since T(d, v) ≤ min(d, v) for every T-norm. With the first alone,
            // the tolerance at a degree of 1e-10 was that of degree 1 (the centroid moved 2.5e-10).
            const double h = std::abs(terms[i].height), d = terms[i].degree;
            height = std::max(height, std::min(h * std::max(1.0, d), d * std::max(1.0, h)));
        }
    }
    if (!any) return nan;

    if (agg.resolution > 0) {
        ws.n_active = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (terms[i].degree > 0.0 && !zero_measure(*terms[i].shape)) ws.active[ws.n_active++] = static_cast<double>(i);
        for (std::size_t i = 0; i < n; ++i) { ws.lo[i] = -inf; ws.hi[i] = inf; }
        ws.fuzzylite_norms = true;
        return sampled(defuzzifier, ws, low, high, agg.resolution);
    }

    sweep.n_breaks = prepare_breaks(terms, low, high, sweep.breaks);
    sweep.dominated = sweep.breaks + sweep.n_breaks;
    sweep.mark_duplicates();

    Integrator integ{&ws, 1e-10 * height, std::max({std::abs(low), std::abs(high), 1.0})};
    if (defuzzifier == Defuzzifier::centroid || defuzzifier == Defuzzifier::bisector) {
        Moments total;
        sweep.run([&](double a, double b, PieceKind kind, bool empty) {
            if (empty) return;
            const Moments m = integ.integrate(a, b, kind);
            total.area += m.area;
            total.moment += m.moment;
            total.error += m.error;
        });
        if (report) *report = {.area_error = total.error, .area = total.area, .pieces = integ.pieces, .exact = integ.exact};
        if (!(total.area > 0.0)) return nan;
        if (defuzzifier == Defuzzifier::centroid) return total.moment / total.area;

        // Bisector: a second sweep to the piece holding half the area, then solve inside it.
        const double half = 0.5 * total.area;
        double cumulative = 0.0, result = nan;
        bool done = false;
        sweep.run([&](double a, double b, PieceKind kind, bool empty) {
            if (done || empty) return;
            const Moments m = integ.integrate(a, b, kind);
            if (cumulative + m.area < half) { cumulative += m.area; return; }
            const double target = half - cumulative;
            done = true;
            if (kind == PieceKind::linear) {
                // μ(a + t) = α + β t; ∫₀ᵗ = α t + β t²/2 = target, solved in units of the
                // piece's larger end value s (α/s, β/s, target/s), so that α² cannot underflow:
                // a degree of 1e-300 under PROD gives the bisector of degree 1.
                const double t1 = a + 0.25 * (b - a), t2 = b - 0.25 * (b - a);
                const double f1 = ws.value(t1), f2 = ws.value(t2);
                const double beta = (f2 - f1) / (t2 - t1);
                const double alpha = f1 + beta * (a - t1);
                double scale = std::max({std::abs(alpha), std::abs(alpha + beta * (b - a)), std::abs(f1), std::abs(f2)});
                if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;
                const double alpha_s = alpha / scale, beta_s = beta / scale, target_s = target / scale;
                const double disc = std::max(0.0, alpha_s * alpha_s + 2.0 * beta_s * target_s);
                const double den = alpha_s + std::sqrt(disc);
                result = den > 0.0 ? a + 2.0 * target_s / den : a;
                result = std::clamp(result, a, b);
                return;
            }
            // Newton on Φ(x) = ∫ₐˣ μ − target, safeguarded by the bracket [a, b].
            double lo = a, hi = b;
            double x = a + (b - a) * (m.area > 0.0 ? target / m.area : 0.5);
            for (int it = 0; it < 60; ++it) {
                const double phi = integ.integrate(a, x, kind).area - target;
                if (std::abs(phi) <= 1e-14 * total.area) break;
                if (phi > 0.0) hi = x; else lo = x;
                const double f = ws.value(x);
                double next = f > 0.0 ? x - phi / f : 0.5 * (lo + hi);
                if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
                if (std::abs(next - x) <= 1e-15 * std::max(std::abs(x), 1.0)) { x = next; break; }
                x = next;
            }
            result = x;
        });
        if (report) report->pieces = integ.pieces;
        return result;
    }

    MaxTracker tracker;
    const double x_scale = std::max({std::abs(low), std::abs(high), high - low});
    sweep.run([&](double a, double b, PieceKind kind, bool empty) {
        if (empty) { tracker.event(a, 0.0); tracker.event(b, 0.0); return; }
        max_events(ws, a, b, kind, x_scale, tracker);
    });
    return tracker.value(defuzzifier);
}

double defuzzify(Defuzzifier defuzzifier, std::span<const Activated> terms, TNorm activation,
                 SNorm accumulation, model::NormalizedSumMode nsum, double low, double high,
                 std::uint32_t resolution, std::span<double> scratch) noexcept {
    Aggregation agg;
    agg.activation = activation;
    agg.accumulation = accumulation;
    agg.nsum = nsum;
    agg.low = low;
    agg.high = high;
    agg.resolution = resolution;
    return defuzzify(defuzzifier, terms, agg, scratch);
}

double weighted(Defuzzifier defuzzifier, std::span<const Weighted> items, const WeightedOptions& options) noexcept {
    double sum = 0.0, weights = 0.0;
    bool any = false;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (!(items[i].degree != 0.0)) continue;
        double w = items[i].degree;
        const double z = items[i].value;
        if (options.merge_equal_values) {
            bool seen = false;
            for (std::size_t j = 0; j < i && !seen; ++j) seen = items[j].degree != 0.0 && items[j].value == z;
            if (seen) continue;
            w = 0.0;
            for (std::size_t j = i; j < items.size(); ++j)
                if (items[j].degree != 0.0 && items[j].value == z) w = s_norm(options.accumulation, w, items[j].degree);
        }
        any = true;
        sum += w * z;
        weights += w;
    }
    if (!any) return nan;
    if (defuzzifier == Defuzzifier::weighted_sum) return sum;
    if (defuzzifier == Defuzzifier::weighted_average) return weights == 0.0 ? nan : sum / weights;
    return nan;
}

} // namespace fuzzy::eval
