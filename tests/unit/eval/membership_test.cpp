// SPDX-License-Identifier: MIT
#include "eval/crisp.hpp"
#include "eval/fast_exp.hpp"
#include "eval/fast_pow.hpp"
#include "eval/membership.hpp"
#include "eval/shapes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace fuzzy::eval {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Row {
    std::string name;
    model::Membership shape;
    double x;
    double expected; // NaN = expect NaN
};

void PrintTo(const Row& r, std::ostream* os) { *os << r.name << " at " << r.x; }

class MembershipTable : public ::testing::TestWithParam<Row> {};

TEST_P(MembershipTable, MatchesFormula) {
    const Row& r = GetParam();
    const double got = membership(r.shape, r.x);
    if (std::isnan(r.expected)) {
        EXPECT_TRUE(std::isnan(got)) << got;
    } else {
        EXPECT_NEAR(got, r.expected, 1e-15 * std::max(1.0, std::abs(r.expected))) << r.name << " x=" << r.x;
    }
}

const double e = std::exp(1.0);

std::vector<Row> rows() {
    using namespace model;
    const double s2 = 1.0 / (1.0 + std::exp(-2.0)); // sigmoid(1) with slope 2
    return {
        {"triangle left foot", Triangle{0, 5, 10}, 0, 0},
        {"triangle rising", Triangle{0, 5, 10}, 2.5, 0.5},
        {"triangle peak", Triangle{0, 5, 10}, 5, 1},
        {"triangle falling", Triangle{0, 5, 10}, 7.5, 0.5},
        {"triangle outside", Triangle{0, 5, 10}, 11, 0},
        {"triangle nan", Triangle{0, 5, 10}, nan, nan},
        {"triangle -inf", Triangle{0, 5, 10}, -inf, 0},
        {"triangle +inf", Triangle{0, 5, 10}, inf, 0},
        {"triangle vertical left a==b at b", Triangle{0, 0, 4}, 0, 1},
        {"triangle vertical left a==b", Triangle{0, 0, 4}, 1, 0.75},
        {"triangle vertical right b==c", Triangle{0, 4, 4}, 4, 1},
        {"triangle degenerate a==b==c", Triangle{2, 2, 2}, 2, 1},
        {"triangle degenerate off", Triangle{2, 2, 2}, 2.1, 0},
        {"triangle open left", Triangle{-inf, 0, 1}, -1e300, 1},
        {"triangle open right", Triangle{0, 1, inf}, inf, 1},
        {"trapezoid rising", Trapezoid{0, 2, 4, 8}, 1, 0.5},
        {"trapezoid plateau start", Trapezoid{0, 2, 4, 8}, 2, 1},
        {"trapezoid plateau end", Trapezoid{0, 2, 4, 8}, 4, 1},
        {"trapezoid falling", Trapezoid{0, 2, 4, 8}, 6, 0.5},
        {"trapezoid right foot", Trapezoid{0, 2, 4, 8}, 8, 0},
        {"trapezoid vertical a==b", Trapezoid{0, 0, 4, 8}, 0, 1},
        {"trapezoid vertical c==d at d", Trapezoid{0, 2, 4, 4}, 4, 1},
        {"trapezoid open right", Trapezoid{0, 2, 4, inf}, inf, 1},
        {"trapezoid open left", Trapezoid{-inf, -inf, 0, 1}, -inf, 1},
        {"trapezoid nan", Trapezoid{0, 2, 4, 8}, nan, nan},
        {"rectangle inside", Rectangle{1, 2}, 1.5, 1},
        {"rectangle start", Rectangle{1, 2}, 1, 1},
        {"rectangle end", Rectangle{1, 2}, 2, 1},
        {"rectangle outside", Rectangle{1, 2}, 2.0000001, 0},
        {"rectangle +inf", Rectangle{1, 2}, inf, 0},
        {"ramp rising below", Ramp{0, 10}, -1, 0},
        {"ramp rising start", Ramp{0, 10}, 0, 0},
        {"ramp rising mid", Ramp{0, 10}, 2.5, 0.25},
        {"ramp rising end", Ramp{0, 10}, 10, 1},
        {"ramp rising +inf", Ramp{0, 10}, inf, 1},
        {"ramp falling mid", Ramp{10, 0}, 2.5, 0.75},
        {"ramp falling -inf", Ramp{10, 0}, -inf, 1},
        {"ramp falling +inf", Ramp{10, 0}, inf, 0},
        {"ramp zero width", Ramp{3, 3}, 3, 0},
        {"points flat left", Points{{1, 4}, {0.5, 0}}, -5, 0.5},
        {"points -inf", Points{{1, 4}, {0.5, 0}}, -inf, 0.5},
        {"points interpolate", Points{{1, 4, 6, 9}, {0, 1, 1, 0}}, 2.5, 0.5},
        {"points vertex", Points{{1, 4, 6, 9}, {0, 1, 1, 0}}, 6, 1},
        {"points flat right", Points{{0, 1, 3}, {1, 1, 0.2}}, 100, 0.2},
        {"points +inf", Points{{0, 1, 3}, {1, 1, 0.2}}, inf, 0.2},
        {"points nan", Points{{0, 1}, {0, 1}}, nan, nan},
        {"singleton at", Singleton{3}, 3, 1},
        {"singleton off", Singleton{3}, 3.0000000001, 0},
        {"singletons at", Singletons{{1, 2}, {0.3, 0.7}}, 2, 0.7},
        {"singletons off", Singletons{{1, 2}, {0.3, 0.7}}, 1.5, 0},
        {"gaussian mean", Gaussian{1, 2}, 1, 1},
        {"gaussian one sd", Gaussian{1, 2}, 3, std::exp(-0.5)},
        {"gaussian -inf", Gaussian{1, 2}, -inf, 0},
        {"gaussian +inf", Gaussian{1, 2}, inf, 0},
        {"gaussian zero sd", Gaussian{1, 0}, 1, 1},
        {"gaussian nan", Gaussian{1, 2}, nan, nan},
        {"gaussian product between", GaussianProduct{0, 1, 2, 1}, 1, 1},
        {"gaussian product left", GaussianProduct{0, 1, 2, 1}, -1, std::exp(-0.5)},
        {"gaussian product right", GaussianProduct{0, 1, 2, 1}, 4, std::exp(-2.0)},
        {"gaussian product crossed", GaussianProduct{2, 1, 0, 1}, 1, std::exp(-0.5) * std::exp(-0.5)},
        {"gaussian product +inf", GaussianProduct{0, 1, 2, 1}, inf, 0},
        {"gauss2 between", Gauss2{0, 1, 2, 1}, 1, 1},
        {"gauss2 left", Gauss2{0, 1, 2, 1}, -2, std::exp(-2.0)},
        {"gauss2 crossed uses left", Gauss2{2, 1, 0, 1}, 1, std::exp(-0.5)},
        {"bell center", Bell{0, 2, 3}, 0, 1},
        {"bell at width", Bell{0, 2, 3}, 2, 0.5},
        {"bell twice width", Bell{0, 2, 1}, 4, 1.0 / (1.0 + 4.0)},
        {"bell +inf", Bell{0, 2, 3}, inf, 0},
        {"cosine center", Cosine{5, 4}, 5, 1},
        {"cosine quarter", Cosine{5, 4}, 6, 0.5},
        {"cosine edge", Cosine{5, 4}, 7, 0},
        {"cosine outside", Cosine{5, 4}, 7.5, 0},
        {"cosine -inf", Cosine{5, 4}, -inf, 0},
        {"sigmoid inflection", Sigmoid{1, 2}, 1, 0.5},
        {"sigmoid one above", Sigmoid{0, 2}, 1, s2},
        {"sigmoid +inf", Sigmoid{0, 2}, inf, 1},
        {"sigmoid -inf", Sigmoid{0, 2}, -inf, 0},
        {"sigmoid falling +inf", Sigmoid{0, -2}, inf, 0},
        {"sigmoid zero slope", Sigmoid{0, 0}, inf, 0.5},
        {"sigmoid difference", SigmoidDifference{0, 2, 2, 1, false}, 1,
         std::abs(s2 - 0.5)},
        {"sigmoid difference abs", SigmoidDifference{1, 2, 2, 0, false}, 1, std::abs(0.5 - s2)},
        {"sigmoid difference clamped", SigmoidDifference{1, 2, 2, 0, true}, 1, 0},
        {"sigmoid difference +inf", SigmoidDifference{0, 2, 2, 1, false}, inf, 0},
        {"sigmoid product", SigmoidProduct{0, 2, -2, 2}, 1, s2 * s2},
        {"sigmoid product -inf", SigmoidProduct{0, 2, -2, 2}, -inf, 0},
        {"pi shape foot", PiShape{0, 2, 4, 6}, 0, 0},
        {"pi shape quarter", PiShape{0, 2, 4, 6}, 0.5, 2.0 * 0.25 * 0.25},
        {"pi shape mid rise", PiShape{0, 2, 4, 6}, 1, 0.5},
        {"pi shape upper rise", PiShape{0, 2, 4, 6}, 1.5, 1.0 - 2.0 * 0.25 * 0.25},
        {"pi shape top", PiShape{0, 2, 4, 6}, 3, 1},
        {"pi shape mid fall", PiShape{0, 2, 4, 6}, 5, 0.5},
        {"pi shape lower fall", PiShape{0, 2, 4, 6}, 5.5, 2.0 * 0.25 * 0.25},
        {"pi shape +inf", PiShape{0, 2, 4, 6}, inf, 0},
        {"s shape start", SShape{0, 4}, 0, 0},
        {"s shape mid", SShape{0, 4}, 2, 0.5},
        {"s shape 3", SShape{0, 4}, 3, 1.0 - 2.0 / 16.0},
        {"s shape +inf", SShape{0, 4}, inf, 1},
        {"z shape mid", ZShape{0, 4}, 2, 0.5},
        {"z shape 1", ZShape{0, 4}, 1, 1.0 - 2.0 / 16.0},
        {"z shape -inf", ZShape{0, 4}, -inf, 1},
        {"spike center", Spike{0, 10}, 0, 1},
        {"spike one", Spike{0, 10}, 1, 1.0 / e},
        {"spike -inf", Spike{0, 10}, -inf, 0},
        {"binary rising at start", Binary{2, inf}, 2, 1},
        {"binary rising below", Binary{2, inf}, 1.9, 0},
        {"binary falling", Binary{2, -inf}, 1, 1},
        {"binary falling above", Binary{2, -inf}, 3, 0},
        {"binary +inf", Binary{2, inf}, inf, 1},
        {"concave rising end", Concave{0, 1}, 1, 1},
        {"concave rising inflection", Concave{0, 1}, 0, 0.5},
        {"concave rising far", Concave{0, 1}, -2, 0.25},
        {"concave rising -inf", Concave{0, 1}, -inf, 0},
        {"concave falling inflection", Concave{1, 0}, 1, 0.5},
        {"concave falling +inf", Concave{1, 0}, inf, 0},
        {"constant", Constant{0.3}, 17, 0.3},
        {"constant nan", Constant{0.3}, nan, nan},
    };
}

