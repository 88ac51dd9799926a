// SPDX-License-Identifier: MIT
#pragma once

// xʸ for the Bell membership, inline: a table logarithm (in units of ln 2 / 128, held in two parts so
// that y·log x keeps its bits when it is large; eval/fast_log.hpp's reduction and table) feeding the
// table exponential of fast_exp.hpp.

#include "eval/fast_exp.hpp"
#include "eval/fast_log.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fuzzy::eval {

/// y as fast_pow takes it: rounded towards 0 to 21 bits, or NaN when |y| > 32 or y is NaN (then
/// fast_pow is std::pow). A caller with a fixed y (a Bell's 2·slope) computes it once.
inline double pow_exponent_head(double y) noexcept {
    const double head = std::bit_cast<double>(std::bit_cast<std::uint64_t>(y) & 0xffffffff00000000u);
    return std::abs(y) <= 32.0 ? head : std::numeric_limits<double>::quiet_NaN();
}

/// xʸ, given y_head = pow_exponent_head(y). For a normal x > 0, |y| ≤ 32 and |y·ln x| ≤ 707 (results
/// in about [2⁻¹⁰²⁰, 2¹⁰²⁰]):
///   x = 2ᵉ·m, m in [1, 2) rounded to c = 1 + j/128 (|m − c| ≤ 2⁻⁸, m − c exact),
///   λ = 128·log₂ x = (128·e + 128·log₂ c) + v + g(v), v = (128/ln 2)·(m − c)/c (|v| ≤ 0.722),
///   g(v) = (128/ln 2)·log1p(v·ln 2/128) − v by a degree-6 fit (error below 2⁻⁵⁵ in λ; its
///   polynomial and the exponential's below by Estrin's scheme, for a shorter dependent chain);
/// the first part is a multiple of 2⁻¹⁵ below 2¹⁷ in magnitude, so its product with y_head is exact
/// and only the small rest, |y·(v + g)| ≤ 24, is rounded. Then xʸ = 2^(yλ/128) as in fast_exp:
/// 2^(k/128) from its table times eʳ, r = (yλ − k)·ln 2/128, by Taylor to r⁵. Each of the roundings
/// of v, of the products and of the sums costs at most about 2⁻⁵³·0.73·|y| in λ, so the result is
/// within about 0.5 + 0.017·|y| ulp of the exact xʸ (≤ 1.05 ulp at |y| = 32, 0.75 measured) and
/// within 1 ulp of std::pow (tests/unit/eval/fast_pow_test.cpp). Everything else (x ≤ 0,
/// subnormal, ∞ or NaN, |y| > 32 or NaN, results near under- and overflow) takes std::pow.
inline double fast_pow(double x, double y, double y_head) noexcept {
    const log_detail::Reduced r = log_detail::reduce(x);
    if (!r.normal) return std::pow(x, y);
    const auto& t = log_detail::split;
    const std::uint64_t j = r.index;
    const double v = (r.m - t.centre[j]) * t.scaled_inverse[j];
    const double hi = static_cast<double>(static_cast<std::int64_t>(r.biased << 7u)) + t.scaled_log_hi[j];
    constexpr double b2 = -0x1.62e42fefa39efp-9, b3 = 0x1.47fd3ffa9c4dcp-17, b4 = -0x1.55046a1402401p-25,
                     b5 = 0x1.7a3493a990949p-33, b6 = -0x1.b4eb97b375f5bp-41;
    const double v2 = v * v; // Estrin's scheme: a shorter chain of dependent steps than Horner's
    const double g = v2 * ((b2 + v * b3) + v2 * ((b4 + v * b5) + v2 * b6));
    const double lo = v + (g + t.scaled_log_lo[j]);
    // y·λ = y_head·hi (exact: 21 + 32 bits) + (y − y_head)·hi + y·lo; NaN when y_head is
    const double w_hi = y_head * hi;
    const double w_lo = (y - y_head) * hi + y * lo;
    const double w = w_hi + w_lo;
    if (!(std::abs(w) <= 130560.0)) return std::pow(x, y); // 1020·128
    constexpr double shift = 0x1.8p52; // adding it rounds to an integer
    const double k_shifted = w + shift;
    const std::uint64_t ki = std::bit_cast<std::uint64_t>(k_shifted); // low bits: 2⁵¹ + k
    const double f = (w_hi - (k_shifted - shift)) + w_lo;              // |f| ≤ ½: r = f·ln 2/128
    const std::uint64_t i = ki & 127u;
    const double scale = std::bit_cast<double>(exp_detail::split.bits[i] + (ki << 45));
    constexpr double a1 = 0x1.62e42fefa39efp-8, a2 = 0x1.ebfbdff82c58fp-17, a3 = 0x1.c6b08d704a0c0p-26,
                     a4 = 0x1.3b2ab6fba4e77p-35, a5 = 0x1.5d87fe78a6731p-45; // (ln 2/128)ⁿ/n!
    const double f2 = f * f;
    const double p = f * ((a1 + f * a2) + f2 * ((a3 + f * a4) + f2 * a5));
    return scale + scale * (p + exp_detail::split.correction[i]);
}

