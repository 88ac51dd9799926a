// SPDX-License-Identifier: MIT
// fast_pow (the Bell's power, eval/fast_pow.hpp), fast_log (the Sigmoid's inverse, eval/fast_log.hpp)
// and erfc_from_gaussian (the Gaussian sums' erfc, eval/fast_erfc.hpp) against a long double
// reference and std::pow, std::log, erfcl.
#include "eval/fast_erfc.hpp"
#include "eval/fast_exp.hpp"
#include "eval/fast_log.hpp"
#include "eval/fast_pow.hpp"
#include "eval/shapes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <utility>

namespace fuzzy::eval {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double smallest_normal = std::numeric_limits<double>::min();

/// Distance in units in the last place between two finite doubles of the same sign.
std::uint64_t ulps(double a, double b) {
    const auto ia = std::bit_cast<std::uint64_t>(a), ib = std::bit_cast<std::uint64_t>(b);
    return ia > ib ? ia - ib : ib - ia;
}

/// |got − exact| in units of the last place of the double nearest exact (positive, normal).
double error_in_ulps(double got, long double exact) {
    const double nearest = static_cast<double>(exact);
    const double ulp = std::nextafter(nearest, inf) - nearest;
    return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

/// The worst error against powl (64-bit significand: good to about 2⁻⁶³, a thousandth of a double's
/// ulp) and the worst distance from std::pow, over n points drawn by `draw`.
struct Worst {
    double exact = 0.0;
    std::uint64_t std_pow = 0;
    double x = 0.0, y = 0.0;
};

template <class Draw>
Worst measure(int n, std::uint64_t seed, Draw draw) {
    std::mt19937_64 random(seed);
    Worst w;
    for (int i = 0; i < n; ++i) {
        const auto [x, y] = draw(random);
        const long double exact = std::pow(static_cast<long double>(x), static_cast<long double>(y));
        // the normal range only: elsewhere fast_pow is std::pow (tested below)
        if (!(exact >= smallest_normal && exact <= std::numeric_limits<double>::max())) continue;
        const double got = fast_pow(x, y);
        const double e = error_in_ulps(got, exact);
        if (e > w.exact) {
            w.exact = e;
            w.x = x;
            w.y = y;
        }
        w.std_pow = std::max(w.std_pow, ulps(got, std::pow(x, y)));
    }
    return w;
}

// The bound of fast_pow.hpp: within 0.5 + 0.017·|y| ulp of the exact power (≤ 1.05 for |y| ≤ 32),
// so within 1 ulp of std::pow (glibc's is within 0.52 of the exact value): 2·10⁶ points against
// powl, 4·10⁶ more against std::pow. Measured (2026-12-23): 0.565 ulp on the Bells' range, 0.677
// on any base, 0.747 where |y·ln x| is near 708, 0.662 near x = 1; never 2 ulps from std::pow.
TEST(FastPow, WithinItsBoundOfTheExactPower) {
    using Random = std::mt19937_64;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto y_in = [&](Random& r, double limit) { return limit * (2.0 * unit(r) - 1.0); };
    // Bells: t = |x − c|/w in [0, 10], exponents 2·slope in (0, 12] (the corpus has up to 10.1)
    const Worst bell = measure(500'000, 1, [&](Random& r) {
        return std::pair{10.0 * unit(r), 12.0 * unit(r)};
    });
    // any base from 2⁻¹⁰²² to 2¹⁰²³ (the product keeps the result normal), any exponent in [−32, 32]
    const Worst wide = measure(500'000, 2, [&](Random& r) {
        return std::pair{std::exp2(2045.0 * unit(r) - 1022.0), y_in(r, 32.0)};
    });
    // |y·ln x| near 708, where an error in y·ln x shows most: y·ln x drawn, then x from it
    const Worst large = measure(500'000, 3, [&](Random& r) {
        const double y = y_in(r, 32.0), z = (unit(r) < 0.5 ? -1.0 : 1.0) * (650.0 + 57.0 * unit(r));
        return std::pair{std::exp(z / y), y};
    });
    // bases near 1, tiny and huge-but-allowed exponents, exponents that are quarters
    const Worst near_one = measure(500'000, 4, [&](Random& r) {
        const double x = 1.0 + std::ldexp(2.0 * unit(r) - 1.0, -static_cast<int>(60.0 * unit(r)));
        const double y = unit(r) < 0.5 ? std::ldexp(y_in(r, 1.0), -static_cast<int>(1000.0 * unit(r)))
                                       : std::round(4.0 * y_in(r, 32.0)) / 4.0;
        return std::pair{x, y};
    });
    for (const auto& [w, name] : {std::pair{bell, "bell"}, std::pair{wide, "wide"}, std::pair{large, "large"},
                                  std::pair{near_one, "near one"}}) {
        EXPECT_LE(w.exact, 1.05) << name << ": at " << std::hexfloat << w.x << " ^ " << w.y;
        EXPECT_LE(w.std_pow, 1u) << name;
    }
    EXPECT_LE(bell.exact, 0.71); // 0.5 + 0.017·12
    std::mt19937_64 random(5);
    std::uint64_t worst = 0;
    for (int i = 0; i < 4'000'000; ++i) {
        const double x = i % 2 == 0 ? 20.0 * unit(random) : std::exp2(2045.0 * unit(random) - 1022.0);
        const double y = y_in(random, 32.0), want = std::pow(x, y);
        if (want >= smallest_normal && want <= std::numeric_limits<double>::max())
            worst = std::max(worst, ulps(fast_pow(x, y), want));
    }
    EXPECT_LE(worst, 1u);
}

