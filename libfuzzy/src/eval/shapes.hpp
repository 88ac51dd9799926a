// SPDX-License-Identifier: MIT
#pragma once

// The membership formulas, inline, for the hot loops of the defuzzifier and the evaluator.
// membership() in membership.hpp is the out-of-line entry point; both give identical results.

#include "eval/fast_exp.hpp"
#include "eval/fast_pow.hpp"
#include "eval/membership.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <type_traits>
#include <variant>

namespace fuzzy::eval::shapes {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
inline constexpr double inf = std::numeric_limits<double>::infinity();

// s(x) = 1 / (1 + exp(−slope·(x − inflection))), with the limits of a zero slope or infinite x.
inline double sigmoid(double x, double inflection, double slope) noexcept {
    if (slope == 0.0) return 0.5;
    const double t = -slope * (x - inflection);
    return 1.0 / (1.0 + std::exp(t));
}

// exp(−(x − mean)² / (2 sd²)); a zero sd is an impulse at the mean. When d² and 2sd² both
// underflow to 0 or both overflow to inf (a denormal or a huge sd), the quotient is NaN: then
// (d / sd)² is computed instead, which is also what gives 1 at the mean for a denormal sd.
// The exponential is fast_exp (within 1 ulp of std::exp, inline).
inline double gauss(double x, double mean, double sd) noexcept {
    if (sd == 0.0) return x == mean ? 1.0 : 0.0;
    const double d = x - mean;
    const double q = (d * d) / (2.0 * sd * sd);
    if (!std::isnan(q)) return fast_exp_nonpositive(-q);
    const double z = d / sd;
    return fast_exp_nonpositive(-0.5 * z * z);
}

// gauss() for a Gaussian whose k = 2·sd² is finite and non-zero, with k computed once (as
// 2.0 * sd * sd): then d² / k is NaN only when d is, and the value is gauss()'s bit for bit.
inline double gauss_hoisted(double x, double mean, double two_sd2) noexcept {
    const double d = x - mean;
    return fast_exp_nonpositive(-((d * d) / two_sd2));
}

// tⁿ by squaring (n ≥ 1): for n ≤ 64 within (n − 1)/2 ulp of the exact power, plus the error
// of t itself (std::pow is within 1 ulp).
inline double whole_power(double t, unsigned n) noexcept {
    // The usual exponents (MATLAB's slopes 0.5 to 4, and 8) unrolled: the loop's products below,
    // in its order (r starts as 1·tᵏ, which is tᵏ), so the same bits (tests/unit/eval/
    // membership_test.cpp, WholePower).
    switch (n) {
    case 1: return t;
    case 2: return t * t;
    case 3: return t * (t * t);
    case 4: {
        const double t2 = t * t;
        return t2 * t2;
    }
    case 6: {
        const double t2 = t * t;
        return t2 * (t2 * t2);
    }
    case 8: {
        const double t2 = t * t, t4 = t2 * t2;
        return t4 * t4;
    }
    case 16: {
        const double t2 = t * t, t4 = t2 * t2, t8 = t4 * t4;
        return t8 * t8;
    }
    default: break;
    }
    double r = 1.0;
    while (true) {
        if (n & 1u) r *= t;
        n >>= 1u;
        if (n == 0) return r;
        t *= t;
    }
}

// The exponent 2·slope of a Bell as whole_power takes it, or 0 when it is not a whole number
// in [1, 64] (then std::pow).
inline unsigned bell_whole_exponent(double slope) noexcept {
    const double e = 2.0 * slope;
    if (!(e >= 1.0 && e <= 64.0)) return 0;
    const auto n = static_cast<unsigned>(e);
    return static_cast<double>(n) == e ? n : 0;
}

// 1 / (1 + |(x − c)/w|^e), e = 2·slope: by squarings when e is a whole number up to 64 (MATLAB's
// usual slopes 1, 2, 4, ...), else fast_pow (within 1 ulp of std::pow, inline). `whole` is
// bell_whole_exponent(slope).
inline double bell(double x, double center, double width, double e, unsigned whole) noexcept {
    const double t = std::abs((x - center) / width);
    return 1.0 / (1.0 + (whole != 0 ? whole_power(t, whole) : fast_pow(t, e)));
}

// bell() with a fractional exponent, e_head = pow_exponent_head(e) computed once: the same bits.
inline double bell_fractional(double x, double center, double width, double e, double e_head) noexcept {
    const double t = std::abs((x - center) / width);
    return 1.0 / (1.0 + fast_pow(t, e, e_head));
}

// finite_ends: the caller knows that neither end is infinite (−∞ for a, +∞ for the last), and
// the tests for them are left out (the same value).
template <bool finite_ends = false>
inline double triangle(const model::Triangle& t, double x) noexcept {
    if (x < t.a || x > t.c) return 0.0;
    if (x == t.b) return 1.0;
    if (x < t.b) return !finite_ends && t.a == -inf ? 1.0 : (x - t.a) / (t.b - t.a);
    return !finite_ends && t.c == inf ? 1.0 : (t.c - x) / (t.c - t.b);
}

template <bool finite_ends = false>
inline double trapezoid(const model::Trapezoid& t, double x) noexcept {
    if (x < t.a || x > t.d) return 0.0;
    if (x < t.b) return !finite_ends && t.a == -inf ? 1.0 : std::min(1.0, (x - t.a) / (t.b - t.a));
    if (x <= t.c) return 1.0;
    if (x < t.d) return !finite_ends && t.d == inf ? 1.0 : (t.d - x) / (t.d - t.c);
    return !finite_ends && t.d == inf ? 1.0 : 0.0;
}

inline double ramp(const model::Ramp& r, double x) noexcept {
    if (r.start == r.end) return 0.0;
    if (r.start < r.end) {
        if (x <= r.start) return 0.0;
        if (x >= r.end) return 1.0;
        return (x - r.start) / (r.end - r.start);
    }
    if (x >= r.start) return 0.0;
    if (x <= r.end) return 1.0;
    return (r.start - x) / (r.start - r.end);
}

// Piecewise linear, flat beyond the end points (IEC, jFuzzyLogic, fuzzylite Discrete). At a
// vertical segment (repeated x) the first point's y applies.
inline double points(const model::Points& p, double x) noexcept {
    const std::size_t n = std::min(p.x.size(), p.y.size());
    if (n == 0) return nan;
    if (x <= p.x[0]) return p.y[0];
    if (x >= p.x[n - 1]) return p.y[n - 1];
    // the first x[i] ≥ x (x lies strictly inside, so the scan stops at n − 1 at the latest)
    std::size_t i = 1;
    if (n > 16) {
        i = static_cast<std::size_t>(std::lower_bound(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(n), x) -
                                     p.x.begin());
    } else {
        while (p.x[i] < x) ++i;
    }
    if (p.x[i] == x) return p.y[i];
    const double x0 = p.x[i - 1], x1 = p.x[i];
    return p.y[i - 1] + (p.y[i] - p.y[i - 1]) * (x - x0) / (x1 - x0);
}

inline double singletons(const model::Singletons& s, double x) noexcept {
    double r = 0.0;
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i)
        if (s.x[i] == x) r = std::max(r, s.y[i]);
    return r;
}