/// xʸ: fast_pow(x, y, pow_exponent_head(y)).
inline double fast_pow(double x, double y) noexcept { return fast_pow(x, y, pow_exponent_head(y)); }

namespace pow_detail {

/// fast_pow's constants in both lanes, defined out of line (membership.cpp; see
/// exp_detail::pair_constants for why).
struct PairConstants {
    Double2 b2, b3, b4, b5, b6; ///< the logarithm's fit
    Double2 a1, a2, a3, a4, a5; ///< (ln 2/128)ⁿ/n!
    Double2 shift;              ///< 0x1.8p52
    Double2 limit;              ///< 1020·128
};
extern const PairConstants pair_constants;

} // namespace pow_detail

/// {fast_pow(x[0], y[0], y_head[0]), fast_pow(x[1], y[1], y_head[1])} bit for bit, the two lanes'
/// floating-point operations in one vector instruction each where fast_pow has one (the table
/// look-ups and the integer parts lane by lane), so that the two chains of dependent steps run
/// side by side: into `result` when both lanes take fast_pow's inline branch; else false and
/// `result` untouched (then fast_pow lane by lane). The same operations in the same order as
/// fast_pow (tests/unit/eval/fast_pow_test.cpp compares the two over many pairs).
[[gnu::always_inline]] inline bool fast_pow_pair(Double2 x, Double2 y, Double2 y_head, Double2& result) noexcept {
    const log_detail::Reduced r0 = log_detail::reduce(x[0]), r1 = log_detail::reduce(x[1]);
    if (!(r0.normal && r1.normal)) return false;
    const auto& t = log_detail::split;
    const auto& k = pow_detail::pair_constants;
    const std::uint64_t j0 = r0.index, j1 = r1.index;
    const Double2 v = (Double2{r0.m, r1.m} - Double2{t.centre[j0], t.centre[j1]}) *
                      Double2{t.scaled_inverse[j0], t.scaled_inverse[j1]};
    const Double2 hi = Double2{static_cast<double>(static_cast<std::int64_t>(r0.biased << 7u)),
                               static_cast<double>(static_cast<std::int64_t>(r1.biased << 7u))} +
                       Double2{t.scaled_log_hi[j0], t.scaled_log_hi[j1]};
    const Double2 v2 = v * v;
    const Double2 g = v2 * ((k.b2 + v * k.b3) + v2 * ((k.b4 + v * k.b5) + v2 * k.b6));
    const Double2 lo = v + (g + Double2{t.scaled_log_lo[j0], t.scaled_log_lo[j1]});
    const Double2 w_hi = y_head * hi;
    const Double2 w_lo = (y - y_head) * hi + y * lo;
    const Double2 w = w_hi + w_lo;
    // |w| ≤ 130560 in both lanes (false for NaN): |w| as fast_pow's std::abs, the sign bit cleared
    const Double2 abs_w = std::bit_cast<Double2>(std::bit_cast<Bits2>(w) & ~std::bit_cast<Bits2>(Double2{-0.0, -0.0}));
    const auto inside = abs_w <= k.limit;
    if ((inside[0] & inside[1]) == 0) return false;
    const Double2 k_shifted = w + k.shift;
    const Bits2 ki = std::bit_cast<Bits2>(k_shifted); // low bits: 2⁵¹ + k
    const Double2 f = (w_hi - (k_shifted - k.shift)) + w_lo;
    const std::uint64_t i0 = ki[0] & 127u, i1 = ki[1] & 127u;
    const Double2 scale = std::bit_cast<Double2>(Bits2{exp_detail::split.bits[i0], exp_detail::split.bits[i1]} + (ki << 45));
    const Double2 f2 = f * f;
    const Double2 p = f * ((k.a1 + f * k.a2) + f2 * ((k.a3 + f * k.a4) + f2 * k.a5));
    result = scale + scale * (p + Double2{exp_detail::split.correction[i0], exp_detail::split.correction[i1]});
    return true;
}

} // namespace fuzzy::eval