// Outside its fast path fast_pow is std::pow, bit for bit; inside, the special values come out exact.
TEST(FastPow, EdgeCasesAreStdPow) {
    const double denormal = std::numeric_limits<double>::denorm_min();
    const double xs[] = {0.0, -0.0, denormal, 1e-310, smallest_normal, std::nextafter(smallest_normal, 0.0), 1e-300,
                         0.5, 1.0, std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0), 2.0, 3.0, 1e300,
                         std::numeric_limits<double>::max(), inf, -1.0, -2.5, -inf, nan};
    const double ys[] = {0.0, -0.0, 1e-320, 1e-300, -1e-300, 0.5, -0.5, 1.0, 2.0, 3.7, -3.7, 10.1, 31.999, 32.0,
                         -32.0, std::nextafter(32.0, inf), 33.0, 1e10, -1e10, 1e300, inf, -inf, nan};
    for (const double x : xs) {
        for (const double y : ys) {
            const double got = fast_pow(x, y), want = std::pow(x, y);
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(got)) << x << " ^ " << y;
            } else if (want == 0.0 || std::isinf(want) || std::abs(want) < smallest_normal) {
                EXPECT_EQ(got, want) << x << " ^ " << y; // underflow, overflow, zero, infinity: std::pow
                EXPECT_EQ(std::signbit(got), std::signbit(want)) << x << " ^ " << y;
            } else {
                EXPECT_EQ(std::signbit(got), std::signbit(want)) << x << " ^ " << y;
                EXPECT_LE(ulps(got, want), 1u) << x << " ^ " << y;
            }
        }
    }
    // results that under- or overflow within the fast path's bases and exponents
    for (const double y : {31.0, -31.0, 25.5, -25.5})
        for (const double x : {1e-20, 1e-25, 1e-30, 1e20, 1e25, 1e30, 1e-11, 1e11, 0x1p-700, 0x1p700})
            EXPECT_LE(ulps(fast_pow(x, y), std::pow(x, y)), 1u) << x << " ^ " << y;
    EXPECT_EQ(fast_pow(1e-30, 31.0), std::pow(1e-30, 31.0)); // 1e-930: 0
    EXPECT_EQ(fast_pow(1e30, 31.0), inf);
    // exact where the value is a table point
    for (const double y : {0.0, -0.0, 0.37, -5.5, 31.0})
        EXPECT_EQ(fast_pow(1.0, y), 1.0) << y;
    for (const double x : {1e-300, 0.3, 1.0, 7.5, 1e300})
        EXPECT_EQ(fast_pow(x, 0.0), 1.0) << x;
    EXPECT_EQ(fast_pow(4.0, 0.5), 2.0);
    EXPECT_EQ(fast_pow(0.25, 1.5), 0.125);
    EXPECT_EQ(fast_pow(2.0, 10.0), 1024.0);
    EXPECT_EQ(fast_pow(0x1p-512, 1.5), 0x1p-768);
}

