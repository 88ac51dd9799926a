// SPDX-License-Identifier: MIT
#pragma once

// Membership shapes as plain values. Parameter names follow fuzzylite's documentation; the
// formula of each is in docs/language.md and next to its evaluation in src/eval/membership.cpp.
// Every shape is scaled by its Term's height (fuzzylite's optional trailing parameter).

#include <fuzzy/model/ids.hpp>

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace fuzzy::model {

struct Triangle { double a, b, c; };                 ///< 0 at a, 1 at b, 0 at c
struct Trapezoid { double a, b, c, d; };             ///< 0 at a, 1 on [b, c], 0 at d
struct Rectangle { double start, end; };             ///< 1 on [start, end]
struct Ramp { double start, end; };                  ///< 0 at start, 1 at end (either direction)
/// Piecewise linear through points sorted by x, held flat at the end values outside them (IEC).
struct Points { std::vector<double> x, y; };
/// Singleton: 1 at exactly x (input side); on outputs, a spike used by weighted defuzzifiers.
struct Singleton { double x; };
/// jFuzzyLogic SINGLETONS: several singletons with degrees.
struct Singletons { std::vector<double> x, y; };
struct Gaussian { double mean, sd; };                ///< exp(−(x−mean)²/(2sd²))
/// fuzzylite GaussianProduct: left Gaussian below mean_a, right Gaussian above mean_b, their
/// product form (both factors apply when mean_a > mean_b).
struct GaussianProduct { double mean_a, sd_a, mean_b, sd_b; };
/// jFuzzyLogic / MATLAB GAUSS2 (gauss2mf): piecewise, 1 between the means.
struct Gauss2 { double mean_a, sd_a, mean_b, sd_b; };
struct Bell { double center, width, slope; };        ///< 1 / (1 + |(x−center)/width|^(2·slope))
struct Cosine { double center, width; };             ///< ½(1 + cos(2π(x−center)/width)) on |x−c| ≤ width/2
struct Sigmoid { double inflection, slope; };        ///< 1 / (1 + exp(−slope(x−inflection)))
/// |s(left, rising) − s(right, falling)| (fuzzylite), or max(0, …) when `clamped` (jFuzzyLogic DSIGM).
struct SigmoidDifference { double left, rising, falling, right; bool clamped; };
struct SigmoidProduct { double left, rising, falling, right; }; ///< s(left, rising) · s(right, falling)
struct PiShape { double bottom_left, top_left, top_right, bottom_right; };
struct SShape { double start, end; };                ///< smooth 0→1
struct ZShape { double start, end; };                ///< smooth 1→0
struct Spike { double center, width; };              ///< exp(−|10/width·(x−center)|)
struct Binary { double start, direction; };          ///< 1 where (x − start) has direction's sign (x ≥ start for +inf)
struct Concave { double inflection, end; };          ///< (end−inflection)/(2end−inflection−x) rising, mirrored falling
/// Takagi-Sugeno: a constant output value.
struct Constant { double value; };
/// Takagi-Sugeno: Σ coefficients[i]·x[inputs[i]] + constant.
struct Linear { std::vector<double> coefficients; std::vector<VariableId> inputs; double constant; };

/// An arithmetic expression over variables, as a postfix tape (FUNCTION / Function terms).
struct Expression {
    enum class Op : std::uint8_t {
        number, variable, negate, add, subtract, multiply, divide, power, modulo,
        // functions of one argument
        exp, ln, log10, sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, sqrt, abs,
        floor, ceil, round,
        argument, ///< the membership argument `x` (fuzzylite Function terms)
        // functions of two arguments
        pow, atan2, fmod, min, max,
    };
    struct Node {
        Op op;
        double value;        ///< for number
        VariableId variable; ///< for variable
    };
    std::vector<Node> tape;
    std::string text; ///< as written, for writers and messages
};
/// Takagi-Sugeno/jFuzzyLogic: the term's value (or, as a membership, μ(x) with `x` as the variable).
struct Function { Expression expr; };

using Membership = std::variant<Triangle, Trapezoid, Rectangle, Ramp, Points, Singleton, Singletons,
                                Gaussian, GaussianProduct, Gauss2, Bell, Cosine, Sigmoid,
                                SigmoidDifference, SigmoidProduct, PiShape, SShape, ZShape, Spike,
                                Binary, Concave, Constant, Linear, Function>;

/// True for shapes made of straight segments (exact closed-form defuzzification applies).
[[nodiscard]] bool is_piecewise_linear(const Membership& m) noexcept;
/// True for Constant, Linear and Function (Takagi-Sugeno outputs) and Singleton(s).
[[nodiscard]] bool is_crisp_value(const Membership& m) noexcept;
/// True for shapes monotonic over their support, usable for Tsukamoto (Ramp, Sigmoid, SShape,
/// ZShape, Concave).
[[nodiscard]] bool is_monotonic(const Membership& m) noexcept;

} // namespace fuzzy::model