inline double pi_left(double x, double a, double b) noexcept { // S-shape rising from a to b
    if (x <= a) return 0.0;
    if (x <= 0.5 * (a + b)) { const double t = (x - a) / (b - a); return 2.0 * t * t; }
    if (x < b) { const double t = (x - b) / (b - a); return 1.0 - 2.0 * t * t; }
    return 1.0;
}

inline double pi_right(double x, double c, double d) noexcept { // Z-shape falling from c to d
    if (x <= c) return 1.0;
    if (x <= 0.5 * (c + d)) { const double t = (x - c) / (d - c); return 1.0 - 2.0 * t * t; }
    if (x < d) { const double t = (x - d) / (d - c); return 2.0 * t * t; }
    return 0.0;
}

inline double concave(const model::Concave& c, double x) noexcept {
    if (c.inflection <= c.end) {
        if (x < c.end) return (c.end - c.inflection) / (2.0 * c.end - c.inflection - x);
    } else if (x > c.end) {
        return (c.inflection - c.end) / (c.inflection - 2.0 * c.end + x);
    }
    return 1.0;
}

inline double binary(const model::Binary& b, double x) noexcept {
    if (b.direction > b.start && x >= b.start) return 1.0;
    if (b.direction < b.start && x <= b.start) return 1.0;
    return 0.0;
}

inline double linear(const model::Linear& l, std::span<const double> vars) noexcept {
    double r = l.constant;
    const std::size_t n = std::min(l.coefficients.size(), l.inputs.size());
    for (std::size_t i = 0; i < n; ++i) {
        const auto v = model::index(l.inputs[i]);
        if (v >= vars.size()) return nan;
        r += l.coefficients[i] * vars[v];
    }
    return r;
}

inline double function(const model::Function& f, double x, std::span<const double> vars,
                std::span<double> stack) noexcept {
    std::array<double, 64> local{};
    if (stack.empty()) stack = local;
    return evaluate_expression(f.expr, vars, x, stack);
}

