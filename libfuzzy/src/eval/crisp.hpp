// SPDX-License-Identifier: MIT
#pragma once

// The crisp values of weighted (Takagi-Sugeno and Tsukamoto) output terms, inline: Tsukamoto's
// inverses of the monotonic shapes and the operators of expression tapes. eval::tsukamoto and
// eval::evaluate_expression (membership.cpp) are written with these, and so is the compiled
// evaluator, so every path computes the same bits.

#include "eval/fast_log.hpp"
#include "eval/shapes.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace fuzzy::eval::inverse {

// fuzzylite's Op::isEq tolerance, used by its Sigmoid inverse.
inline constexpr double macheps = 1e-6;

[[nodiscard]] inline bool is_eq(double a, double b) noexcept { return a == b || std::abs(a - b) < macheps; }

/// ramp() with span = end − start computed once (the same bits).
[[nodiscard]] inline double ramp_span(double start, double span, double w) noexcept { return start + w * span; }

/// Scales [0, 1] onto [start, end].
[[nodiscard]] inline double ramp(const model::Ramp& r, double w) noexcept { return ramp_span(r.start, r.end - r.start, w); }

/// sigmoid() with what does not depend on w computed once (the same bits): neg_slope = −slope,
/// at_zero and at_one the values at degrees 0 and 1 (the range's ends, by the slope's sign).
[[nodiscard]] inline double sigmoid_prepared(double inflection, double neg_slope, double at_zero, double at_one,
                                             double w) noexcept {
    if (is_eq(w, 1.0)) return at_one;
    if (is_eq(w, 0.0)) return at_zero;
    return inflection + fast_log(1.0 / w - 1.0) / neg_slope;
}

/// sigmoid()'s at_zero and at_one: a rising (or flat) sigmoid reaches the range's high end at 1.
[[nodiscard]] inline bool sigmoid_rising(double slope) noexcept { return slope > 0.0 || is_eq(slope, 0.0); }

[[nodiscard]] inline double sigmoid(const model::Sigmoid& s, double w, double range_low, double range_high) noexcept {
    const bool rising = sigmoid_rising(s.slope);
    return sigmoid_prepared(s.inflection, -s.slope, rising ? range_low : range_high, rising ? range_high : range_low, w);
}

/// Both square-root branches, keeping the one whose membership is closer to w (fuzzylite 6.0,
/// with the height-scaled membership).
[[nodiscard]] inline double s_shape(const model::SShape& s, double w, double height) noexcept {
    const double diff = s.end - s.start;
    const double a = s.start + std::sqrt(0.5 * w * diff * diff);
    const double b = s.end + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
    const double ma = height * shapes::pi_left(a, s.start, s.end);
    const double mb = height * shapes::pi_left(b, s.start, s.end);
    return std::abs(w - ma) < std::abs(w - mb) ? a : b;
}

[[nodiscard]] inline double z_shape(const model::ZShape& z, double w, double height) noexcept {
    const double diff = z.end - z.start;
    const double a = z.start + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
    const double b = z.end + std::sqrt(0.5 * w * diff * diff);
    const double ma = height * shapes::pi_right(a, z.start, z.end);
    const double mb = height * shapes::pi_right(b, z.start, z.end);
    return std::abs(w - ma) < std::abs(w - mb) ? a : b;
}

/// fuzzylite 6.0: (i − e) / μ(w) + 2e − i, with μ evaluated at the degree itself.
[[nodiscard]] inline double concave(const model::Concave& c, double w, double height) noexcept {
    const double mu = height * shapes::concave(c, w);
    return (c.inflection - c.end) / mu + 2.0 * c.end - c.inflection;
}

} // namespace fuzzy::eval::inverse

namespace fuzzy::eval::expression {

using Op = model::Expression::Op;

[[nodiscard]] inline double unary(Op op, double a) noexcept {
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
    default: return shapes::nan;
    }
}

[[nodiscard]] inline double binary(Op op, double a, double b) noexcept {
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
    default: return shapes::nan;
    }
}

enum class Arity : std::uint8_t { leaf, unary, binary };

[[nodiscard]] inline Arity arity(Op op) noexcept {
    switch (op) {
    case Op::number: case Op::variable: case Op::argument: return Arity::leaf;
    case Op::add: case Op::subtract: case Op::multiply: case Op::divide: case Op::power:
    case Op::modulo: case Op::pow: case Op::atan2: case Op::fmod: case Op::min: case Op::max:
        return Arity::binary;
    default: return Arity::unary;
    }
}

/// The largest stack a tape that checked() accepts may need in run().
inline constexpr std::size_t max_depth = 32;

/// Whether run() may evaluate the tape: it never pops an empty stack, ends with one value, needs
/// at most max_depth entries and reads only variables below variable_count. evaluate_expression
/// gives the same value as run() on such a tape.
[[nodiscard]] inline bool checked(const model::Expression& e, std::size_t variable_count) noexcept {
    std::size_t top = 0;
    for (const auto& node : e.tape) {
        switch (arity(node.op)) {
        case Arity::leaf:
            if (top >= max_depth) return false;
            if (node.op == Op::variable && model::index(node.variable) >= variable_count) return false;
            ++top;
            break;
        case Arity::unary:
            if (top < 1) return false;
            break;
        case Arity::binary:
            if (top < 2) return false;
            --top;
            break;
        }
    }
    return top == 1;
}

/// evaluate_expression without its checks, for a tape checked() accepted; `stack` holds
/// max_depth doubles.
[[nodiscard]] inline double run(const model::Expression& e, const double* variable_values, double argument,
                                double* stack) noexcept {
    std::size_t top = 0;
    for (const auto& node : e.tape) {
        switch (node.op) {
        case Op::number: stack[top++] = node.value; break;
        case Op::variable: stack[top++] = variable_values[model::index(node.variable)]; break;
        case Op::argument: stack[top++] = argument; break;
        case Op::add: --top; stack[top - 1] = stack[top - 1] + stack[top]; break;
        case Op::subtract: --top; stack[top - 1] = stack[top - 1] - stack[top]; break;
        case Op::multiply: --top; stack[top - 1] = stack[top - 1] * stack[top]; break;
        case Op::divide: --top; stack[top - 1] = stack[top - 1] / stack[top]; break;
        case Op::power: case Op::modulo: case Op::pow: case Op::atan2: case Op::fmod: case Op::min: case Op::max:
            --top;
            stack[top - 1] = binary(node.op, stack[top - 1], stack[top]);
            break;
        default: stack[top - 1] = unary(node.op, stack[top - 1]); break;
        }
    }
    return stack[0];
}

} // namespace fuzzy::eval::expression
