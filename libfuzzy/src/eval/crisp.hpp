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
#include <vector>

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

/// sigmoid_prepared at a degree w > macheps, where is_eq(w, 0.0) is false: the same bits, with
/// is_eq(w, 1.0) written as |w − 1| < macheps (the same for every w: w == 1 gives w − 1 = +0, NaN
/// fails both). (Not in sigmoid_prepared: there it moved GCC's inlining of the Gaussian in
/// shapes::evaluate.)
[[nodiscard]] inline double sigmoid_above_macheps(double inflection, double neg_slope, double at_one, double w) noexcept {
    if (std::abs(w - 1.0) < macheps) return at_one;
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

/// s_shape and z_shape with the second branch's membership mb given (second_root_past): the same
/// operations otherwise, the second root only when it is the one returned. (Apart from them:
/// sharing their code moved GCC's inlining in the weighted evaluator's other instance.)
[[nodiscard]] inline double s_shape_past(const model::SShape& s, double w, double height, double mb) noexcept {
    const double diff = s.end - s.start;
    const double a = s.start + std::sqrt(0.5 * w * diff * diff);
    if (std::abs(w - height * shapes::pi_left(a, s.start, s.end)) < std::abs(w - mb)) return a;
    return s.end + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
}

[[nodiscard]] inline double z_shape_past(const model::ZShape& z, double w, double height, double mb) noexcept {
    const double diff = z.end - z.start;
    const double a = z.start + std::sqrt(-0.5 * (w - 1.0) * diff * diff);
    if (std::abs(w - height * shapes::pi_right(a, z.start, z.end)) < std::abs(w - mb)) return a;
    return z.end + std::sqrt(0.5 * w * diff * diff);
}

/// Whether the second root b = end + √… of s_shape and z_shape (b ≥ end, or NaN) lies past the
/// shape for every degree: start < end and 0.5·(start + end) < end, so pi_left(b) takes none of
/// its first three branches and gives 1, pi_right(b) gives 0. Then the second branch's membership
/// is the constant height·1 or height·0 (the same bits).
[[nodiscard]] inline bool second_root_past(double start, double end) noexcept { return start < end && 0.5 * (start + end) < end; }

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

/// The position of a unary operator in Step::Code's run from negate to round.
[[nodiscard]] inline int unary_index(Op op) noexcept {
    switch (op) {
    case Op::negate: return 0;
    case Op::exp: return 1;
    case Op::ln: return 2;
    case Op::log10: return 3;
    case Op::sin: return 4;
    case Op::cos: return 5;
    case Op::tan: return 6;
    case Op::asin: return 7;
    case Op::acos: return 8;
    case Op::atan: return 9;
    case Op::sinh: return 10;
    case Op::cosh: return 11;
    case Op::tanh: return 12;
    case Op::sqrt: return 13;
    case Op::abs: return 14;
    case Op::floor: return 15;
    case Op::ceil: return 16;
    default: return 17; // round
    }
}

/// The position of a binary operator in Step::Code's runs add, subtract, multiply, divide, binary.
[[nodiscard]] inline int binary_index(Op op) noexcept {
    switch (op) {
    case Op::add: return 0;
    case Op::subtract: return 1;
    case Op::multiply: return 2;
    case Op::divide: return 3;
    default: return 4;
    }
}

/// The largest stack a tape that checked() accepts may need (run_steps' `stack`).
inline constexpr std::size_t max_depth = 32;

/// Whether compile_steps may compile the tape: it never pops an empty stack, ends with one value,
/// needs at most max_depth entries and reads only variables below variable_count.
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

/// A step of a compiled tape (compile_steps): the top of the tape's stack is an accumulator `acc`,
/// the rest a stack, and a leaf that feeds a binary operator directly is that step's operand.
struct Step {
    enum class Code : std::uint8_t {
        load_variable, load_number, ///< acc = the leaf (the stack is empty)
        push_variable, push_number, ///< stack[top++] = acc; acc = the leaf
        add, subtract, multiply, divide, binary, ///< acc = stack[--top] ∘ acc
        add_variable, subtract_variable, multiply_variable, divide_variable, binary_variable, ///< acc ∘= the variable
        add_number, subtract_number, multiply_number, divide_number, binary_number,             ///< acc ∘= the number
        negate, exp, ln, log10, sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, sqrt, abs, floor, ceil,
        round, ///< acc = f(acc)
        end,   ///< the value is acc
    };
    Code code = Code::load_number;
    Op op = Op::number; ///< binary*: the operator
    std::uint32_t variable = 0;
    double value = 0.0;
};

/// The steps of a tape that checked() accepts, with `argument` leaves read as that number: the
/// operations of evaluate_expression in its order on the same operands (only where they are read
/// from changes), so run_steps gives its bits. A unary or binary operator of numbers only is
/// computed here, by the same unary() and binary() it calls.
[[nodiscard]] inline std::vector<Step> compile_steps(const model::Expression& e, double argument) {
    using Code = Step::Code;
    std::vector<Step> steps;
    bool live = false;        // acc holds a value
    bool pending = false;     // `leaf` is read but not yet emitted
    Step leaf;
    const auto is_number = [&] {
        return !steps.empty() && (steps.back().code == Code::load_number || steps.back().code == Code::push_number);
    };
    const auto flush = [&] {
        if (!pending) return;
        const bool number = leaf.code == Code::load_number;
        if (live) leaf.code = number ? Code::push_number : Code::push_variable;
        steps.push_back(leaf);
        live = true;
        pending = false;
    };
    for (const auto& node : e.tape) {
        switch (arity(node.op)) {
        case Arity::leaf:
            flush();
            leaf = {};
            if (node.op == Op::variable) {
                leaf.code = Code::load_variable;
                leaf.variable = static_cast<std::uint32_t>(model::index(node.variable));
            } else {
                leaf.code = Code::load_number;
                leaf.value = node.op == Op::number ? node.value : argument;
            }
            pending = true;
            break;
        case Arity::unary:
            flush();
            if (is_number()) {
                steps.back().value = unary(node.op, steps.back().value);
            } else {
                Step s;
                s.code = static_cast<Code>(static_cast<int>(Code::negate) + unary_index(node.op));
                steps.push_back(s);
            }
            break;
        case Arity::binary: {
            const int k = binary_index(node.op);
            if (pending) {
                if (leaf.code == Code::load_number && is_number()) {
                    steps.back().value = binary(node.op, steps.back().value, leaf.value);
                } else {
                    Step s = leaf;
                    const int base = leaf.code == Code::load_number ? static_cast<int>(Code::add_number)
                                                                    : static_cast<int>(Code::add_variable);
                    s.code = static_cast<Code>(base + k);
                    s.op = node.op;
                    steps.push_back(s);
                }
                pending = false;
            } else {
                Step s;
                s.code = static_cast<Code>(static_cast<int>(Code::add) + k);
                s.op = node.op;
                steps.push_back(s);
            }
            break;
        }
        }
    }
    flush();
    Step last;
    last.code = Code::end;
    steps.push_back(last);
    return steps;
}

/// A tape's value from its compile_steps (up to its `end` step), as evaluate_expression computes
/// it without the checks; `stack` holds max_depth doubles.
[[nodiscard, gnu::always_inline]] inline double run_steps(const Step* step, const double* variable_values,
                                                          double* stack) noexcept {
    using Code = Step::Code;
    double acc = 0.0;
    std::size_t top = 0;
    for (;; ++step) {
        const Step& s = *step;
        switch (s.code) {
        case Code::load_variable: acc = variable_values[s.variable]; break;
        case Code::load_number: acc = s.value; break;
        case Code::push_variable: stack[top++] = acc; acc = variable_values[s.variable]; break;
        case Code::push_number: stack[top++] = acc; acc = s.value; break;
        case Code::add: acc = stack[--top] + acc; break;
        case Code::subtract: acc = stack[--top] - acc; break;
        case Code::multiply: acc = stack[--top] * acc; break;
        case Code::divide: acc = stack[--top] / acc; break;
        case Code::binary: --top; acc = binary(s.op, stack[top], acc); break;
        case Code::add_variable: acc = acc + variable_values[s.variable]; break;
        case Code::subtract_variable: acc = acc - variable_values[s.variable]; break;
        case Code::multiply_variable: acc = acc * variable_values[s.variable]; break;
        case Code::divide_variable: acc = acc / variable_values[s.variable]; break;
        case Code::binary_variable: acc = binary(s.op, acc, variable_values[s.variable]); break;
        case Code::add_number: acc = acc + s.value; break;
        case Code::subtract_number: acc = acc - s.value; break;
        case Code::multiply_number: acc = acc * s.value; break;
        case Code::divide_number: acc = acc / s.value; break;
        case Code::binary_number: acc = binary(s.op, acc, s.value); break;
        case Code::negate: acc = unary(Op::negate, acc); break;
        case Code::exp: acc = unary(Op::exp, acc); break;
        case Code::ln: acc = unary(Op::ln, acc); break;
        case Code::log10: acc = unary(Op::log10, acc); break;
        case Code::sin: acc = unary(Op::sin, acc); break;
        case Code::cos: acc = unary(Op::cos, acc); break;
        case Code::tan: acc = unary(Op::tan, acc); break;
        case Code::asin: acc = unary(Op::asin, acc); break;
        case Code::acos: acc = unary(Op::acos, acc); break;
        case Code::atan: acc = unary(Op::atan, acc); break;
        case Code::sinh: acc = unary(Op::sinh, acc); break;
        case Code::cosh: acc = unary(Op::cosh, acc); break;
        case Code::tanh: acc = unary(Op::tanh, acc); break;
        case Code::sqrt: acc = unary(Op::sqrt, acc); break;
        case Code::abs: acc = unary(Op::abs, acc); break;
        case Code::floor: acc = unary(Op::floor, acc); break;
        case Code::ceil: acc = unary(Op::ceil, acc); break;
        case Code::round: acc = unary(Op::round, acc); break;
        case Code::end: return acc;
        default: __builtin_unreachable();
        }
    }
}

} // namespace fuzzy::eval::expression
