// SPDX-License-Identifier: MIT
#include "eval/membership.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

namespace fuzzy::eval {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

// s(x) = 1 / (1 + exp(−slope·(x − inflection))), with the limits of a zero slope or infinite x.
double sigmoid(double x, double inflection, double slope) noexcept {
    if (slope == 0.0) return 0.5;
    const double t = -slope * (x - inflection);
    return 1.0 / (1.0 + std::exp(t));
}

// exp(−(x − mean)² / (2 sd²)); a zero sd is an impulse at the mean.
double gauss(double x, double mean, double sd) noexcept {
    if (sd == 0.0) return x == mean ? 1.0 : 0.0;
    const double d = x - mean;
    return std::exp(-(d * d) / (2.0 * sd * sd));
}

double triangle(const model::Triangle& t, double x) noexcept {
    if (x < t.a || x > t.c) return 0.0;
    if (x == t.b) return 1.0;
    if (x < t.b) return t.a == -inf ? 1.0 : (x - t.a) / (t.b - t.a);
    return t.c == inf ? 1.0 : (t.c - x) / (t.c - t.b);
}

double trapezoid(const model::Trapezoid& t, double x) noexcept {
    if (x < t.a || x > t.d) return 0.0;
    if (x < t.b) return t.a == -inf ? 1.0 : std::min(1.0, (x - t.a) / (t.b - t.a));
    if (x <= t.c) return 1.0;
    if (x < t.d) return t.d == inf ? 1.0 : (t.d - x) / (t.d - t.c);
    return t.d == inf ? 1.0 : 0.0;
}

double ramp(const model::Ramp& r, double x) noexcept {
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
double points(const model::Points& p, double x) noexcept {
    const std::size_t n = std::min(p.x.size(), p.y.size());
    if (n == 0) return nan;
    if (x <= p.x[0]) return p.y[0];
    if (x >= p.x[n - 1]) return p.y[n - 1];
    const auto first = p.x.begin();
    const auto last = first + static_cast<std::ptrdiff_t>(n);
    const auto it = std::lower_bound(first, last, x);
    const auto i = static_cast<std::size_t>(it - first);
    if (p.x[i] == x) return p.y[i];
    const double x0 = p.x[i - 1], x1 = p.x[i];
    return p.y[i - 1] + (p.y[i] - p.y[i - 1]) * (x - x0) / (x1 - x0);
}

double singletons(const model::Singletons& s, double x) noexcept {
    double r = 0.0;
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i)
        if (s.x[i] == x) r = std::max(r, s.y[i]);
    return r;
}

double pi_left(double x, double a, double b) noexcept { // S-shape rising from a to b
    if (x <= a) return 0.0;
    if (x <= 0.5 * (a + b)) { const double t = (x - a) / (b - a); return 2.0 * t * t; }
    if (x < b) { const double t = (x - b) / (b - a); return 1.0 - 2.0 * t * t; }
    return 1.0;
}

double pi_right(double x, double c, double d) noexcept { // Z-shape falling from c to d
    if (x <= c) return 1.0;
    if (x <= 0.5 * (c + d)) { const double t = (x - c) / (d - c); return 1.0 - 2.0 * t * t; }
    if (x < d) { const double t = (x - d) / (d - c); return 2.0 * t * t; }
    return 0.0;
}

double concave(const model::Concave& c, double x) noexcept {
    if (c.inflection <= c.end) {
        if (x < c.end) return (c.end - c.inflection) / (2.0 * c.end - c.inflection - x);
    } else if (x > c.end) {
        return (c.inflection - c.end) / (c.inflection - 2.0 * c.end + x);
    }
    return 1.0;
}

double binary(const model::Binary& b, double x) noexcept {
    if (b.direction > b.start && x >= b.start) return 1.0;
    if (b.direction < b.start && x <= b.start) return 1.0;
    return 0.0;
}

double linear(const model::Linear& l, std::span<const double> vars) noexcept {
    double r = l.constant;
    const std::size_t n = std::min(l.coefficients.size(), l.inputs.size());
    for (std::size_t i = 0; i < n; ++i) {
        const auto v = model::index(l.inputs[i]);
        if (v >= vars.size()) return nan;
        r += l.coefficients[i] * vars[v];
    }
    return r;
}

double function(const model::Function& f, double x, std::span<const double> vars,
                std::span<double> stack) noexcept {
    std::array<double, 64> local{};
    if (stack.empty()) stack = local;
    return evaluate_expression(f.expr, vars, x, stack);
}

double shape(const model::Membership& m, double x, std::span<const double> vars,
             std::span<double> stack) noexcept {
    if (std::isnan(x)) return nan;
    return std::visit(
        Overloaded{
            [&](const model::Triangle& t) { return triangle(t, x); },
            [&](const model::Trapezoid& t) { return trapezoid(t, x); },
            [&](const model::Rectangle& r) { return x >= r.start && x <= r.end ? 1.0 : 0.0; },
            [&](const model::Ramp& r) { return ramp(r, x); },
            [&](const model::Points& p) { return points(p, x); },
            [&](const model::Singleton& s) { return x == s.x ? 1.0 : 0.0; },
            [&](const model::Singletons& s) { return singletons(s, x); },
            [&](const model::Gaussian& g) { return gauss(x, g.mean, g.sd); },
            [&](const model::GaussianProduct& g) {
                // fuzzylite: both factors may apply (mean_a > mean_b) and multiply.
                const double a = x < g.mean_a ? gauss(x, g.mean_a, g.sd_a) : 1.0;
                const double b = x > g.mean_b ? gauss(x, g.mean_b, g.sd_b) : 1.0;
                return a * b;
            },
            [&](const model::Gauss2& g) {
                // jFuzzyLogic GAUSS2: left Gaussian below mean_a, else right Gaussian above mean_b.
                if (x < g.mean_a) return gauss(x, g.mean_a, g.sd_a);
                if (x > g.mean_b) return gauss(x, g.mean_b, g.sd_b);
                return 1.0;
            },
            [&](const model::Bell& b) {
                // 1 / (1 + |(x − c)/w|^(2s))
                return 1.0 / (1.0 + std::pow(std::abs((x - b.center) / b.width), 2.0 * b.slope));
            },
            [&](const model::Cosine& c) {
                // ½(1 + cos(2π(x − c)/w)) on [c − w/2, c + w/2]
                if (x < c.center - 0.5 * c.width || x > c.center + 0.5 * c.width) return 0.0;
                return 0.5 * (1.0 + std::cos(2.0 * std::numbers::pi * (x - c.center) / c.width));
            },
            [&](const model::Sigmoid& s) { return sigmoid(x, s.inflection, s.slope); },
            [&](const model::SigmoidDifference& s) {
                const double d = sigmoid(x, s.left, s.rising) - sigmoid(x, s.right, s.falling);
                return s.clamped ? std::max(0.0, d) : std::abs(d);
            },
            [&](const model::SigmoidProduct& s) {
                return sigmoid(x, s.left, s.rising) * sigmoid(x, s.right, s.falling);
            },
            [&](const model::PiShape& p) {
                return pi_left(x, p.bottom_left, p.top_left) * pi_right(x, p.top_right, p.bottom_right);
            },
            [&](const model::SShape& s) { return pi_left(x, s.start, s.end); },
            [&](const model::ZShape& z) { return pi_right(x, z.start, z.end); },
            [&](const model::Spike& s) {
                // exp(−|10/w · (x − c)|)
                return std::exp(-std::abs(10.0 / s.width * (x - s.center)));
            },
            [&](const model::Binary& b) { return binary(b, x); },
            [&](const model::Concave& c) { return concave(c, x); },
            [&](const model::Constant& c) { return c.value; },
            [&](const model::Linear& l) { return linear(l, vars); },
            [&](const model::Function& f) { return function(f, x, vars, stack); },
        },
        m);
}

} // namespace