/// μ(x) of any shape without its height; NaN x gives NaN.
inline double evaluate(const model::Membership& m, double x, std::span<const double> vars,
                       std::span<double> stack) noexcept {
    if (std::isnan(x)) return nan;
    switch (m.index()) {
    case 0: return triangle(*std::get_if<model::Triangle>(&m), x);
    case 1: return trapezoid(*std::get_if<model::Trapezoid>(&m), x);
    case 2: {
        const auto& r = *std::get_if<model::Rectangle>(&m);
        return x >= r.start && x <= r.end ? 1.0 : 0.0;
    }
    case 3: return ramp(*std::get_if<model::Ramp>(&m), x);
    case 4: return points(*std::get_if<model::Points>(&m), x);
    case 5: return x == std::get_if<model::Singleton>(&m)->x ? 1.0 : 0.0;
    case 6: return singletons(*std::get_if<model::Singletons>(&m), x);
    case 7: {
        const auto& g = *std::get_if<model::Gaussian>(&m);
        return gauss(x, g.mean, g.sd);
    }
    case 8: {
        // fuzzylite: both factors may apply (mean_a > mean_b) and multiply.
        const auto& g = *std::get_if<model::GaussianProduct>(&m);
        const double a = x < g.mean_a ? gauss(x, g.mean_a, g.sd_a) : 1.0;
        const double b = x > g.mean_b ? gauss(x, g.mean_b, g.sd_b) : 1.0;
        return a * b;
    }
    case 9: {
        // jFuzzyLogic GAUSS2: left Gaussian below mean_a, else right Gaussian above mean_b.
        const auto& g = *std::get_if<model::Gauss2>(&m);
        if (x < g.mean_a) return gauss(x, g.mean_a, g.sd_a);
        if (x > g.mean_b) return gauss(x, g.mean_b, g.sd_b);
        return 1.0;
    }
    case 10: {
        // 1 / (1 + |(x − c)/w|^(2s))
        const auto& b = *std::get_if<model::Bell>(&m);
        return bell(x, b.center, b.width, 2.0 * b.slope, bell_whole_exponent(b.slope));
    }
    case 11: {
        // ½(1 + cos(2π(x − c)/w)) on [c − w/2, c + w/2]
        const auto& c = *std::get_if<model::Cosine>(&m);
        if (x < c.center - 0.5 * c.width || x > c.center + 0.5 * c.width) return 0.0;
        return 0.5 * (1.0 + std::cos(2.0 * std::numbers::pi * (x - c.center) / c.width));
    }
    case 12: {
        const auto& s = *std::get_if<model::Sigmoid>(&m);
        return sigmoid(x, s.inflection, s.slope);
    }
    case 13: {
        const auto& s = *std::get_if<model::SigmoidDifference>(&m);
        const double d = sigmoid(x, s.left, s.rising) - sigmoid(x, s.right, s.falling);
        return s.clamped ? std::max(0.0, d) : std::abs(d);
    }
    case 14: {
        const auto& s = *std::get_if<model::SigmoidProduct>(&m);
        return sigmoid(x, s.left, s.rising) * sigmoid(x, s.right, s.falling);
    }
    case 15: {
        const auto& p = *std::get_if<model::PiShape>(&m);
        return pi_left(x, p.bottom_left, p.top_left) * pi_right(x, p.top_right, p.bottom_right);
    }
    case 16: {
        const auto& s = *std::get_if<model::SShape>(&m);
        return pi_left(x, s.start, s.end);
    }
    case 17: {
        const auto& z = *std::get_if<model::ZShape>(&m);
        return pi_right(x, z.start, z.end);
    }
    case 18: {
        // exp(−|10/w · (x − c)|)
        // At the center it is 1 even when 10/w overflows to inf (a denormal width): inf · 0 is NaN.
        const auto& s = *std::get_if<model::Spike>(&m);
        if (x == s.center) return 1.0;
        return std::exp(-std::abs(10.0 / s.width * (x - s.center)));
    }
    case 19: return binary(*std::get_if<model::Binary>(&m), x);
    case 20: return concave(*std::get_if<model::Concave>(&m), x);
    case 21: return std::get_if<model::Constant>(&m)->value;
    case 22: return linear(*std::get_if<model::Linear>(&m), vars);
    case 23: return function(*std::get_if<model::Function>(&m), x, vars, stack);
    default: return nan;
    }
}

// The switch above follows the variant's order; keep them in step.
static_assert(std::variant_size_v<model::Membership> == 24);
static_assert(std::is_same_v<std::variant_alternative_t<0, model::Membership>, model::Triangle>);
static_assert(std::is_same_v<std::variant_alternative_t<10, model::Membership>, model::Bell>);
static_assert(std::is_same_v<std::variant_alternative_t<19, model::Membership>, model::Binary>);
static_assert(std::is_same_v<std::variant_alternative_t<23, model::Membership>, model::Function>);

} // namespace fuzzy::eval::shapes