INSTANTIATE_TEST_SUITE_P(Shapes, MembershipTable, ::testing::ValuesIn(rows()));

model::Expression expr(std::vector<model::Expression::Node> tape) {
    model::Expression e;
    e.tape = std::move(tape);
    return e;
}

using Op = model::Expression::Op;
model::Expression::Node num(double v) { return {Op::number, v, model::VariableId::none}; }
model::Expression::Node var(std::uint32_t i) { return {Op::variable, 0.0, static_cast<model::VariableId>(i)}; }
model::Expression::Node op(Op o) { return {o, 0.0, model::VariableId::none}; }

TEST(Expression, EvaluatesPostfixTape) {
    // 2 * v0 + sin(v1) − x^2
    const auto e = expr({num(2), var(0), op(Op::multiply), var(1), op(Op::sin), op(Op::add),
                         op(Op::argument), num(2), op(Op::power), op(Op::subtract)});
    const std::vector<double> vars{1.5, 0.5};
    std::vector<double> stack(stack_size(e));
    EXPECT_EQ(stack_size(e), 3u);
    EXPECT_DOUBLE_EQ(evaluate_expression(e, vars, 3.0, stack), 3.0 + std::sin(0.5) - 9.0);
    // a too-small stack is NaN, not a crash
    std::vector<double> small(1);
    EXPECT_TRUE(std::isnan(evaluate_expression(e, vars, 3.0, small)));
    // unknown variable index
    const auto bad = expr({var(7)});
    std::vector<double> s1(1);
    EXPECT_TRUE(std::isnan(evaluate_expression(bad, vars, 0.0, s1)));
    // malformed tape
    const auto malformed = expr({op(Op::add)});
    EXPECT_TRUE(std::isnan(evaluate_expression(malformed, vars, 0.0, s1)));
}

