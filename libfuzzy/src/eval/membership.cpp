// SPDX-License-Identifier: MIT
#include "eval/membership.hpp"

#include "eval/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fuzzy::eval {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

} // namespace

double membership(const model::Membership& m, double x) noexcept {
    if (std::holds_alternative<model::Linear>(m)) return nan;
    return shapes::evaluate(m, x, {}, {});
}

double membership(const model::Membership& m, double x, std::span<const double> variable_values,
                  std::span<double> stack) noexcept {
    return shapes::evaluate(m, x, variable_values, stack);
}

double crisp_value(const model::Membership& m, std::span<const double> variable_values,
                   std::span<double> stack) noexcept {
    if (const auto* c = std::get_if<model::Constant>(&m)) return c->value;
    if (const auto* l = std::get_if<model::Linear>(&m)) return shapes::linear(*l, variable_values);
    if (const auto* f = std::get_if<model::Function>(&m)) return shapes::function(*f, nan, variable_values, stack);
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
        const double ma = height * shapes::pi_left(a, s->start, s->end);
        const double mb = height * shapes::pi_left(b, s->start, s->end);
        return std::abs(w - ma) < std::abs(w - mb) ? a : b;
    }
    if (const auto* z = std::get_if<model::ZShape>(&m)) {
        const double diff = z->end - z->start;
        const double a = z->start + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
        const double b = z->end + std::sqrt(0.5 * w * diff * diff);
        const double ma = height * shapes::pi_right(a, z->start, z->end);
        const double mb = height * shapes::pi_right(b, z->start, z->end);
        return std::abs(w - ma) < std::abs(w - mb) ? a : b;
    }
    if (const auto* c = std::get_if<model::Concave>(&m)) {
        // fuzzylite 6.0: (i − e) / μ(w) + 2e − i, with μ evaluated at the degree itself.
        const double mu = height * shapes::concave(*c, w);
        return (c->inflection - c->end) / mu + 2.0 * c->end - c->inflection;
    }
    return nan;
}

} // namespace fuzzy::eval