double membership(const model::Membership& m, double x) noexcept {
    if (std::holds_alternative<model::Linear>(m)) return nan;
    return shape(m, x, {}, {});
}

double membership(const model::Membership& m, double x, std::span<const double> variable_values,
                  std::span<double> stack) noexcept {
    return shape(m, x, variable_values, stack);
}

double crisp_value(const model::Membership& m, std::span<const double> variable_values,
                   std::span<double> stack) noexcept {
    if (const auto* c = std::get_if<model::Constant>(&m)) return c->value;
    if (const auto* l = std::get_if<model::Linear>(&m)) return linear(*l, variable_values);
    if (const auto* f = std::get_if<model::Function>(&m)) return function(*f, nan, variable_values, stack);
    if (const auto* s = std::get_if<model::Singleton>(&m)) return s->x;
    return nan;
}

namespace {

enum class Arity { leaf, unary, binary };

Arity arity(model::Expression::Op op) noexcept {
    using Op = model::Expression::Op;
    switch (op) {
    case Op::number: case Op::variable: case Op::argument: return Arity::leaf;
    case Op::add: case Op::subtract: case Op::multiply: case Op::divide: case Op::power:
    case Op::modulo: case Op::pow: case Op::atan2: case Op::fmod: case Op::min: case Op::max:
        return Arity::binary;
    default: return Arity::unary;
    }
}

double unary(model::Expression::Op op, double a) noexcept {
    using Op = model::Expression::Op;
    switch (op) {
    case Op::negate: return -a;
    case Op::exp: return std::exp(a);
    case Op::ln: return std::log(a);
    case Op::log10: return std::log10(a);
    case Op::sin: return std::sin(a);
    case Op::cos: return std::cos(a);
    case Op::tan: return std::tan(a);
    case Op::asin: return std::asin(a);
    case Op::acos: return std::acos(a);
    case Op::atan: return std::atan(a);
    case Op::sinh: return std::sinh(a);
    case Op::cosh: return std::cosh(a);
    case Op::tanh: return std::tanh(a);
    case Op::sqrt: return std::sqrt(a);
    case Op::abs: return std::abs(a);
    case Op::floor: return std::floor(a);
    case Op::ceil: return std::ceil(a);
    case Op::round: return std::round(a);
    default: return nan;
    }
}

double binary_op(model::Expression::Op op, double a, double b) noexcept {
    using Op = model::Expression::Op;
    switch (op) {
    case Op::add: return a + b;
    case Op::subtract: return a - b;
    case Op::multiply: return a * b;
    case Op::divide: return a / b;
    case Op::power: case Op::pow: return std::pow(a, b);
    case Op::modulo: case Op::fmod: return std::fmod(a, b);
    case Op::atan2: return std::atan2(a, b);
    case Op::min: return std::fmin(a, b);
    case Op::max: return std::fmax(a, b);
    default: return nan;
    }
}

} // namespace