TEST(Expression, TwoArgumentFunctions) {
    const std::vector<double> none;
    std::vector<double> stack(4);
    EXPECT_DOUBLE_EQ(evaluate_expression(expr({num(3), num(5), op(Op::min)}), none, 0, stack), 3);
    EXPECT_DOUBLE_EQ(evaluate_expression(expr({num(3), num(5), op(Op::max)}), none, 0, stack), 5);
    EXPECT_DOUBLE_EQ(evaluate_expression(expr({num(7), num(5), op(Op::modulo)}), none, 0, stack), 2);
    EXPECT_DOUBLE_EQ(evaluate_expression(expr({num(1), num(1), op(Op::atan2)}), none, 0, stack),
                     std::numbers::pi / 4);
    EXPECT_DOUBLE_EQ(evaluate_expression(expr({num(2), op(Op::negate), op(Op::abs)}), none, 0, stack), 2);
}

TEST(ExpressionSteps, FuseLeavesAndFoldNumbers) {
    using Code = expression::Step::Code;
    const auto codes = [](const model::Expression& e) {
        std::vector<Code> c;
        for (const auto& s : expression::compile_steps(e, shapes::nan)) c.push_back(s.code);
        return c;
    };
    // sin(v0) / v0, fabs(v0 - v1): a leaf feeding an operator is its operand
    EXPECT_EQ(codes(expr({var(0), op(Op::sin), var(0), op(Op::divide)})),
              (std::vector<Code>{Code::load_variable, Code::sin, Code::divide_variable, Code::end}));
    EXPECT_EQ(codes(expr({var(0), var(1), op(Op::subtract), op(Op::abs)})),
              (std::vector<Code>{Code::load_variable, Code::subtract_variable, Code::abs, Code::end}));
    // (2 + 3) * v0, -(4) ^ v1 - v0 * 0.5: operators of numbers only are computed once
    const auto folded = expression::compile_steps(expr({num(2), num(3), op(Op::add), var(0), op(Op::multiply)}), 0.0);
    ASSERT_EQ(folded.size(), 3u);
    EXPECT_EQ(folded[0].code, Code::load_number);
    EXPECT_EQ(folded[0].value, 5.0);
    EXPECT_EQ(folded[1].code, Code::multiply_variable);
    EXPECT_EQ(codes(expr({num(4), op(Op::negate), var(1), op(Op::pow), var(0), num(0.5), op(Op::multiply),
                          op(Op::subtract)})),
              (std::vector<Code>{Code::load_number, Code::binary_variable, Code::push_variable, Code::multiply_number,
                                 Code::subtract, Code::end}));
    // the argument is a number
    const auto arg = expression::compile_steps(expr({op(Op::argument), num(2), op(Op::divide)}), 3.0);
    ASSERT_EQ(arg.size(), 2u);
    EXPECT_EQ(arg[0].value, 1.5);
}