TEST(FastPow, ExponentHead) {
    for (const double y : {0.0, 1.0, 3.686, 10.1, -7.25, 32.0, -32.0, 1e-300}) {
        const double head = pow_exponent_head(y);
        EXPECT_EQ(head + (y - head), y);
        EXPECT_LE(std::abs(y - head), std::ldexp(std::abs(y), -20)) << y; // 21 bits
        // its product with any multiple of 2⁻¹⁵ below 2¹⁷ is exact
        for (const double hi : {-130944.0 + 12345.0 * 0x1p-15, 131071.0 + 32767.0 * 0x1p-15, 0x1.6p-15})
            EXPECT_EQ(std::fma(head, hi, -(head * hi)), 0.0) << y << " " << hi;
    }
    for (const double y : {std::nextafter(32.0, inf), -33.0, 1e300, inf, -inf, nan})
        EXPECT_TRUE(std::isnan(pow_exponent_head(y))) << y;
    // with the head computed once the result is the same bits
    std::mt19937_64 random(9);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 10000; ++i) {
        const double x = 100.0 * unit(random), y = 80.0 * unit(random) - 40.0;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(fast_pow(x, y, pow_exponent_head(y))),
                  std::bit_cast<std::uint64_t>(fast_pow(x, y)));
        const double e = 40.0 * unit(random);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(shapes::bell_fractional(x, 50.0, 7.5, e, pow_exponent_head(e))),
                  std::bit_cast<std::uint64_t>(shapes::bell(x, 50.0, 7.5, e, 0)));
    }
}

// fast_pow_pair is fast_pow in each lane, bit for bit (the small Takagi-Sugeno evaluator's Bells
// two at a time); it declines only when a lane takes fast_pow's std::pow branch, and then leaves
// the result untouched. 400 000 pairs over the Bells' range, any base, large |y·ln x| and the edge
// cases above.
TEST(FastPowPair, EqualsFastPowInEachLane) {
    std::mt19937_64 random(23);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
    const auto draw = [&](int kind) {
        switch (kind % 4) {
        case 0: return std::pair{10.0 * unit(random), 12.0 * unit(random)};                            // Bells
        case 1: return std::pair{std::exp2(2045.0 * unit(random) - 1022.0), 64.0 * unit(random) - 32.0}; // any base
        case 2: return std::pair{1e-30 + 1e30 * unit(random), 70.0 * unit(random) - 35.0};             // near the limits
        default: return std::pair{1.0 + 0x1p-20 * (unit(random) - 0.5), 40.0 * unit(random)};          // near one
        }
    };
    int declined = 0, accepted = 0;
    const auto check = [&](double x0, double y0, double x1, double y1) {
        const Double2 x = {x0, x1}, y = {y0, y1};
        const Double2 head = {pow_exponent_head(y0), pow_exponent_head(y1)};
        Double2 r = {nan, nan};
        if (!fast_pow_pair(x, y, head, r)) {
            ++declined;
            EXPECT_TRUE(std::isnan(r[0]) && std::isnan(r[1])); // untouched
            // some lane is std::pow's
            EXPECT_TRUE(bits(fast_pow(x0, y0)) == bits(std::pow(x0, y0)) || bits(fast_pow(x1, y1)) == bits(std::pow(x1, y1)))
                << x0 << " ^ " << y0 << ", " << x1 << " ^ " << y1;
            return;
        }
        ++accepted;
        ASSERT_EQ(bits(r[0]), bits(fast_pow(x0, y0))) << x0 << " ^ " << y0;
        ASSERT_EQ(bits(r[1]), bits(fast_pow(x1, y1))) << x1 << " ^ " << y1;
    };
    constexpr int n = 400000;
    for (int i = 0; i < n; ++i) {
        const auto [x0, y0] = draw(i);
        const auto [x1, y1] = draw(i / 4 + 1);
        check(x0, y0, x1, y1);
    }
    EXPECT_GT(accepted, n / 4); // the wide draws often leave the inline range
    EXPECT_GT(declined, 0);
    const double xs[] = {0.0, -0.0, std::numeric_limits<double>::denorm_min(), smallest_normal, 0.5, 1.0,
                         std::nextafter(1.0, 2.0), 3.0, 1e300, inf, -2.5, nan};
    const double ys[] = {0.0, -0.0, 1e-300, 0.5, -3.7, 10.1, 32.0, std::nextafter(32.0, inf), 1e10, inf, nan};
    for (const double x : xs)
        for (const double y : ys) {
            check(x, y, 2.5, 3.7);
            check(2.5, 3.7, x, y);
        }
}

