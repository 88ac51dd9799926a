// SPDX-License-Identifier: MIT
#include "eval/membership.hpp"

#include "eval/crisp.hpp"
#include "eval/fast_exp.hpp"
#include "eval/fast_pow.hpp"
#include "eval/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fuzzy::eval {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

} // namespace

namespace exp_detail {

namespace {

constexpr Double2 both(double c) noexcept { return Double2{c, c}; }

} // namespace

constexpr Constants<Double2> pair_constants = {
    both(scalar_constants.shift), both(scalar_constants.n_over_ln2), both(scalar_constants.ln2_hi),
    both(scalar_constants.ln2_lo), both(scalar_constants.c2),         both(scalar_constants.c3),
    both(scalar_constants.c4),    both(scalar_constants.c5),         both(scalar_constants.low),
};

} // namespace exp_detail

namespace pow_detail {

namespace {

constexpr Double2 both(double c) noexcept { return Double2{c, c}; }

} // namespace

// fast_pow's literals, in its order.
constexpr PairConstants pair_constants = {
    both(-0x1.62e42fefa39efp-9), both(0x1.47fd3ffa9c4dcp-17), both(-0x1.55046a1402401p-25),
    both(0x1.7a3493a990949p-33), both(-0x1.b4eb97b375f5bp-41), both(0x1.62e42fefa39efp-8),
    both(0x1.ebfbdff82c58fp-17), both(0x1.c6b08d704a0c0p-26), both(0x1.3b2ab6fba4e77p-35),
    both(0x1.5d87fe78a6731p-45), both(0x1.8p52),               both(130560.0),
};

} // namespace pow_detail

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

double evaluate_expression(const model::Expression& e, std::span<const double> variable_values,
                           double argument, std::span<double> stack) noexcept {
    using expression::Arity;
    std::size_t top = 0;
    for (const auto& node : e.tape) {
        switch (expression::arity(node.op)) {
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
            stack[top - 1] = expression::unary(node.op, stack[top - 1]);
            break;
        case Arity::binary:
            if (top < 2) return nan;
            stack[top - 2] = expression::binary(node.op, stack[top - 2], stack[top - 1]);
            --top;
            break;
        }
    }
    return top == 1 ? stack[0] : nan;
}

std::size_t stack_size(const model::Expression& e) noexcept {
    using expression::Arity;
    std::size_t top = 0, deepest = 0;
    for (const auto& node : e.tape) {
        switch (expression::arity(node.op)) {
        case Arity::leaf: deepest = std::max(deepest, ++top); break;
        case Arity::unary: break;
        case Arity::binary: if (top > 0) --top; break;
        }
    }
    return std::max<std::size_t>(deepest, 1);
}

double tsukamoto(const model::Membership& m, double degree, double range_low, double range_high,
                 double height) noexcept {
    if (const auto* r = std::get_if<model::Ramp>(&m)) return inverse::ramp(*r, degree);
    if (const auto* s = std::get_if<model::Sigmoid>(&m)) return inverse::sigmoid(*s, degree, range_low, range_high);
    if (const auto* s = std::get_if<model::SShape>(&m)) return inverse::s_shape(*s, degree, height);
    if (const auto* z = std::get_if<model::ZShape>(&m)) return inverse::z_shape(*z, degree, height);
    if (const auto* c = std::get_if<model::Concave>(&m)) return inverse::concave(*c, degree, height);
    return nan;
}

} // namespace fuzzy::eval