// Random well-formed tapes over every operator, variables and numbers including ±0, ±inf and
// NaN: run_steps over compile_steps gives evaluate_expression's bits (NaN for NaN).
TEST(ExpressionSteps, BitIdenticalToTheTape) {
    const std::vector<Op> unary_ops{Op::negate, Op::exp, Op::ln, Op::log10, Op::sin, Op::cos, Op::tan,
                                    Op::asin, Op::acos, Op::atan, Op::sinh, Op::cosh, Op::tanh, Op::sqrt,
                                    Op::abs, Op::floor, Op::ceil, Op::round};
    const std::vector<Op> binary_ops{Op::add, Op::subtract, Op::multiply, Op::divide, Op::power, Op::modulo,
                                     Op::pow, Op::atan2, Op::fmod, Op::min, Op::max};
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<double> numbers{0.0, -0.0, 1.0, -2.5, 0.5, 3.0, 1e-300, 1e300, inf, -inf, shapes::nan};
    std::mt19937_64 rng(20261223);
    const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    std::uniform_real_distribution<double> real(-4.0, 4.0);
    std::size_t with_push = 0, finite = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        std::vector<model::Expression::Node> tape;
        std::size_t depth = 0;
        const std::size_t length = 1 + pick(14);
        while (tape.size() < length || depth > 1) {
            const std::size_t r = pick(10);
            if (depth < 2 && (depth == 0 || r < 5) && tape.size() < length && depth < 8) {
                const std::size_t k = pick(5);
                tape.push_back(k == 0 ? num(numbers[pick(numbers.size())])
                                      : k == 1 ? op(Op::argument) : k == 2 ? num(real(rng)) : var(static_cast<std::uint32_t>(pick(3))));
                ++depth;
            } else if (r < 3 || depth < 2) {
                tape.push_back(op(unary_ops[pick(unary_ops.size())]));
            } else {
                tape.push_back(op(binary_ops[pick(binary_ops.size())]));
                --depth;
            }
        }
        const auto e = expr(tape);
        ASSERT_TRUE(expression::checked(e, 3));
        const bool min_max = std::any_of(tape.begin(), tape.end(),
                                         [](const auto& n) { return n.op == Op::min || n.op == Op::max; });
        const auto steps = expression::compile_steps(e, shapes::nan);
        for (const auto& s : steps) with_push += s.code == expression::Step::Code::push_variable ||
                                                s.code == expression::Step::Code::push_number;
        for (int row = 0; row < 8; ++row) {
            std::vector<double> vars(3);
            for (auto& v : vars) v = pick(4) == 0 ? numbers[pick(numbers.size())] : real(rng);
            std::vector<double> stack(expression::max_depth);
            double steps_stack[expression::max_depth];
            const double want = evaluate_expression(e, vars, shapes::nan, stack);
            const double got = expression::run_steps(steps.data(), vars.data(), steps_stack);
            // Any NaN is the same NaN, and with min or max in the tape +0 is -0: the sign of a NaN
            // and fmin/fmax of +0 and -0 follow the operand order GCC picks for these commutative
            // operations, which may differ between two copies of the same code.
            ASSERT_TRUE((std::isnan(got) && std::isnan(want)) ||
                        std::bit_cast<std::uint64_t>(got) == std::bit_cast<std::uint64_t>(want) ||
                        (min_max && got == want))
                << "trial " << trial << " row " << row << ": " << got << " vs " << want;
            finite += std::isfinite(want);
        }
    }
    // the tapes exercised the stack
    EXPECT_GT(with_push, 500u);
    EXPECT_GT(finite, 8000u);
}