// fast_log's bound: within 0.51 ulp of ln x near 1, 1.5 elsewhere (0.75 measured), 1 ulp of std::log.
// 1.5·10⁶ points against logl: near 1, over every binade, and where the Sigmoid inverse takes it
// (1/w − 1 for a degree w in (0, 1)).
TEST(FastLog, WithinItsBoundOfTheExactLogarithm) {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst = 0.0, worst_x = 0.0;
    std::uint64_t worst_std = 0;
    for (int i = 0; i < 1'500'000; ++i) {
        const double x = i % 3 == 0   ? 1.0 + 0.05 * (unit(random) - 0.5)
                         : i % 3 == 1 ? std::exp2(2045.0 * unit(random) - 1022.0)
                                      : 1.0 / unit(random) - 1.0;
        const long double exact = std::log(static_cast<long double>(x));
        if (!(x >= smallest_normal) || exact == 0.0L || !std::isfinite(x)) continue;
        const double got = fast_log(x);
        const double nearest = std::abs(static_cast<double>(exact));
        const double ulp = std::nextafter(nearest, inf) - nearest;
        const double e = static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
        if (e > worst) {
            worst = e;
            worst_x = x;
        }
        worst_std = std::max(worst_std, ulps(got, std::log(x)));
    }
    EXPECT_LE(worst, 1.0) << std::hexfloat << worst_x;
    EXPECT_LE(worst_std, 1u);
}

TEST(FastLog, EdgeCasesAreStdLog) {
    for (const double x : {0.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e-310, -1.0, -inf, inf, nan}) {
        const double got = fast_log(x), want = std::log(x);
        if (std::isnan(want)) {
            EXPECT_TRUE(std::isnan(got)) << x;
        } else {
            EXPECT_EQ(got, want) << x;
        }
    }
    EXPECT_EQ(fast_log(1.0), 0.0);
    EXPECT_EQ(fast_log(2.0), std::log(2.0));
    EXPECT_EQ(fast_log(0.5), -std::log(2.0));
    for (const double x : {smallest_normal, std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0), 1.5, 10.0, 1e300,
                           std::numeric_limits<double>::max()})
        EXPECT_LE(ulps(fast_log(x), std::log(x)), 1u) << x;
}

TEST(FastErfc, WithinItsBoundOfErfcl) {
    // erfc_from_gaussian(z, e^{−z²}) as the Gaussian sums call it (g from fast_exp), against erfcl
    // of the same z: relative error at most 8 ulp plus z²·2⁻⁵³ (the rounding of z², which moves
    // e^{−z²} by that much; at z = 26, where erfc is 1e-296, 3.8e-14), over 400 000 points of
    // [0, 27] (every 2⁻¹⁴ up to 24, random beyond and across), the ends of the polynomials' pieces
    // (t = k/16) and the tail where g becomes subnormal.
    const auto check = [](double z, double& worst) {
        const double g = fast_exp_nonpositive(-z * z);
        const double got = erfc_from_gaussian(z, g);
        const long double exact = erfcl(static_cast<long double>(z));
        const long double bound = 8.0L * std::numeric_limits<double>::epsilon() / 2 +
                                  static_cast<long double>(z) * z * std::numeric_limits<double>::epsilon() / 2;
        if (exact < static_cast<long double>(smallest_normal)) { // subnormal: the bound of the smallest normal
            EXPECT_LE(std::abs(static_cast<long double>(got) - exact),
                      bound * smallest_normal + std::numeric_limits<double>::denorm_min())
                << "z = " << z;
            return;
        }
        const long double rel = std::abs(static_cast<long double>(got) - exact) / exact;
        EXPECT_LE(rel, bound) << "z = " << z;
        worst = std::max(worst, static_cast<double>(rel / (1.0L + static_cast<long double>(z) * z)));
    };
    double worst = 0.0;
    for (int i = 0; i <= 24 * 16384; ++i) check(i / 16384.0, worst);
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(0.0, 27.0);
    for (int i = 0; i < 10000; ++i) check(u(rng), worst);
    for (int k = 1; k <= 16; ++k) { // t = 2/(2 + z) = k/16 and its neighbours
        const double z = 32.0 / k - 2.0;
        for (double d : {-1e-15, 0.0, 1e-15}) check(std::max(0.0, z + d), worst);
    }
    for (double z = 26.0; z < 27.5; z += 1e-3) check(z, worst);
    EXPECT_LT(worst, 8.0 * std::numeric_limits<double>::epsilon());
    std::printf("erfc_from_gaussian: worst relative error / (1 + z^2) %.3g\n", worst);
}

TEST(FastErfc, EdgeCases) {
    EXPECT_EQ(erfc_from_gaussian(0.0, 1.0), 1.0);
    EXPECT_EQ(erfc_from_gaussian(inf, 0.0), 0.0);
    EXPECT_EQ(erfc_from_gaussian(40.0, 0.0), 0.0);
    EXPECT_TRUE(std::isnan(erfc_from_gaussian(nan, nan)));
    EXPECT_EQ(erfc_from_gaussian(-1.0, 0.0), std::erfc(-1.0)); // negative z: std::erfc
}

} // namespace
} // namespace fuzzy::eval
