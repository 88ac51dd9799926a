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
///   g(v) = (128/ln 2)·log1p(v·ln 2/128) − v by a degree-6 fit (error below 2⁻⁵⁵ in λ);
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
    const double g = v * v * (b2 + v * (b3 + v * (b4 + v * (b5 + v * b6))));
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
    const double p = f * (a1 + f * (a2 + f * (a3 + f * (a4 + f * a5))));
    return scale + scale * (p + exp_detail::split.correction[i]);
}

/// xʸ: fast_pow(x, y, pow_exponent_head(y)).
inline double fast_pow(double x, double y) noexcept { return fast_pow(x, y, pow_exponent_head(y)); }

} // namespace fuzzy::eval