TEST(CrispValue, ConstantLinearFunctionSingleton) {
    const std::vector<double> vars{2.0, 3.0};
    EXPECT_EQ(crisp_value(model::Constant{4.5}, vars), 4.5);
    model::Linear lin{{0.5, -1.0}, {model::VariableId{0}, model::VariableId{1}}, 10.0};
    EXPECT_DOUBLE_EQ(crisp_value(lin, vars), 10.0 + 1.0 - 3.0);
    model::Function f{expr({var(0), var(1), op(Op::multiply)})};
    EXPECT_DOUBLE_EQ(crisp_value(f, vars), 6.0);
    EXPECT_EQ(crisp_value(model::Singleton{7}, vars), 7);
    EXPECT_TRUE(std::isnan(crisp_value(model::Triangle{0, 1, 2}, vars)));
    // Linear as a membership without inputs is NaN
    EXPECT_TRUE(std::isnan(membership(lin, 1.0)));
    // a Function membership of x
    model::Function fx{expr({op(Op::argument), num(2), op(Op::divide)})};
    EXPECT_DOUBLE_EQ(membership(fx, 1.0), 0.5);
}

TEST(Tsukamoto, Fuzzylite60Inverses) {
    // Ramp: linear scale of the degree onto [start, end]
    EXPECT_DOUBLE_EQ(tsukamoto(model::Ramp{0, 10}, 0.25, 0, 10), 2.5);
    EXPECT_DOUBLE_EQ(tsukamoto(model::Ramp{10, 0}, 0.25, 0, 10), 7.5);
    // Sigmoid: b + ln(1/w − 1)/−a, range ends at degrees 0 and 1
    EXPECT_NEAR(tsukamoto(model::Sigmoid{5, 2}, 0.5, 0, 10), 5.0, 1e-15);
    const double z = tsukamoto(model::Sigmoid{5, 2}, 0.8, 0, 10);
    EXPECT_NEAR(membership(model::Sigmoid{5, 2}, z), 0.8, 1e-14);
    EXPECT_EQ(tsukamoto(model::Sigmoid{5, 2}, 1.0, 0, 10), 10);
    EXPECT_EQ(tsukamoto(model::Sigmoid{5, 2}, 0.0, 0, 10), 0);
    EXPECT_EQ(tsukamoto(model::Sigmoid{5, -2}, 1.0, 0, 10), 0);
    // SShape / ZShape invert their membership on the half where fuzzylite's first root is right
    for (double w : {0.1, 0.3, 0.5})
        EXPECT_NEAR(membership(model::SShape{0, 4}, tsukamoto(model::SShape{0, 4}, w, 0, 4)), w, 1e-12);
    for (double w : {0.5, 0.7, 0.9})
        EXPECT_NEAR(membership(model::ZShape{0, 4}, tsukamoto(model::ZShape{0, 4}, w, 0, 4)), w, 1e-12);
    // fuzzylite 6.0's second root is end + √(…) (past the end): reproduced, not corrected
    EXPECT_DOUBLE_EQ(tsukamoto(model::SShape{0, 4}, 0.7, 0, 4), std::sqrt(0.5 * 0.7 * 16));
    EXPECT_DOUBLE_EQ(tsukamoto(model::SShape{0, 4}, 0.9, 0, 4), 4 + std::sqrt(0.5 * 0.1 * 16));
    EXPECT_DOUBLE_EQ(tsukamoto(model::ZShape{0, 4}, 0.1, 0, 4), 4 + std::sqrt(0.5 * 0.1 * 16));
    // Concave 6.0 quirk: (i − e)/μ(w) + 2e − i with μ evaluated at w
    const model::Concave c{0, 1};
    const double mu = membership(c, 0.4);
    EXPECT_DOUBLE_EQ(tsukamoto(c, 0.4, 0, 1), (0.0 - 1.0) / mu + 2.0);
    EXPECT_TRUE(std::isnan(tsukamoto(model::Triangle{0, 1, 2}, 0.5, 0, 2)));
}