double evaluate_expression(const model::Expression& e, std::span<const double> variable_values,
                           double argument, std::span<double> stack) noexcept {
    std::size_t top = 0;
    for (const auto& node : e.tape) {
        switch (arity(node.op)) {
        case Arity::leaf: {
            if (top >= stack.size()) return nan;
            double v = node.value;
            if (node.op == model::Expression::Op::variable) {
                const auto i = model::index(node.variable);
                v = i < variable_values.size() ? variable_values[i] : nan;
            } else if (node.op == model::Expression::Op::argument) {
                v = argument;
            }
            stack[top++] = v;
            break;
        }
        case Arity::unary:
            if (top < 1) return nan;
            stack[top - 1] = unary(node.op, stack[top - 1]);
            break;
        case Arity::binary:
            if (top < 2) return nan;
            stack[top - 2] = binary_op(node.op, stack[top - 2], stack[top - 1]);
            --top;
            break;
        }
    }
    return top == 1 ? stack[0] : nan;
}

std::size_t stack_size(const model::Expression& e) noexcept {
    std::size_t top = 0, deepest = 0;
    for (const auto& node : e.tape) {
        switch (arity(node.op)) {
        case Arity::leaf: deepest = std::max(deepest, ++top); break;
        case Arity::unary: break;
        case Arity::binary: if (top > 0) --top; break;
        }
    }
    return std::max<std::size_t>(deepest, 1);
}

double tsukamoto(const model::Membership& m, double degree, double range_low, double range_high,
                 double height) noexcept {
    const double w = degree;
    // fuzzylite's Op::isEq tolerance, used by its Sigmoid inverse.
    constexpr double macheps = 1e-6;
    const auto is_eq = [](double a, double b) { return a == b || std::abs(a - b) < macheps; };
    if (const auto* r = std::get_if<model::Ramp>(&m))
        return r->start + w * (r->end - r->start); // scale [0, 1] → [start, end]
    if (const auto* s = std::get_if<model::Sigmoid>(&m)) {
        const bool rising = s->slope > 0.0 || is_eq(s->slope, 0.0);
        if (is_eq(w, 1.0)) return rising ? range_high : range_low;
        if (is_eq(w, 0.0)) return rising ? range_low : range_high;
        return s->inflection + std::log(1.0 / w - 1.0) / -s->slope;
    }
    if (const auto* s = std::get_if<model::SShape>(&m)) {
        // Both square-root branches, keep the one whose membership is closer to w.
        const double diff = s->end - s->start;
        const double a = s->start + std::sqrt(0.5 * w * diff * diff);
        const double b = s->end + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
        const double ma = height * pi_left(a, s->start, s->end);
        const double mb = height * pi_left(b, s->start, s->end);
        return std::abs(w - ma) < std::abs(w - mb) ? a : b;
    }
    if (const auto* z = std::get_if<model::ZShape>(&m)) {
        const double diff = z->end - z->start;
        const double a = z->start + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
        const double b = z->end + std::sqrt(0.5 * w * diff * diff);
        const double ma = height * pi_right(a, z->start, z->end);
        const double mb = height * pi_right(b, z->start, z->end);
        return std::abs(w - ma) < std::abs(w - mb) ? a : b;
    }
    if (const auto* c = std::get_if<model::Concave>(&m)) {
        // fuzzylite 6.0: (i − e) / μ(w) + 2e − i, with μ evaluated at the degree itself.
        const double mu = height * concave(*c, w);
        return (c->inflection - c->end) / mu + 2.0 * c->end - c->inflection;
    }
    return nan;
}

} // namespace fuzzy::eval