TEST(ModelFunctions, Classification) {
    EXPECT_TRUE(model::is_piecewise_linear(model::Triangle{0, 1, 2}));
    EXPECT_TRUE(model::is_piecewise_linear(model::Points{{0, 1}, {0, 1}}));
    EXPECT_FALSE(model::is_piecewise_linear(model::Gaussian{0, 1}));
    EXPECT_TRUE(model::is_crisp_value(model::Constant{1}));
    EXPECT_TRUE(model::is_crisp_value(model::Singleton{1}));
    EXPECT_FALSE(model::is_crisp_value(model::Ramp{0, 1}));
    EXPECT_TRUE(model::is_monotonic(model::Ramp{0, 1}));
    EXPECT_TRUE(model::is_monotonic(model::Concave{0, 1}));
    EXPECT_FALSE(model::is_monotonic(model::Gaussian{0, 1}));
}

} // namespace
} // namespace fuzzy::eval

namespace fuzzy::eval {
namespace {

/// Distance in units in the last place between two finite non-negative doubles.
std::uint64_t ulps(double a, double b) {
    const auto ia = std::bit_cast<std::uint64_t>(a), ib = std::bit_cast<std::uint64_t>(b);
    return ia > ib ? ia - ib : ib - ia;
}

// A Bell whose 2·slope is a whole number up to 64 is computed by squarings (shapes::bell): the
// power's relative error is at most (n − 1)·2⁻⁵³ (each squaring doubles the error before it), so
// within n ulps of std::pow (itself within 1). Measured: 1 ulp for n ≤ 3, 4 for n = 8.
TEST(BellWholeExponent, SquaringsAgreeWithPow) {
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (unsigned n = 1; n <= 64; ++n) {
        std::uint64_t worst = 0;
        for (int i = 0; i < 4000; ++i) {
            // t spread over [0, 2^(640/n)) so that tⁿ stays finite and normal
            const double t = std::exp2(unit(random) * 600.0 / n - 300.0 / n);
            const double whole = shapes::whole_power(t, n), p = std::pow(t, static_cast<double>(n));
            ASSERT_TRUE(std::isfinite(p) && p > 0.0) << t << "^" << n;
            worst = std::max(worst, ulps(whole, p));
        }
        EXPECT_LE(worst, n) << "n = " << n;
        if (n <= 8) {
            EXPECT_LE(worst, n <= 3 ? 1u : n <= 4 ? 2u : 4u) << "n = " << n;
        }
    }
    EXPECT_EQ(shapes::whole_power(inf, 4), inf);
    EXPECT_EQ(shapes::whole_power(0.0, 4), 0.0);
    EXPECT_TRUE(std::isnan(shapes::whole_power(nan, 4)));
}

// whole_power's unrolled exponents (1, 2, 3, 4, 6, 8, 16) are its loop's products in its order: the
// same bits as the loop, for every n ≤ 64, over 20 000 bases of every magnitude, ±0, ±∞, NaN and
// subnormals.
TEST(WholePower, UnrolledEqualsTheLoop) {
    // The loop's products: r takes the squarings t^(2^k) of the set bits of n, lowest first.
    const auto loop = [](double t, unsigned n) {
        double r = 1.0;
        for (double square = t; n != 0; n >>= 1u, square *= square) r = (n & 1u) ? r * square : r;
        return r;
    };
    const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
    std::mt19937_64 random(31);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> ts = {0.0, -0.0, 1.0, 0.5, 2.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e300,
                              std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()};
    for (int i = 0; i < 20000; ++i) ts.push_back(std::exp2(80.0 * unit(random) - 40.0) * (i % 5 == 0 ? -1.0 : 1.0));
    for (const double t : ts)
        for (unsigned n = 1; n <= 64; ++n) {
            const double got = shapes::whole_power(t, n), want = loop(t, n);
            ASSERT_TRUE(bits(got) == bits(want) || (std::isnan(got) && std::isnan(want))) << t << " ^ " << n;
        }
}

TEST(BellWholeExponent, WhichSlopesTakeIt) {
    EXPECT_EQ(shapes::bell_whole_exponent(0.5), 1u);
    EXPECT_EQ(shapes::bell_whole_exponent(1.0), 2u);
    EXPECT_EQ(shapes::bell_whole_exponent(2.0), 4u);
    EXPECT_EQ(shapes::bell_whole_exponent(4.0), 8u);
    EXPECT_EQ(shapes::bell_whole_exponent(32.0), 64u);
    EXPECT_EQ(shapes::bell_whole_exponent(32.5), 0u);
    EXPECT_EQ(shapes::bell_whole_exponent(2.151), 0u);
    EXPECT_EQ(shapes::bell_whole_exponent(0.0), 0u);
    EXPECT_EQ(shapes::bell_whole_exponent(-2.0), 0u);
    EXPECT_EQ(shapes::bell_whole_exponent(nan), 0u);
    EXPECT_EQ(shapes::bell_whole_exponent(inf), 0u);
}

// The Bell membership itself, against the pow formula it replaces: a few ulps for the usual slopes.
TEST(BellWholeExponent, MembershipWithinAFewUlpsOfPow) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> x_of(-20.0, 20.0);
    for (const double slope : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 8.0}) {
        const model::Bell b{1.25, 2.5, slope};
        std::uint64_t worst = 0;
        for (int i = 0; i < 20000; ++i) {
            const double x = x_of(random);
            const double old = 1.0 / (1.0 + std::pow(std::abs((x - b.center) / b.width), 2.0 * b.slope));
            const double now = membership(model::Membership{b}, x);
            if (old < std::numeric_limits<double>::min()) continue; // underflowed tails: both ~0
            worst = std::max(worst, ulps(now, old));
        }
        EXPECT_LE(worst, 2.0 * slope + 1.0) << "slope " << slope;
    }
    // Non-whole 2·slope: fast_pow, within 1 ulp of std::pow (tests/unit/eval/fast_pow_test.cpp), so
    // the membership too.
    const model::Bell b{-2.233, 1.578, 2.151};
    for (const double x : {-5.0, -2.0, 0.0, 0.5, 3.0}) {
        const double t = std::abs((x - b.center) / b.width);
        EXPECT_EQ(membership(model::Membership{b}, x), 1.0 / (1.0 + fast_pow(t, 2.0 * b.slope)));
        EXPECT_LE(ulps(membership(model::Membership{b}, x), 1.0 / (1.0 + std::pow(t, 2.0 * b.slope))), 1u);
    }
}

// fast_exp (the Gaussian's exponential) against std::exp: at most 1 ulp apart, and rarely at all.
TEST(FastExp, WithinOneUlpOfStdExp) {
    std::mt19937_64 random(13);
    std::uniform_real_distribution<double> wide(-708.0, 708.0), gaussian(-40.0, 0.0);
    std::uint64_t worst = 0;
    int differ = 0;
    constexpr int n = 400000;
    for (int i = 0; i < n; ++i) {
        const double x = i % 2 == 0 ? wide(random) : gaussian(random);
        const std::uint64_t d = ulps(fast_exp(x), std::exp(x));
        worst = std::max(worst, d);
        differ += d != 0 ? 1 : 0;
    }
    EXPECT_LE(worst, 1u);
    EXPECT_LT(differ, n / 100);
    for (const double x : {0.0, -0.0, 1e-300, -1e-300, 1.0, -1.0, 708.0, -708.0, 0.5, -0.5 * std::log(2.0)})
        EXPECT_LE(ulps(fast_exp(x), std::exp(x)), 1u) << x;
    EXPECT_EQ(fast_exp(0.0), 1.0);
    EXPECT_EQ(fast_exp(-0.0), 1.0);
    EXPECT_EQ(fast_exp(-inf), 0.0);
    EXPECT_EQ(fast_exp(inf), inf);
    EXPECT_EQ(fast_exp(-745.5), std::exp(-745.5)); // subnormal results: std::exp
    EXPECT_EQ(fast_exp(-720.0), std::exp(-720.0));
    EXPECT_TRUE(std::isnan(fast_exp(nan)));
}

// fast_exp_nonpositive is fast_exp for x ≤ 0 and NaN, and fast_exp_pair_nonpositive is it in each
// lane, bit for bit; the pair declines when a lane is below −708 or NaN (fast_exp's std::exp branch).
TEST(FastExpNonpositive, EqualsFastExpInEachLane) {
    std::mt19937_64 random(17);
    std::uniform_real_distribution<double> wide(-720.0, 0.0), gaussian(-40.0, 0.0);
    const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
    int declined = 0;
    constexpr int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double a = i % 2 == 0 ? wide(random) : gaussian(random), b = i % 3 == 0 ? wide(random) : gaussian(random);
        ASSERT_EQ(bits(fast_exp_nonpositive(a)), bits(fast_exp(a))) << a;
        Double2 r = {nan, nan};
        if (!fast_exp_pair_nonpositive(Double2{a, b}, r)) {
            ++declined;
            EXPECT_FALSE(a >= -708.0 && b >= -708.0) << a << ' ' << b;
            EXPECT_TRUE(std::isnan(r[0]) && std::isnan(r[1])); // untouched
            continue;
        }
        ASSERT_EQ(bits(r[0]), bits(fast_exp(a))) << a;
        ASSERT_EQ(bits(r[1]), bits(fast_exp(b))) << b;
    }
    EXPECT_GT(declined, 0);
    EXPECT_LT(declined, n / 10);
    for (const double x : {0.0, -0.0, -1e-300, -708.0, -0.5 * std::log(2.0), -745.5, -inf, nan}) {
        EXPECT_EQ(bits(fast_exp_nonpositive(x)), bits(fast_exp(x))) << x;
        Double2 r;
        if (x >= -708.0) {
            ASSERT_TRUE(fast_exp_pair_nonpositive(Double2{x, -1.0}, r)) << x;
            EXPECT_EQ(bits(r[0]), bits(fast_exp(x))) << x;
            EXPECT_EQ(bits(r[1]), bits(fast_exp(-1.0))) << x;
        } else {
            EXPECT_FALSE(fast_exp_pair_nonpositive(Double2{0.0, x}, r)) << x;
            EXPECT_FALSE(fast_exp_pair_nonpositive(Double2{x, 0.0}, r)) << x;
        }
    }
}

// gauss_hoisted is gauss with 2·sd² computed once: bit for bit.
TEST(GaussHoisted, EqualsGauss) {
    std::mt19937_64 random(9);
    std::uniform_real_distribution<double> x_of(-30.0, 30.0);
    for (const double sd : {0.03, 0.2, 1.5, 4.0, 1e3}) {
        const double k = 2.0 * sd * sd;
        for (int i = 0; i < 5000; ++i) {
            const double x = x_of(random);
            const double a = shapes::gauss(x, 0.004, sd), b = shapes::gauss_hoisted(x, 0.004, k);
            EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << x << ' ' << sd;
        }
    }
    EXPECT_EQ(shapes::gauss_hoisted(inf, 0.0, 2.0), 0.0);
    EXPECT_EQ(shapes::gauss_hoisted(-inf, 0.0, 2.0), 0.0);
}

} // namespace
} // namespace fuzzy::eval
