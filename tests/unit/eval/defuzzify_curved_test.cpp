// SPDX-License-Identifier: MIT
// The curved fast path (MAX accumulation, MIN/PROD activation) against the general breakpoint
// method and against brute force.
#include "eval/defuzzify.hpp"
#include "eval/defuzzify_curved.hpp"

#include "eval/membership.hpp"
#include "eval/norms.hpp"
#include "eval/quadrature.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace fuzzy::eval {
namespace {

using model::Defuzzifier;
using model::TNorm;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Case {
    std::vector<model::Membership> shapes;
    std::vector<Activated> terms;
};

double run(Defuzzifier d, const Case& c, Aggregation agg, bool fast, DefuzzifyReport* report = nullptr) {
    agg.curved_fast_path = fast;
    std::vector<double> scratch(scratch_size(c.terms));
    return defuzzify(d, c.terms, agg, scratch, report);
}

/// A random mix on [low, high] = [−2, 14]: curved shapes of every kind the fast path knows,
/// some narrow, some with tails (or their whole body) beyond the range, some triangles and
/// trapezoids, some terms repeated or coinciding, some equal degrees.
Case random_case(std::mt19937& rng, int flavour) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Case c;
    const int n = 1 + static_cast<int>(rng() % 6);
    c.shapes.reserve(static_cast<std::size_t>(n) + 2);
    for (int i = 0; i < n; ++i) {
        const double m = -5.0 + 22.0 * u(rng);                            // may lie outside
        const double s = (flavour == 1 ? 0.01 : 0.2) + 2.5 * u(rng);        // narrow for flavour 1
        // flavour 3: SigmoidProducts and SigmoidDifferences (their clip crossings by Newton steps)
        // with the Sigmoids and Concaves they meet on AllTerms
        static constexpr int sigmoid_pairs[] = {10, 11, 10, 11, 2, 12};
        // flavour 4: Concaves and Spikes (log-convex) with log-concave shapes, SigmoidDifference
        // among them (the rule for a log-concave term against a log-convex one)
        static constexpr int log_pairs[] = {12, 12, 12, 7, 11, 11, 2, 5, 6, 4, 0, 13, 15, 8, 3};
        // flavour 5: Concaves with straight and quadratic pieces (their crossings in closed form, a
        // quadratic or a cubic) and a few curved shapes, some at small degrees under the Concaves'
        // tails (terms that stay below the envelope's floor are left out of the sweep)
        static constexpr int concave_polys[] = {12, 12, 12, 4, 5, 6, 13, 15, 17, 17, 0, 2};
        const int kind = flavour == 2   ? static_cast<int>(rng() % 2)
                         : flavour == 3 ? sigmoid_pairs[rng() % 6]
                         : flavour == 4 ? log_pairs[rng() % 15]
                         : flavour == 5 ? concave_polys[rng() % 12]
                                        : static_cast<int>(rng() % 17);
        switch (kind) {
        case 0: c.shapes.emplace_back(model::Gaussian{m, s}); break;
        case 1: // half-integer slopes take the squaring path
            c.shapes.emplace_back(model::Bell{m, s, rng() % 2 ? 0.5 * static_cast<double>(1 + rng() % 16) : 0.5 + 8.0 * u(rng)});
            break;
        case 2: c.shapes.emplace_back(model::Sigmoid{m, (rng() % 2 ? 1.0 : -1.0) * (0.3 + 20.0 * u(rng))}); break;
        case 3: c.shapes.emplace_back(model::Cosine{m, 0.5 + 5.0 * u(rng)}); break;
        case 4: c.shapes.emplace_back(model::PiShape{m - 2 * s, m - s * u(rng), m + s * u(rng), m + 2 * s}); break;
        case 5: c.shapes.emplace_back(model::SShape{m - s, m + s}); break;
        case 6: c.shapes.emplace_back(model::ZShape{m - s, m + s}); break;
        case 7: c.shapes.emplace_back(model::Spike{m, 0.5 + 8.0 * u(rng)}); break;
        case 8: c.shapes.emplace_back(model::GaussianProduct{m, s, m + s * u(rng), 0.5 * s + 0.2}); break;
        case 9: c.shapes.emplace_back(model::Gauss2{m, s, m + 2 * s * u(rng), 0.3 + s * u(rng)}); break;
        case 10: c.shapes.emplace_back(model::SigmoidProduct{m - s, 1.0 + 10 * u(rng), -1.0 - 10 * u(rng), m + s}); break;
        case 11: c.shapes.emplace_back(model::SigmoidDifference{m - s, 2.0 + 6 * u(rng), 2.0 + 6 * u(rng), m + s, rng() % 2 == 0}); break;
        case 12: c.shapes.emplace_back(model::Concave{m, m + (rng() % 2 ? 1.0 : -1.0) * s}); break;
        case 13: c.shapes.emplace_back(model::Trapezoid{m - 2 * s, m - s, m + s * u(rng), m + 2 * s}); break;
        case 14: c.shapes.emplace_back(model::GaussianProduct{m + s * u(rng), 0.3 + s * u(rng), m, s}); break; // reversed means
        case 17: c.shapes.emplace_back(rng() % 2 ? model::Ramp{m - s, m + s} : model::Ramp{m + s, m - s}); break;
        default: c.shapes.emplace_back(model::Triangle{m - s, m, m + 2 * s}); break;
        }
    }
    if (rng() % 4 == 0) c.shapes.push_back(c.shapes.front()); // a coinciding copy
    std::vector<double> degrees;
    for (std::size_t i = 0; i < c.shapes.size(); ++i) {
        double d = 0.05 + 0.95 * u(rng);
        if (!degrees.empty() && rng() % 3 == 0) d = degrees.back(); // equal degrees
        if (flavour == 5 && rng() % 3 == 0) d = std::pow(10.0, -4.0 * u(rng));
        degrees.push_back(d);
        c.terms.push_back({&c.shapes[i], rng() % 5 == 0 ? 0.5 + 0.5 * u(rng) : 1.0, d});
    }
    if (rng() % 5 == 0) c.terms.push_back(c.terms.front()); // one term activated by two rules
    return c;
}

/// MAX accumulation under `act` on random_case's range [−2, 14].
Aggregation on_test_range(TNorm act) {
    Aggregation agg;
    agg.activation = act;
    agg.low = -2;
    agg.high = 14;
    return agg;
}

TEST(DefuzzifyCurved, AppliesToCurvedMaxEngines) {
    const model::Membership g1 = model::Gaussian{3, 1}, g2 = model::Gaussian{6, 0.5};
    const std::vector<Activated> terms{{&g1, 1, 0.7}, {&g2, 1, 0.4}};
    Aggregation agg;
    agg.low = 0;
    agg.high = 10;
    double r = 0;
    EXPECT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    // sums of Gaussians have their own closed form; other smooth sums (ESUM, ASUM of other
    // shapes, EPROD and HPROD activation) are integrated piece by piece; BSUM, HSUM and the
    // other activations are not this path's
    agg.accumulation = model::SNorm::algebraic_sum;
    EXPECT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.accumulation = model::SNorm::einstein_sum;
    EXPECT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.activation = TNorm::einstein_product;
    EXPECT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.activation = TNorm::bounded_difference;
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.activation = TNorm::minimum;
    agg.accumulation = model::SNorm::hamacher_sum;
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.accumulation = model::SNorm::bounded_sum;
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.accumulation = model::SNorm::algebraic_sum;
    const model::Membership bell = model::Bell{5, 1, 2};
    const std::vector<Activated> with_bell{{&g1, 1, 0.7}, {&bell, 1, 0.4}};
    EXPECT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, with_bell, agg, nullptr, r));
    // piecewise-linear sums under MIN are exact Gauss rules in the general method
    const model::Membership tri = model::Triangle{0, 1, 2};
    const std::vector<Activated> straight{{&tri, 1, 0.5}};
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::centroid, straight, agg, nullptr, r));
    agg.accumulation = model::SNorm::maximum;
    agg.curved_fast_path = false;
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.curved_fast_path = true;
    agg.resolution = 100;
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::centroid, terms, agg, nullptr, r));
    agg.resolution = 0;
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::mean_of_maximum, terms, agg, nullptr, r));
    // piecewise-linear only: not this path's
    const model::Membership t = model::Triangle{0, 1, 2};
    const std::vector<Activated> linear{{&t, 1, 0.5}};
    EXPECT_FALSE(detail::defuzzify_curved(Defuzzifier::centroid, linear, agg, nullptr, r));
}

TEST(DefuzzifyCurved, ClosedFormGaussianIsExact) {
    // One unclipped Gaussian well inside the range: centroid = mean, area = σ√(2π).
    const model::Membership g = model::Gaussian{5, 0.7};
    Case c;
    c.terms = {{&g, 1, 1.0}};
    Aggregation agg;
    agg.low = -10;
    agg.high = 20;
    DefuzzifyReport report;
    EXPECT_NEAR(run(Defuzzifier::centroid, c, agg, true, &report), 5.0, 1e-14);
    EXPECT_NEAR(report.area, 0.7 * std::sqrt(2 * std::numbers::pi), 1e-14);
    EXPECT_EQ(report.area_error, 0.0);
    EXPECT_TRUE(report.exact);
    EXPECT_NEAR(run(Defuzzifier::bisector, c, agg, true), 5.0, 1e-12);
}

TEST(DefuzzifyCurved, NothingActivatedIsNan) {
    const model::Membership g = model::Gaussian{5, 0.7};
    Case c;
    c.terms = {{&g, 1, 0.0}, {&g, 1, nan}};
    Aggregation agg;
    agg.low = 0;
    agg.high = 10;
    EXPECT_TRUE(std::isnan(run(Defuzzifier::centroid, c, agg, true)));
    EXPECT_TRUE(std::isnan(run(Defuzzifier::bisector, c, agg, true)));
    // a term that underflows to 0 over the whole range
    const model::Membership far = model::Gaussian{500, 0.1};
    c.terms = {{&far, 1, 1.0}};
    EXPECT_TRUE(std::isnan(run(Defuzzifier::centroid, c, agg, true)));
}

// Brute force: the midpoint rule on n cells in long double (the bisector within its cell with
// μ taken constant there).
struct Reference {
    double centroid = nan, bisector = nan, area = 0.0;
};

Reference brute_force(const Case& c, const Aggregation& agg_in, std::size_t n) {
    Aggregation agg = agg_in;
    if (agg.accumulation == model::SNorm::normalized_sum && agg.nsum == model::NormalizedSumMode::global)
        agg.accumulation = model::SNorm::unbounded_sum; // a constant factor, which cancels
    const long double dx = (static_cast<long double>(agg.high) - agg.low) / n;
    std::vector<double> y(n);
    long double area = 0, moment = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const long double x = agg.low + (i + 0.5L) * dx;
        double g = 0.0;
        for (const Activated& t : c.terms)
            g = s_norm(agg.accumulation, g,
                       t_norm(agg.activation, t.degree, t.height * membership(*t.shape, static_cast<double>(x))));
        y[i] = g;
        area += g;
        moment += g * x;
    }
    Reference r;
    r.area = static_cast<double>(area * dx);
    if (!(area > 0)) return r;
    r.centroid = static_cast<double>(moment / area);
    long double run_sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (run_sum + y[i] >= area / 2) {
            const long double t = y[i] > 0 ? (area / 2 - run_sum) / y[i] : 0.5L;
            r.bisector = static_cast<double>(agg.low + (i + t) * dx);
            break;
        }
        run_sum += y[i];
    }
    return r;
}

/// Centroid and bisector by the fast path and by the general method, with their reports.
struct Both {
    double cog, cog_ref, coa = nan, coa_ref = nan;
    DefuzzifyReport fast, general;
};

Both run_both(const Case& c, const Aggregation& agg) {
    Both b{};
    b.cog = run(Defuzzifier::centroid, c, agg, true, &b.fast);
    b.cog_ref = run(Defuzzifier::centroid, c, agg, false, &b.general);
    if (std::isnan(b.cog_ref)) return b;
    b.coa = run(Defuzzifier::bisector, c, agg, true);
    b.coa_ref = run(Defuzzifier::bisector, c, agg, false);
    return b;
}

void compare_with_general(int flavour, unsigned seed, int cases) {
    std::mt19937 rng(seed);
    int taken = 0, arbitrated = 0;
    for (int k = 0; k < cases; ++k) {
        const Case c = random_case(rng, flavour);
        for (TNorm act : {TNorm::minimum, TNorm::product}) {
            const Aggregation agg = on_test_range(act);
            const double range = agg.high - agg.low;
            double r = 0;
            taken += detail::defuzzify_curved(Defuzzifier::centroid, c.terms, agg, nullptr, r) ? 1 : 0;
            const Both both = run_both(c, agg);
            const DefuzzifyReport &fast_report = both.fast, &general_report = both.general;
            const double cog = both.cog, cog_ref = both.cog_ref, coa = both.coa, coa_ref = both.coa_ref;
            SCOPED_TRACE(::testing::Message() << "flavour " << flavour << " case " << k << " "
                                              << model::keyword(act));
            if (std::isnan(cog_ref)) {
                EXPECT_TRUE(std::isnan(cog));
                continue;
            }
            const double tol = 1e-9 * range;
            if (std::abs(cog - cog_ref) <= tol && std::abs(coa - coa_ref) <= tol) {
                EXPECT_NEAR(fast_report.area, general_report.area, tol);
            } else {
                // They disagree: brute force decides, and the fast path must be the closer one
                // (the general method misses an envelope switch now and then, see numerics.md).
                ++arbitrated;
                const Reference ref = brute_force(c, agg, 2'000'000);
                EXPECT_NEAR(cog, ref.centroid, 1e-8 * range);
                EXPECT_NEAR(coa, ref.bisector, 1e-8 * range);
                EXPECT_LE(std::abs(cog - ref.centroid), std::abs(cog_ref - ref.centroid) + tol);
                EXPECT_LE(std::abs(coa - ref.bisector), std::abs(coa_ref - ref.bisector) + tol);
                EXPECT_NEAR(fast_report.area, ref.area, 1e-8 * range);
            }
            double peak = 0.0;
            for (const auto& t : c.terms) peak = std::max(peak, t.height);
            EXPECT_LE(fast_report.area_error, 1e-9 * range * peak);
        }
    }
    // most random mixes are the fast path's (the rest have shapes it leaves to the general method)
    EXPECT_GT(taken, cases);
    // and the two methods agree to 1e-9 of the range on nearly all of them
    EXPECT_LE(arbitrated, cases / 20);
    std::printf("flavour %d: %d of %d cases on the fast path, %d settled by brute force\n", flavour, taken,
                2 * cases, arbitrated);
}

TEST(DefuzzifyCurved, MatchesGeneralMethodOnRandomMixes) { compare_with_general(0, 99u, 1500); }
TEST(DefuzzifyCurved, MatchesGeneralMethodOnNarrowShapes) { compare_with_general(1, 5u, 800); }
TEST(DefuzzifyCurved, MatchesGeneralMethodOnGaussiansAndBells) { compare_with_general(2, 8u, 1500); }
TEST(DefuzzifyCurved, MatchesGeneralMethodOnSigmoidPairs) { compare_with_general(3, 21u, 1500); }
TEST(DefuzzifyCurved, MatchesGeneralMethodOnLogConvexPairs) { compare_with_general(4, 34u, 1500); }
TEST(DefuzzifyCurved, MatchesGeneralMethodOnConcavesAndPolynomialPieces) { compare_with_general(5, 55u, 1500); }

TEST(DefuzzifyCurved, SigmoidDifferenceIsLogConcaveWhereItHasOneSign) {
    // The crossing rule for a log-concave term against a log-convex one counts a SigmoidDifference
    // as log-concave between its kinks (numerics.md): ln|s₁ − s₂| has second differences ≤ 0
    // wherever s₁ − s₂ keeps its sign, for slopes of any signs and sizes (long double, step 1e-3).
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
        const long double r1 = (rng() % 2 ? 1 : -1) * (0.2L + 30 * u(rng)), r2 = (rng() % 2 ? 1 : -1) * (0.2L + 30 * u(rng));
        const long double c1 = 10 * u(rng), c2 = 10 * u(rng);
        // s₁ − s₂, as the mirrored sigmoids where both arguments are positive (as mu() takes it),
        // with a bound on the rounding of ln|s₁ − s₂|: 10 ulp of the larger term over |s₁ − s₂|
        long double err = 0;
        const auto d = [&](long double x) {
            const long double a1 = r1 * (x - c1), a2 = r2 * (x - c2);
            const bool mirrored = a1 > 0 && a2 > 0;
            const long double t1 = 1 / (1 + std::exp(mirrored ? a1 : -a1)), t2 = 1 / (1 + std::exp(mirrored ? a2 : -a2));
            const long double v = mirrored ? t2 - t1 : t1 - t2;
            err += 10 * std::numeric_limits<long double>::epsilon() * std::max(t1, t2) / std::abs(v);
            return v;
        };
        constexpr long double h = 1e-3L;
        for (long double x = -2; x < 12; x += 0.0137L) {
            err = 0;
            const long double a = d(x - h), b = d(x), c = d(x + h);
            if (!((a > 0 && b > 0 && c > 0) || (a < 0 && b < 0 && c < 0))) continue;
            if (!(err < 1e-6L)) continue; // rounding swamps the curvature
            const long double second = std::log(std::abs(a)) + std::log(std::abs(c)) - 2 * std::log(std::abs(b));
            EXPECT_LE(second, 2 * err + 1e-16L) << "x " << static_cast<double>(x);
            ++checked;
        }
    }
    EXPECT_GT(checked, 100000);
}

TEST(DefuzzifyCurved, GaussianSumsMatchGeneralMethodAndBruteForce) {
    std::mt19937 rng(1213);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0;
    for (int k = 0; k < 150; ++k) {
        Case c;
        const int n = 1 + static_cast<int>(rng() % 5);
        c.shapes.reserve(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) c.shapes.emplace_back(model::Gaussian{-5.0 + 22.0 * u(rng), (k % 3 == 0 ? 0.02 : 0.3) + 2.5 * u(rng)});
        for (const auto& s : c.shapes) c.terms.push_back({&s, rng() % 4 == 0 ? 0.5 + 0.5 * u(rng) : 1.0, 0.05 + 0.95 * u(rng)});
        if (rng() % 4 == 0) c.terms.push_back(c.terms.front()); // counted twice under a sum
        for (TNorm act : {TNorm::minimum, TNorm::product}) {
            for (auto acc : {model::SNorm::algebraic_sum, model::SNorm::unbounded_sum, model::SNorm::normalized_sum}) {
                Aggregation agg;
                agg.activation = act;
                agg.accumulation = acc;
                agg.nsum = model::NormalizedSumMode::global;
                agg.low = -2;
                agg.high = 14;
                const double range = agg.high - agg.low, tol = 1e-9 * range;
                double r = 0;
                EXPECT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, c.terms, agg, nullptr, r));
                DefuzzifyReport report;
                const double cog = run(Defuzzifier::centroid, c, agg, true, &report);
                const double cog_ref = run(Defuzzifier::centroid, c, agg, false);
                SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(act) << "/"
                                                  << model::keyword(acc));
                if (std::isnan(cog_ref)) {
                    EXPECT_TRUE(std::isnan(cog));
                    continue;
                }
                EXPECT_NEAR(cog, cog_ref, tol);
                EXPECT_NEAR(run(Defuzzifier::bisector, c, agg, true), run(Defuzzifier::bisector, c, agg, false), tol);
                EXPECT_TRUE(report.exact);
                if (k < 4 && acc != model::SNorm::normalized_sum) {
                    const Reference ref = brute_force(c, agg, 1'000'000);
                    EXPECT_NEAR(cog, ref.centroid, 1e-8 * range);
                    EXPECT_NEAR(report.area, ref.area, 1e-8 * range);
                }
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 800);
}

/// A SigmoidDifference with random, sometimes tiny or large, slopes of either sign.
model::Membership random_sigmoid_difference(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto slope = [&] {
        const double magnitude = rng() % 6 == 0 ? (rng() % 2 ? 1e-3 : 1e3) * (0.5 + u(rng)) : 0.3 + 25.0 * u(rng);
        return rng() % 4 == 0 ? -magnitude : magnitude;
    };
    const double a = -4.0 + 20.0 * u(rng), w = 0.05 + 4.0 * u(rng);
    return model::SigmoidDifference{a, slope(), slope(), a + (rng() % 5 == 0 ? -w : w), rng() % 2 == 0};
}

/// random_case's mix with a SigmoidDifference inserted at a random position (or replacing every
/// term), degrees of 1 and 1e-300 among the random ones.
Case with_sigmoid_difference(std::mt19937& rng, int flavour) {
    const Case base = random_case(rng, flavour);
    Case c;
    c.shapes = base.shapes;
    const std::size_t at = rng() % (c.shapes.size() + 1);
    c.shapes.insert(c.shapes.begin() + static_cast<std::ptrdiff_t>(at), random_sigmoid_difference(rng));
    if (rng() % 6 == 0)
        for (auto& shape : c.shapes) shape = random_sigmoid_difference(rng);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const auto& shape : c.shapes) {
        const unsigned pick = rng() % 8;
        const double d = pick == 0 ? 1.0 : (pick == 1 ? 1e-300 : 0.05 + 0.95 * u(rng));
        c.terms.push_back({&shape, rng() % 5 == 0 ? 0.5 + 0.5 * u(rng) : 1.0, d});
    }
    if (rng() % 5 == 0) c.terms.push_back(c.terms.front()); // one term activated by two rules
    return c;
}

/// The fast path against the general method on `cases` random mixes under every activation and
/// accumulation given; where they differ by more than 1e-9 of the range, a 2·10⁶-cell brute force
/// decides, and the fast path must be within 1e-8 of the range of it and not the farther one.
/// Returns how many runs the fast path took.
int compare_mixes(unsigned seed, int cases, std::initializer_list<TNorm> activations,
                  std::initializer_list<model::SNorm> accumulations, Case (*make)(std::mt19937&, int)) {
    std::mt19937 rng(seed);
    int taken = 0, arbitrated = 0, runs = 0;
    for (int k = 0; k < cases; ++k) {
        const Case c = make(rng, k % 3);
        for (TNorm act : activations) {
            for (model::SNorm acc : accumulations) {
                Aggregation agg;
                agg.activation = act;
                agg.accumulation = acc;
                agg.nsum = model::NormalizedSumMode::global;
                agg.low = -2;
                agg.high = 14;
                const double range = agg.high - agg.low, tol = 1e-9 * range;
                double r = 0;
                ++runs;
                taken += detail::defuzzify_curved(Defuzzifier::centroid, c.terms, agg, nullptr, r) ? 1 : 0;
                SCOPED_TRACE(::testing::Message() << "seed " << seed << " case " << k << " " << model::keyword(act)
                                                  << "/" << model::keyword(acc));
                DefuzzifyReport fast_report, general_report;
                const double cog = run(Defuzzifier::centroid, c, agg, true, &fast_report);
                const double cog_ref = run(Defuzzifier::centroid, c, agg, false, &general_report);
                const double coa = run(Defuzzifier::bisector, c, agg, true);
                const double coa_ref = run(Defuzzifier::bisector, c, agg, false);
                if (std::isnan(cog_ref) || std::isnan(cog)) {
                    // both empty, or the area underflows: then the brute force must see nothing either
                    if (std::isnan(cog_ref) != std::isnan(cog)) {
                        const Reference ref = brute_force(c, agg, 2'000'000);
                        EXPECT_LE(ref.area, 1e-280) << "fast " << cog << " general " << cog_ref;
                    }
                    continue;
                }
                double peak = 0.0;
                for (const auto& t : c.terms) peak = std::max(peak, t.height);
                EXPECT_LE(fast_report.area_error, 1e-9 * range * peak);
                if (std::abs(cog - cog_ref) <= tol && std::abs(coa - coa_ref) <= tol) continue;
                ++arbitrated;
                const Reference ref = brute_force(c, agg, 2'000'000);
                if (std::getenv("DUMP") && std::abs(cog - ref.centroid) > 1e-8 * range) {
                    for (const auto& t : c.terms) {
                        std::printf("term h=%.17g d=%.17g idx=%zu:", t.height, t.degree, t.shape->index());
                        std::visit([](const auto& sh) {
                            const double* p = reinterpret_cast<const double*>(&sh);
                            for (std::size_t i = 0; i < sizeof(sh) / sizeof(double); ++i) std::printf(" %.17g", p[i]);
                        }, *t.shape);
                        std::printf("\n");
                    }
                }
                EXPECT_NEAR(cog, ref.centroid, 1e-8 * range);
                EXPECT_NEAR(coa, ref.bisector, 1e-8 * range);
                EXPECT_LE(std::abs(cog - ref.centroid), std::abs(cog_ref - ref.centroid) + tol);
                EXPECT_LE(std::abs(coa - ref.bisector), std::abs(coa_ref - ref.bisector) + tol);
            }
        }
    }
    EXPECT_LE(arbitrated, runs / 20);
    std::printf("seed %u: %d of %d runs on the fast path, %d settled by brute force\n", seed, taken, runs, arbitrated);
    return taken;
}

TEST(DefuzzifyCurved, SigmoidDifferenceInEveryPosition) {
    const int runs = 2 * 700;
    const int taken = compare_mixes(31u, 700, {TNorm::minimum, TNorm::product}, {model::SNorm::maximum},
                                    with_sigmoid_difference);
    EXPECT_GT(taken, runs * 9 / 10);
}

TEST(DefuzzifyCurved, SigmoidDifferenceExtremaAreKinks) {
    // s₁ − s₂ with slopes 10 and 30 (AllTerms): one hump, and clip levels on both sides of it
    const model::Membership p = model::SigmoidDifference{4.75, 10.0, 30.0, 5.25, false};
    for (double d : {1.0, 0.9, 0.5, 0.1, 1e-3, 1e-300}) {
        Case c;
        c.terms = {{&p, 1.0, d}};
        Aggregation agg;
        agg.low = 0;
        agg.high = 6.5;
        const Reference ref = brute_force(c, agg, 2'000'000);
        SCOPED_TRACE(::testing::Message() << "degree " << d);
        double r = 0;
        EXPECT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, c.terms, agg, nullptr, r));
        DefuzzifyReport report;
        EXPECT_NEAR(run(Defuzzifier::centroid, c, agg, true, &report), ref.centroid, 1e-9 * 6.5);
        EXPECT_NEAR(run(Defuzzifier::bisector, c, agg, true), ref.bisector, 1e-9 * 6.5);
        EXPECT_NEAR(report.area, ref.area, 1e-9 * 6.5 * d);
        EXPECT_TRUE(report.exact); // clipped constants and sigmoid moments in closed form
    }
}

TEST(DefuzzifyCurved, BellMomentsInClosedForm) {
    // A Bell whose 2·slope is an integer in [2, 64] is integrated by partial fractions (and its
    // tail series): exact, and equal to brute force on pieces at every level of the side, from the
    // plateau to tails far below 1/17, odd and even powers, clipped and scaled.
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 40; ++k) {
        const double slope = 0.5 * static_cast<double>(2 + rng() % 63);
        const double centre = -4.0 + 20.0 * u(rng), width = (k % 2 == 0 ? -1.0 : 1.0) * (0.3 + 3.0 * u(rng));
        const model::Membership bell = model::Bell{centre, width, slope};
        const double degree = k % 5 == 0 ? 1.0 : (k % 5 == 1 ? 1e-300 : 0.05 + 0.95 * u(rng));
        Case c;
        c.terms = {{&bell, k % 3 == 0 ? 0.5 + 0.5 * u(rng) : 1.0, degree}};
        for (TNorm act : {TNorm::minimum, TNorm::product}) {
            const Aggregation agg = on_test_range(act);
            const double range = agg.high - agg.low;
            SCOPED_TRACE(::testing::Message() << "case " << k << " slope " << slope << " " << model::keyword(act));
            DefuzzifyReport report;
            const double cog = run(Defuzzifier::centroid, c, agg, true, &report);
            const Reference ref = brute_force(c, agg, 2'000'000);
            if (std::isnan(ref.centroid)) {
                EXPECT_TRUE(std::isnan(cog));
                continue;
            }
            EXPECT_TRUE(report.exact);
            EXPECT_EQ(report.area_error, 0.0);
            EXPECT_NEAR(cog, ref.centroid, 1e-9 * range);
            EXPECT_NEAR(run(Defuzzifier::bisector, c, agg, true), ref.bisector, 1e-9 * range);
            EXPECT_NEAR(report.area, ref.area, 1e-9 * range * c.terms[0].height * std::min(1.0, degree));
            EXPECT_NEAR(cog, run(Defuzzifier::centroid, c, agg, false), 1e-9 * range);
        }
    }
    // far tails only: a Bell centred 10 widths outside the range keeps its relative accuracy
    const model::Membership far = model::Bell{-12.0, 1.0, 2.0};
    Case c;
    c.terms = {{&far, 1.0, 1.0}};
    const Aggregation agg = on_test_range(TNorm::minimum);
    DefuzzifyReport report;
    const double cog = run(Defuzzifier::centroid, c, agg, true, &report);
    // ∫ 1/(1 + t⁴) and ∫ t/(1 + t⁴) over t ∈ [10, 26] from their antiderivatives, in long double
    // (in double, f(26) − f(10) would lose four digits to cancellation)
    const auto f = [](long double t) {
        const long double r = std::sqrt(2.0L);
        return (std::log((t * t + r * t + 1) / (t * t - r * t + 1)) + 2 * std::atan(r * t + 1) + 2 * std::atan(r * t - 1)) /
               (4 * r);
    };
    const auto g = [](long double t) { return 0.5L * std::atan(t * t); };
    const double area = static_cast<double>(f(26) - f(10));
    const double first = static_cast<double>(g(26) - g(10));
    EXPECT_NEAR(report.area, area, 1e-15 * area);
    EXPECT_NEAR(cog, -12.0 + first / area, 1e-12);
}

TEST(DefuzzifyCurved, SmoothSumsMatchGeneralMethod) {
    using model::SNorm;
    const std::initializer_list<TNorm> acts{TNorm::minimum, TNorm::product, TNorm::einstein_product,
                                            TNorm::hamacher_product};
    const std::initializer_list<SNorm> accs{SNorm::einstein_sum, SNorm::algebraic_sum, SNorm::unbounded_sum,
                                            SNorm::normalized_sum};
    const int taken = compare_mixes(77u, 120, acts, accs, random_case);
    EXPECT_GT(taken, 120 * 16 * 9 / 10);
    compare_mixes(78u, 60, acts, accs, with_sigmoid_difference);
}

TEST(DefuzzifyCurved, SmoothSumsMatchBruteForce) {
    // investment_portfolio (fuzzylite corpus): EPROD activation, ESUM accumulation, Gaussians
    const model::Membership g15 = model::Gaussian{15, 10}, g50 = model::Gaussian{50, 10}, g85 = model::Gaussian{85, 10};
    for (double d : {1.0, 0.6, 1e-300}) {
        Case c;
        c.terms = {{&g85, 1, d}, {&g15, 1, 0.3}, {&g50, 1, 0.5 * d}, {&g50, 1, 0.2}};
        for (TNorm act : {TNorm::einstein_product, TNorm::hamacher_product}) {
            Aggregation agg;
            agg.activation = act;
            agg.accumulation = model::SNorm::einstein_sum;
            agg.low = 0;
            agg.high = 100;
            const Reference ref = brute_force(c, agg, 2'000'000);
            SCOPED_TRACE(::testing::Message() << "degree " << d << " " << model::keyword(act));
            DefuzzifyReport report;
            EXPECT_NEAR(run(Defuzzifier::centroid, c, agg, true, &report), ref.centroid, 1e-9 * 100);
            EXPECT_NEAR(run(Defuzzifier::bisector, c, agg, true), ref.bisector, 1e-9 * 100);
            EXPECT_NEAR(report.area, ref.area, 1e-9 * 100);
            EXPECT_FALSE(report.exact);
        }
    }
}

/// Equal to the bit, or both NaN.
bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (std::isnan(a) && std::isnan(b)); }

/// The output of c's shapes prepared by prepare_curved (one shape in seven left out, as one with
/// parameters bound at run time is), and c's terms pointing at it (into `prepared`).
CurvedOutput prepare_case(const Case& c, const Aggregation& agg, Defuzzifier d, std::mt19937& rng, Case& prepared) {
    std::vector<const model::Membership*> shapes;
    for (const auto& shape : c.shapes) shapes.push_back(rng() % 7 == 0 ? nullptr : &shape);
    prepared.terms = c.terms;
    for (auto& t : prepared.terms) {
        const auto i = static_cast<std::uint32_t>(t.shape - c.shapes.data());
        t.term = shapes[i] ? i : no_term;
    }
    return prepare_curved(d, shapes, agg);
}

TEST(DefuzzifyCurved, PreparedOutputsMatchUnprepared) {
    // What prepare_curved() computes once is what each call computed: under MAX (and whenever the
    // prepared quadrature nodes are not used) the results are the same to the bit; the smooth sums
    // on the prepared nodes integrate over the breakpoints of every prepared term, the same to the
    // bit when those are the activated ones and within the error bound otherwise.
    using model::SNorm;
    struct Ops { TNorm act; SNorm acc; };
    const Ops ops[] = {{TNorm::minimum, SNorm::maximum},          {TNorm::product, SNorm::maximum},
                       {TNorm::product, SNorm::algebraic_sum},    {TNorm::einstein_product, SNorm::einstein_sum},
                       {TNorm::hamacher_product, SNorm::unbounded_sum}, {TNorm::einstein_product, SNorm::normalized_sum},
                       {TNorm::minimum, SNorm::einstein_sum},     {TNorm::product, SNorm::einstein_sum}};
    std::mt19937 rng(314);
    int on_nodes = 0, other_breaks = 0, compared = 0, arbitrated = 0;
    for (int k = 0; k < 400; ++k) {
        Case c = k % 2 == 0 ? random_case(rng, k % 3) : with_sigmoid_difference(rng, k % 3);
        for (auto& t : c.terms)
            if (rng() % 4 == 0) t.degree = 0.0; // a rule that did not fire
        for (const Ops& o : ops) {
            Aggregation agg;
            agg.activation = o.act;
            agg.accumulation = o.acc;
            agg.nsum = model::NormalizedSumMode::global;
            agg.low = -2;
            agg.high = 14;
            const double range = agg.high - agg.low;
            for (Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector}) {
                Case p;
                const CurvedOutput prepared = prepare_case(c, agg, d, rng, p);
                Aggregation with = agg;
                with.curved = &prepared;
                SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(o.act) << "/"
                                                  << model::keyword(o.acc) << " " << model::keyword(d));
                DefuzzifyReport before, after;
                const double a = run(d, c, agg, true, &before);
                const double b = run(d, p, with, true, &after);
                ++compared;
                // the nodes are used when every activated copy is prepared and there is no clip
                bool nodes = !prepared.sums_mu.empty() && o.act != TNorm::minimum;
                std::vector<bool> active(c.shapes.size(), false);
                for (const auto& t : p.terms)
                    if (t.degree > 0.0) {
                        active[t.shape - c.shapes.data()] = true;
                        nodes = nodes && t.term != no_term;
                    }
                bool same_breaks = true;
                for (std::size_t i = 0; i < c.shapes.size(); ++i)
                    if (prepared.own[i].n > 0 && !active[i]) same_breaks = false;
                on_nodes += nodes ? 1 : 0;
                // Bells of the prepared table's power interpolate their closed form (within 1e-12
                // relative, BellTableMatchesPartialFractions): not the same bits
                bool bell_table = false;
                for (const auto& t : p.terms)
                    if (const auto* bell = std::get_if<model::Bell>(t.shape); bell && t.degree > 0.0)
                        bell_table = bell_table || 2.0 * bell->slope == static_cast<double>(prepared.bell_power);
                if (!nodes && bell_table) {
                    if (std::isnan(a)) {
                        EXPECT_TRUE(std::isnan(b)) << b;
                    } else {
                        EXPECT_NEAR(a, b, 1e-12 * range);
                        EXPECT_NEAR(before.area, after.area, 1e-12 * before.area);
                        EXPECT_EQ(before.exact, after.exact);
                    }
                    continue;
                }
                if (!nodes || same_breaks) {
                    EXPECT_TRUE(same(a, b)) << a << " vs " << b;
                    EXPECT_TRUE(same(before.area, after.area));
                    EXPECT_TRUE(same(before.area_error, after.area_error));
                    EXPECT_EQ(before.exact, after.exact);
                    continue;
                }
                ++other_breaks;
                if (std::isnan(a)) {
                    EXPECT_TRUE(std::isnan(b)) << b;
                    continue;
                }
                double peak = 0.0;
                for (const auto& t : c.terms) peak = std::max(peak, t.height * std::max(1.0, t.degree));
                EXPECT_LE(after.area_error, 1e-9 * range * peak);
                if (std::abs(a - b) <= 1e-9 * range) {
                    EXPECT_NEAR(before.area, after.area, 1e-9 * range * peak);
                    continue;
                }
                // They differ: brute force decides, and the prepared nodes must not be the farther
                // (the finer breakpoints have helped a steep SigmoidProduct that one panel missed
                // with a small estimate; degrees of 1e-300 lose digits to subnormals either way).
                ++arbitrated;
                const Reference ref = brute_force(c, agg, 2'000'000);
                const double r = d == Defuzzifier::centroid ? ref.centroid : ref.bisector;
                EXPECT_LE(std::abs(b - r), std::abs(a - r) + 1e-9 * range) << a << " vs " << b << ", brute force " << r;
            }
        }
    }
    EXPECT_GT(on_nodes, compared / 10);
    EXPECT_GT(other_breaks, compared / 50);
    EXPECT_LE(arbitrated, other_breaks / 50);
    std::printf("%d runs, %d on prepared nodes, %d of them over other breakpoints, %d settled by brute force\n", compared,
                on_nodes, other_breaks, arbitrated);
}

TEST(DefuzzifyCurved, PreparedSmoothSumsMatchAReferenceQuadrature) {
    // investment_portfolio's output (fuzzylite corpus): three Gaussians of σ = 10 on [0, 100],
    // AboutFifty activated by two rules, under EPROD, HPROD and PROD with ESUM, ASUM and SUM, at
    // random degrees (some 0, some 1e-300), prepared. The reference is the 20-point Gauss–Legendre
    // rule on 400 panels of 0.25 (the means are panel ends), summed in long double: on these
    // analytic pieces exact to rounding. The centroid must be within 1e-9 of the range of it.
    using model::SNorm;
    const std::vector<model::Membership> shapes{model::Gaussian{15, 10}, model::Gaussian{50, 10}, model::Gaussian{85, 10}};
    const std::vector<const model::Membership*> pointers{&shapes[0], &shapes[1], &shapes[2]};
    std::mt19937 rng(2027);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto& legendre = quadrature::legendre();
    int checked = 0;
    for (TNorm act : {TNorm::einstein_product, TNorm::hamacher_product, TNorm::product}) {
        for (SNorm acc : {SNorm::einstein_sum, SNorm::algebraic_sum, SNorm::unbounded_sum}) {
            Aggregation agg;
            agg.activation = act;
            agg.accumulation = acc;
            agg.low = 0;
            agg.high = 100;
            const CurvedOutput prepared = prepare_curved(Defuzzifier::centroid, pointers, agg);
            ASSERT_EQ(prepared.sums_n_breaks, 5u); // 0, 15, 50, 85, 100
            Aggregation with = agg;
            with.curved = &prepared;
            for (int k = 0; k < 60; ++k) {
                const auto degree = [&] {
                    const unsigned pick = rng() % 8;
                    return pick == 0 ? 0.0 : pick == 1 ? 1.0 : pick == 2 ? 1e-300 : u(rng);
                };
                Case c;
                c.terms = {{&shapes[2], 1, degree(), 2}, {&shapes[0], 1, degree(), 0}, {&shapes[1], 1, 0.5 * degree(), 1},
                           {&shapes[1], 1, 0.5 * degree(), 1}};
                long double area = 0, moment = 0;
                for (int panel = 0; panel < 400; ++panel) {
                    const double lo = 0.25 * panel, half = 0.125;
                    for (std::size_t i = 0; i < 20; ++i) {
                        const double x = lo + half + half * legendre.nodes[20][i];
                        double g = 0.0;
                        for (const Activated& t : c.terms)
                            g = s_norm(acc, g, t_norm(act, t.degree, t.height * membership(*t.shape, x)));
                        area += static_cast<long double>(legendre.weights[20][i]) * half * g;
                        moment += static_cast<long double>(legendre.weights[20][i]) * half * g * x;
                    }
                }
                SCOPED_TRACE(::testing::Message() << model::keyword(act) << "/" << model::keyword(acc) << " case " << k);
                DefuzzifyReport report;
                const double cog = run(Defuzzifier::centroid, c, with, true, &report);
                if (!(area > 0)) {
                    EXPECT_TRUE(std::isnan(cog));
                    continue;
                }
                if (area < 1e-250L) continue; // below what the Gauss rule and the cut see alike
                EXPECT_NEAR(cog, static_cast<double>(moment / area), 1e-9 * 100);
                EXPECT_NEAR(report.area, static_cast<double>(area), 1e-9 * 100);
                EXPECT_LE(report.area_error, 1e-9 * 100);
                EXPECT_NEAR(run(Defuzzifier::bisector, c, with, true), run(Defuzzifier::bisector, c, agg, true), 1e-9 * 100);
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 400);
}

TEST(DefuzzifyCurved, SmoothSumsFoldPairedCopiesAsCopyByCopy) {
    // Two copies of one shape and height under PROD or EPROD fold as one fraction of quadratics in
    // μ (since round 8; numerics.md, "Smooth sums"). Against the same output with the second copy
    // on an equal shape of its own, so that it is not paired and folds copy by copy as before: the
    // aggregates differ by rounding (about 1e-16 relative), so centroid and bisector must agree to
    // 1e-12 of the range and the area to 1e-12 relative, and the results differ in their last bits
    // (the pairs ran). 300 random mixes with every term repeated (at its own degree, or at a random
    // one: PROD pairs only equal degrees), EPROD and PROD × ESUM, ASUM, SUM.
    using model::SNorm;
    std::mt19937 rng(88);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0, differ = 0;
    for (int k = 0; k < 300; ++k) {
        Case paired = random_case(rng, k % 3);
        const std::size_t n = paired.terms.size();
        for (std::size_t i = 0; i < n; ++i) {
            Activated copy = paired.terms[i];
            if (k % 2 == 1) copy.degree = u(rng);
            paired.terms.push_back(copy);
        }
        Case single;
        const std::size_t m = paired.shapes.size();
        single.shapes.reserve(2 * m);
        for (int twice = 0; twice < 2; ++twice) single.shapes.insert(single.shapes.end(), paired.shapes.begin(), paired.shapes.end());
        single.terms = paired.terms;
        for (std::size_t i = 0; i < 2 * n; ++i)
            single.terms[i].shape = &single.shapes[static_cast<std::size_t>(paired.terms[i].shape - paired.shapes.data()) + (i < n ? 0 : m)];
        for (TNorm act : {TNorm::einstein_product, TNorm::product})
            for (SNorm acc : {SNorm::einstein_sum, SNorm::algebraic_sum, SNorm::unbounded_sum}) {
                Aggregation agg;
                agg.activation = act;
                agg.accumulation = acc;
                agg.low = -2;
                agg.high = 14;
                const double range = agg.high - agg.low;
                SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(act) << "/" << model::keyword(acc));
                for (Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector}) {
                    DefuzzifyReport a, b;
                    const double x = run(d, paired, agg, true, &a), y = run(d, single, agg, true, &b);
                    if (std::isnan(x)) {
                        EXPECT_TRUE(std::isnan(y)) << y;
                        continue;
                    }
                    EXPECT_NEAR(x, y, 1e-12 * range);
                    EXPECT_NEAR(a.area, b.area, 1e-12 * b.area);
                    differ += a.area != b.area || x != y ? 1 : 0;
                    ++checked;
                }
            }
    }
    EXPECT_GT(checked, 3000);
    EXPECT_GT(differ, checked / 10); // the pairs took their own arithmetic (not the copy-by-copy fold)
}

TEST(DefuzzifyCurved, MatchesBruteForce) {
    std::mt19937 rng(2026);
    for (int k = 0; k < 6; ++k) {
        const Case c = random_case(rng, k % 3);
        for (TNorm act : {TNorm::minimum, TNorm::product}) {
            Aggregation agg;
            agg.activation = act;
            agg.low = -2;
            agg.high = 14;
            const Reference ref = brute_force(c, agg, 1'000'000);
            SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(act));
            DefuzzifyReport report;
            const double cog = run(Defuzzifier::centroid, c, agg, true, &report);
            if (std::isnan(ref.centroid)) {
                EXPECT_TRUE(std::isnan(cog));
                continue;
            }
            // the midpoint rule's own error is O(h²) on smooth pieces, O(h) at jumps
            EXPECT_NEAR(cog, ref.centroid, 1e-7 * (agg.high - agg.low));
            EXPECT_NEAR(report.area, ref.area, 1e-7 * (agg.high - agg.low));
        }
    }
}

/// ∫ ACCU ACT(dⱼ, hⱼ·μⱼ) and its first moment over [low, high] by the 20-point Gauss–Legendre rule
/// on `panels` equal panels, summed in long double: on smooth integrands far finer than any
/// feature, exact to rounding.
Reference fine_gauss(const Case& c, const Aggregation& agg, int panels) {
    const auto& legendre = quadrature::legendre();
    const double width = (agg.high - agg.low) / panels, half = 0.5 * width;
    long double area = 0, moment = 0;
    for (int panel = 0; panel < panels; ++panel) {
        const double centre = agg.low + half + width * panel;
        for (std::size_t i = 0; i < 20; ++i) {
            const double x = centre + half * legendre.nodes[20][i];
            double g = 0.0;
            for (const Activated& t : c.terms)
                g = s_norm(agg.accumulation, g, t_norm(agg.activation, t.degree, t.height * membership(*t.shape, x)));
            area += static_cast<long double>(legendre.weights[20][i]) * half * g;
            moment += static_cast<long double>(legendre.weights[20][i]) * half * g * x;
        }
    }
    Reference r;
    r.area = static_cast<double>(area);
    r.centroid = static_cast<double>(moment / area);
    return r;
}

TEST(DefuzzifyCurved, QuadratureErrorBoundHoldsForTailsAndSmallAreas) {
    // Cases where the 20/14 (or 15/7) estimate was accepted against 1e-10·peak·(high − low) although
    // the centroid was far from 1e-9 of the range: (1) PreparedOutputsMatchUnprepared's case 56, a
    // slope-7.5 Bell centred outside [−2, 14] whose tail (area 3e-14) was integrated to an absolute
    // 1e-19 (estimate 1e-16, honest) but a relative 4e-6 (centroid off by 5e-6, unprepared; the
    // prepared path split at the other term's centre); (2) a Gaussian of σ = 0.01 centred 5σ
    // beyond the range, which no node of one panel over [−2, 14] sees (area 9e-27 for 3.7e-10,
    // estimate 2e-26, centroid off by 0.05); (3) the same Bell with slope 7.3 under MAX
    // (Gauss–Kronrod, centroid off by 8e-4); (4) case 169: a SigmoidDifference at degree 1e-300
    // (centroid off by 0.015 at an honest estimate of 2e-301 for the area 1e-299).
    using model::SNorm;
    const model::Membership bell = model::Bell{16.835003964339055, 0.4836435641245514, 7.5};
    const model::Membership other = model::Bell{8.7959142467474045, 2.4446341267896226, 4.8535430654725831};
    const model::Membership bell_73 = model::Bell{16.835003964339055, 0.4836435641245514, 7.3};
    const model::Membership narrow = model::Gaussian{14.05, 0.01};
    const model::Membership difference =
        model::SigmoidDifference{8.9030491243962295, 12.686353998771802, -17.2544681928735, 12.458258129438072, false};
    struct Row {
        const model::Membership* shape;
        double degree;
        TNorm act;
        SNorm acc;
    };
    const Row rows[] = {
        {&bell, 0.055331018932120814, TNorm::product, SNorm::algebraic_sum},
        {&bell, 0.055331018932120814, TNorm::einstein_product, SNorm::einstein_sum},
        {&narrow, 0.055331018932120814, TNorm::product, SNorm::einstein_sum},
        {&narrow, 0.055331018932120814, TNorm::einstein_product, SNorm::algebraic_sum},
        {&bell_73, 0.055331018932120814, TNorm::product, SNorm::maximum},
        {&bell_73, 0.055331018932120814, TNorm::minimum, SNorm::maximum},
        {&difference, 1e-300, TNorm::product, SNorm::algebraic_sum},
        {&difference, 1e-300, TNorm::einstein_product, SNorm::einstein_sum},
    };
    const std::vector<const model::Membership*> shapes{&bell, &other, &bell_73, &narrow, &difference};
    for (const Row& row : rows) {
        Aggregation agg;
        agg.activation = row.act;
        agg.accumulation = row.acc;
        agg.low = -2;
        agg.high = 14;
        const double range = agg.high - agg.low;
        Case c;
        const auto term = static_cast<std::uint32_t>(std::find(shapes.begin(), shapes.end(), row.shape) - shapes.begin());
        c.terms = {{row.shape, 0.94261580672648515, row.degree, term}, {&other, 1.0, 0.0, 1}};
        // a SigmoidDifference's kink (|s₁ − s₂| = 0) inside a panel: the midpoint rule instead
        const Reference ref = row.shape == &difference ? brute_force(c, agg, 2'000'000) : fine_gauss(c, agg, 3200);
        const CurvedOutput prepared = prepare_curved(Defuzzifier::centroid, shapes, agg);
        Aggregation with = agg;
        with.curved = &prepared;
        for (const Aggregation* a : {&agg, &with}) {
            SCOPED_TRACE(::testing::Message() << row.shape->index() << " " << model::keyword(row.act) << "/"
                                              << model::keyword(row.acc) << (a == &with ? " prepared" : ""));
            double r = 0;
            ASSERT_TRUE(detail::defuzzify_curved(Defuzzifier::centroid, c.terms, *a, nullptr, r));
            DefuzzifyReport report;
            const double cog = run(Defuzzifier::centroid, c, *a, true, &report);
            EXPECT_NEAR(cog, ref.centroid, 1e-9 * range);
            EXPECT_NEAR(report.area, ref.area, 1e-9 * ref.area);
            if (row.shape != &difference) { // the reference is exact to rounding: the bound must hold
                EXPECT_LE(std::abs(report.area - ref.area), report.area_error + 1e-15 * ref.area);
            }
        }
    }
}

TEST(DefuzzifyCurved, SigmoidDifferenceClippedAtTinyDegreesNearItsZero) {
    // |s₁ − s₂| with both sigmoids at 1 − 5e-12 where they are equal (x₀ ≈ 10.95): the direct
    // difference rounds to 0 within about 1e-6 of x₀, while the pieces integrate the mirrored
    // sigmoids s̄₂ − s̄₁, which do not. A clip crossing found with the rounded values lay 1e-6 from
    // the true one, and the piece between was integrated unclipped: at degree 1e-30 to 1e-300 the
    // area was 2.3e-22 (at most 16·degree is possible) and the centroid 10.95, not 6, reported
    // exact. Reference: the midpoint rule in long double with the mirrored sigmoids, on 10⁶ cells
    // within 0.05 of x₀ (10⁻⁷ wide: the notch where |s₁ − s₂| < degree is 1.4e-7 wide at 1e-17)
    // and 10⁵ on each side, where μ is clipped (or, at 1e-12, smooth).
    const model::SigmoidDifference s{8.9030491243962295, 12.686353998771802, -17.2544681928735, 12.458258129438072, false};
    const model::Membership difference = s;
    const double height = 0.94261580672648515;
    Aggregation agg;
    agg.activation = TNorm::minimum;
    agg.low = -2;
    agg.high = 14;
    const double range = agg.high - agg.low;
    const double x0 = (s.rising * s.left - s.falling * s.right) / (s.rising - s.falling);
    const auto logistic = [](long double t) { return 1.0L / (1.0L + std::exp(-t)); };
    for (double degree : {1e-12, 1e-17, 1e-20, 1e-30, 1e-100, 1e-300}) {
        SCOPED_TRACE(::testing::Message() << "degree " << degree);
        long double area = 0, moment = 0;
        const auto cells = [&](long double from, long double to, int n) {
            const long double dx = (to - from) / n;
            for (int i = 0; i < n; ++i) {
                const long double x = from + (i + 0.5L) * dx;
                const long double a1 = s.rising * (x - s.left), a2 = s.falling * (x - s.right);
                const long double d = a1 > 0 && a2 > 0 ? logistic(-a2) - logistic(-a1) : logistic(a1) - logistic(a2);
                const long double y = std::min(static_cast<long double>(degree), height * std::abs(d));
                area += y * dx;
                moment += y * x * dx;
            }
        };
        cells(agg.low, x0 - 0.05, 100'000);
        cells(x0 - 0.05, x0 + 0.05, 1'000'000);
        cells(x0 + 0.05, agg.high, 100'000);
        const double ref_area = static_cast<double>(area), ref_centroid = static_cast<double>(moment / area);
        Case c;
        c.terms = {{&difference, height, degree}};
        DefuzzifyReport report;
        const double cog = run(Defuzzifier::centroid, c, agg, true, &report);
        EXPECT_TRUE(report.exact);
        EXPECT_LE(report.area, degree * range * (1 + 1e-12));
        EXPECT_NEAR(report.area, ref_area, 1e-9 * ref_area);
        EXPECT_NEAR(cog, ref_centroid, 1e-9 * range);
    }
}

/// The centroid and area by the midpoint rule in long double, on 2·10⁶ cells spread over the
/// panels between the Cosines' support ends (where μ jumps from 0 to a tiny clip: a cell across
/// such a jump would be off by O(cell)).
Reference split_brute_force(const Case& c, const Aggregation& agg) {
    std::vector<double> ends{agg.low, agg.high};
    for (const Activated& t : c.terms)
        if (const auto* q = std::get_if<model::Cosine>(t.shape))
            for (double x : {q->center - 0.5 * q->width, q->center + 0.5 * q->width})
                if (x > agg.low && x < agg.high) ends.push_back(x);
    std::sort(ends.begin(), ends.end());
    long double area = 0, moment = 0;
    for (std::size_t p = 0; p + 1 < ends.size(); ++p) {
        const long double a = ends[p], b = ends[p + 1];
        const auto n = static_cast<std::size_t>(2e6 * static_cast<double>((b - a) / (agg.high - agg.low))) + 1;
        const long double dx = (b - a) / n;
        for (std::size_t i = 0; i < n; ++i) {
            const long double x = a + (i + 0.5L) * dx;
            double g = 0.0;
            for (const Activated& t : c.terms)
                g = s_norm(agg.accumulation, g,
                           t_norm(agg.activation, t.degree, t.height * membership(*t.shape, static_cast<double>(x))));
            area += g * dx;
            moment += g * x * dx;
        }
    }
    Reference r;
    r.area = static_cast<double>(area);
    if (area > 0) r.centroid = static_cast<double>(moment / area);
    return r;
}

TEST(DefuzzifyCurved, EqualWidthCosinesAndBellsMatchGeneralMethod) {
    // Cosines of one width, or Bells of one width and slope, with one k: the envelope from the
    // distances to their centres (Engine::symmetric_envelope), against the general breakpoint
    // method to 1e-9 of the range (centroid, bisector, area relative); where they differ, a midpoint
    // rule split at the support ends decides the centroid and area (the fast path within 1e-8 and no
    // farther than the general method, which misses a tail at tiny clips). Centres inside
    // and outside [−2, 14] (half of them crowded into [4, 8]), coinciding ones, degrees equal, above
    // the height, or down to 1e-300, up to 9 terms (9 take the sweep), under MIN and under PROD with
    // one degree.
    std::mt19937 rng(46);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0, arbitrated = 0;
    for (int k = 0; k < 600; ++k) {
        const int family = k % 3; // Cosines, Bells of integer 2·slope, Bells of another slope
        const double width = (family == 0 ? 0.3 : 0.1) + 4.0 * u(rng);
        const double slope = family == 1 ? 0.5 * static_cast<double>(1 + rng() % 16) : 0.6 + 6.0 * u(rng);
        const double height = rng() % 3 == 0 ? 0.3 + 0.7 * u(rng) : 1.0;
        const TNorm act = rng() % 4 == 0 ? TNorm::product : TNorm::minimum;
        const std::size_t n = 1 + rng() % 9;
        // every other triple crowded into [4, 8], where clipped tops hide other terms' sides and
        // the leader stack pops (Engine::symmetric_envelope)
        const bool crowded = (k / 3) % 2 == 1;
        Case c;
        c.shapes.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            double centre = crowded ? 4.0 + 4.0 * u(rng) : -5.0 + 22.0 * u(rng);
            if (i > 0 && rng() % 6 == 0) // coinciding centres
                centre = family == 0 ? std::get<model::Cosine>(c.shapes[0]).center : std::get<model::Bell>(c.shapes[0]).center;
            if (family == 0) c.shapes.emplace_back(model::Cosine{centre, width});
            else c.shapes.emplace_back(model::Bell{centre, rng() % 2 ? width : -width, slope});
        }
        const double shared = 0.05 + 0.95 * u(rng);
        for (std::size_t i = 0; i < n; ++i) {
            double d = u(rng);
            switch (rng() % 8) {
            case 0: d = 1e-300; break;
            case 1: d = 1e-12 * u(rng); break;
            case 2: d = 1.0; break;
            case 3: d = shared; break;
            default: break;
            }
            if (act == TNorm::product) d = shared;
            c.terms.push_back({&c.shapes[i], height, d});
        }
        const Aggregation agg = on_test_range(act);
        const double range = agg.high - agg.low;
        SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(act) << " n " << n);
        const Both both = run_both(c, agg);
        const DefuzzifyReport &fast_report = both.fast, &general_report = both.general;
        const double cog = both.cog, cog_ref = both.cog_ref, coa = both.coa, coa_ref = both.coa_ref;
        if (std::isnan(cog_ref)) {
            EXPECT_TRUE(std::isnan(cog));
            continue;
        }
        const double tol = 1e-9 * range;
        if (std::abs(cog - cog_ref) <= tol && std::abs(coa - coa_ref) <= tol &&
            std::abs(fast_report.area - general_report.area) <= tol * fast_report.area) {
            ++checked;
        } else {
            ++arbitrated;
            const Reference ref = split_brute_force(c, agg);
            EXPECT_NEAR(cog, ref.centroid, 1e-8 * range);
            EXPECT_LE(std::abs(cog - ref.centroid), std::abs(cog_ref - ref.centroid) + tol);
            EXPECT_LE(std::abs(fast_report.area - ref.area), std::abs(general_report.area - ref.area) + 1e-9 * ref.area);
            EXPECT_NEAR(fast_report.area, ref.area, 1e-8 * ref.area);
        }
        if (n <= 8 && (family == 0 || (family == 1 && slope >= 1.0))) { // closed forms (2·slope ≥ 2)
            EXPECT_TRUE(fast_report.exact);
        }
    }
    EXPECT_GT(checked, 500);
    EXPECT_LE(arbitrated, 30);
    std::printf("equal-width Cosines and Bells: %d agree with the general method, %d settled by brute force\n",
                checked, arbitrated);
}

TEST(DefuzzifyCurved, BisectorInACosineTailIsAccurate) {
    // The output range holds only the tail of a Cosine near one end e of its support, [e − δ, e + δ]:
    // μ = ½(1 − cos φ), φ = ω·s from that end (s the distance), so the bisector solves
    // G(ω·s) = ½G(ω·δ) with G(φ) = φ − sin φ, and the centroid is at s = H(ωδ)/(ω·G(ωδ)), H(φ) =
    // ∫₀^φ ψ(1 − cos ψ). Both in long double by their series. The bisector's Newton steps integrate
    // the piece from its start; ½(Δx + Δ sin θ/ω) cancels there (10 % off at δ = 1e-5).
    const auto series = [](long double phi, bool moment) {
        long double sum = 0, term = phi, fact = 1;
        for (int k = 1; k <= 12; ++k) {
            term *= phi * phi;
            fact *= (2.0L * k) * (2.0L * k + 1);
            const long double sign = k % 2 == 1 ? 1 : -1;
            sum += moment ? sign * term * phi * (2.0L * k + 1) / (fact * (2.0L * k + 2)) : sign * term / fact;
        }
        return sum;
    };
    for (const double width : {2.0, 0.3, 40.0})
        for (const double delta : {1e-3, 1e-5, 1e-7})
            for (const double side : {-1.0, 1.0}) {
                const model::Membership cosine = model::Cosine{1.5, width};
                const double e = 1.5 + side * 0.5 * width;
                Case c;
                c.terms = {{&cosine, 1.0, 1.0}};
                Aggregation agg;
                agg.low = e - delta;
                agg.high = e + delta;
                // 1e-9 of the range, or a few ulps of e where that is finer than the doubles there
                const double tol = 1e-9 * (agg.high - agg.low) + 8 * std::numeric_limits<double>::epsilon() * std::abs(e);
                const long double omega = 2 * std::numbers::pi_v<long double> / width;
                const long double g = series(omega * delta, false);
                long double lo = 0, hi = delta; // s with G(ω·s) = ½G(ω·δ)
                for (int it = 0; it < 200; ++it) {
                    const long double s = 0.5L * (lo + hi);
                    (series(omega * s, false) < 0.5L * g ? lo : hi) = s;
                }
                const long double bar = series(omega * delta, true) / (omega * g);
                SCOPED_TRACE(::testing::Message() << "width " << width << " delta " << delta << " side " << side);
                // the mass lies on the support's side of e
                EXPECT_NEAR(run(Defuzzifier::bisector, c, agg, true), static_cast<double>(e - side * 0.5L * (lo + hi)),
                            tol);
                EXPECT_NEAR(run(Defuzzifier::centroid, c, agg, true), static_cast<double>(e - side * bar), tol);
            }
}

TEST(DefuzzifyCurved, BellTableMatchesPartialFractions) {
    // The prepared table of a Bell's antiderivatives (CurvedOutput::bell_table, Chebyshev panels of
    // a sixteenth of the roots' distance from the real axis) against the partial fractions it
    // interpolates, on the unprepared path: lone Bells of 2·slope p from 2 to 64, clipped so that
    // the pieces start and end anywhere from the plateau to the tail (short ones, from 1e-4 of a
    // width, included), centres inside and outside the range, under MIN and PROD, centroid and area
    // to 1e-12 relative (the largest difference seen is 1.2e-13, at the level of the partial
    // fractions' own rounding); and mam21's four Bells of slope 8 at random degrees.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int compared = 0;
    for (int k = 0; k < 3000; ++k) {
        const unsigned power = 2 + static_cast<unsigned>(rng() % 63);
        const double width = 0.05 + 3.0 * u(rng);
        Case c;
        c.shapes.reserve(4);
        const bool four = k % 4 == 0; // mam21's output: slope 8, width 1.67, centres ±1.67 and ±5
        const int n = four ? 4 : 1;
        for (int i = 0; i < n; ++i) {
            if (four) c.shapes.emplace_back(model::Bell{(i < 2 ? -1.0 : 1.0) * (i % 2 == 0 ? 5.0 : 1.67), 1.67, 8.0});
            else c.shapes.emplace_back(model::Bell{-4.0 + 22.0 * u(rng), rng() % 2 ? width : -width, 0.5 * power});
        }
        for (int i = 0; i < n; ++i) {
            double d = u(rng);
            if (rng() % 5 == 0) d = 1.0 - 1e-4 * u(rng); // a clip point just off the centre
            if (rng() % 7 == 0) d = 1e-6 * u(rng);      // out in the tail
            c.terms.push_back({&c.shapes[static_cast<std::size_t>(i)], 1.0, d, static_cast<std::uint32_t>(i)});
        }
        const TNorm act = rng() % 3 == 0 ? TNorm::product : TNorm::minimum;
        Aggregation agg;
        agg.activation = act;
        agg.low = four ? -5 : -2;
        agg.high = four ? 5 : 14;
        const double range = agg.high - agg.low;
        std::vector<const model::Membership*> shapes;
        for (const auto& m : c.shapes) shapes.push_back(&m);
        const CurvedOutput prepared = prepare_curved(Defuzzifier::centroid, shapes, agg);
        ASSERT_EQ(prepared.bell_power, four ? 16u : power);
        Aggregation with = agg;
        with.curved = &prepared;
        SCOPED_TRACE(::testing::Message() << "case " << k << " p " << prepared.bell_power);
        DefuzzifyReport plain, table;
        const double a = run(Defuzzifier::centroid, c, agg, true, &plain);
        const double b = run(Defuzzifier::centroid, c, with, true, &table);
        if (std::isnan(a)) {
            EXPECT_TRUE(std::isnan(b));
            continue;
        }
        EXPECT_NEAR(a, b, 1e-12 * range);
        EXPECT_NEAR(plain.area, table.area, 1e-12 * plain.area);
        EXPECT_TRUE(table.exact);
        ++compared;
    }
    EXPECT_GT(compared, 2500);
}

TEST(DefuzzifyCurved, BellTailTableMatchesLongDoubleSeries) {
    // The prepared tails of a Bell (in CurvedOutput::bell_table: R(t) = ∫ₜ^∞ ds/(1 + sᵖ) and Q(t) =
    // ∫ₜ^∞ s ds/(1 + sᵖ) in Chebyshev panels from tᵖ = 16 to tᵖ ≈ 2²⁴, the series beyond) against
    // their series Σₖ (−1)ᵏ⁺¹ t^{1−pk}/(pk − 1) and Σₖ (−1)ᵏ⁺¹ t^{2−pk}/(pk − 2) in long double: lone
    // unclipped Bells of 2·slope p from 3 to 64 on a range [a, b] (in widths from the centre, either
    // side) inside the tail, from 1e-3·a long (shorter parts take the series) to across the whole
    // table and beyond it: area to 2e-12 relative, centroid to 2e-10 of the range, which is the
    // piece. The largest seen are 6.2e-13 and 8.4e-11, on the shortest pieces, where R(a) − R(b) ≈
    // 1e-3·(p − 1)·R(a) keeps about 13 of R's digits; the reference loses 5e-17 relative there.
    const auto tail = [](unsigned p, long double t, bool moment) {
        long double tp = 1.0L;
        for (unsigned i = 0; i < p; ++i) tp *= t;
        long double x = moment ? t * t : t, sum = 0.0L, sign = 1.0L;
        for (unsigned k = 1; k <= 60; ++k) {
            x /= tp;
            sum += sign * x / (static_cast<long double>(p) * k - (moment ? 2.0L : 1.0L));
            sign = -sign;
        }
        return sum;
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst_area = 0.0, worst_centroid = 0.0;
    for (int k = 0; k < 3000; ++k) {
        const unsigned p = 3 + static_cast<unsigned>(rng() % 62);
        const double width = 0.05 + 3.0 * u(rng), centre = -3.0 + 6.0 * u(rng);
        const double start = std::pow(16.0, 1.0 / p), far = 1.2 * std::pow(2.0, 24.0 / p);
        const double a = start * (1.0 + 1e-9) + (far - start) * u(rng);
        const double length = a * std::exp(std::log(1e-3) + (std::log(2.0 * far / a) - std::log(1e-3)) * u(rng));
        const double b = a + length;
        const double side = rng() % 2 ? 1.0 : -1.0;
        const model::Membership bell = model::Bell{centre, rng() % 2 ? width : -width, 0.5 * p};
        Case c;
        c.terms = {{&bell, 1.0, 1.0, 0}};
        Aggregation agg;
        agg.low = side > 0 ? centre + a * width : centre - b * width;
        agg.high = side > 0 ? centre + b * width : centre - a * width;
        const std::array<const model::Membership*, 1> shapes{&bell};
        const CurvedOutput prepared = prepare_curved(Defuzzifier::centroid, shapes, agg);
        ASSERT_EQ(prepared.bell_power, p);
        ASSERT_GT(prepared.bell_table[1], 0.0); // panels of the tails
        agg.curved = &prepared;
        // the range's ends are rounded: the reference takes them as they are
        const long double ta = (side > 0 ? agg.low - centre : centre - agg.high) / static_cast<long double>(width);
        const long double tb = (side > 0 ? agg.high - centre : centre - agg.low) / static_cast<long double>(width);
        const long double area = width * (tail(p, ta, false) - tail(p, tb, false));
        const long double first = static_cast<long double>(width) * width * (tail(p, ta, true) - tail(p, tb, true));
        const long double centroid = centre + side * first / area;
        DefuzzifyReport report;
        const double got = run(Defuzzifier::centroid, c, agg, true, &report);
        SCOPED_TRACE(::testing::Message() << "case " << k << " p " << p << " t " << a << " .. " << b);
        const double range = agg.high - agg.low;
        const double area_error = std::abs(report.area - static_cast<double>(area)) / static_cast<double>(area);
        const double centroid_error = std::abs(got - static_cast<double>(centroid)) / range;
        EXPECT_LE(area_error, 2e-12);
        EXPECT_LE(centroid_error, 2e-10);
        EXPECT_TRUE(report.exact);
        worst_area = std::max(worst_area, area_error);
        worst_centroid = std::max(worst_centroid, centroid_error);
    }
    std::printf("Bell tails: largest relative area error %.2g, centroid error %.2g of the range\n", worst_area,
                worst_centroid);
}

TEST(DefuzzifyCurved, GaussianSumsInClosedFormMatchAPiecewiseReference) {
    // The closed form of ASUM/SUM of Gaussians (erfc from e^{−z²}, eval/fast_erfc.hpp, and
    // fast_exp since round 6; std::erfc and std::exp before) against the aggregate integrated by
    // the 20-point Gauss–Legendre rule on 64 panels between every two clip points (where it is
    // analytic), in long double: centroid to 1e-12 of the range and area to 1e-12 relative (the
    // closed form before round 6 met the same). mamdani_tip_calculator's two outputs (three
    // Gaussians, the middle one activated twice) and random mixes, at 600 random degree vectors.
    using model::SNorm;
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto& legendre = quadrature::legendre();
    int checked = 0;
    for (int k = 0; k < 600; ++k) {
        Case c;
        Aggregation agg;
        if (k % 3 == 2) { // a random mix on [−2, 14]
            const int n = 1 + static_cast<int>(rng() % 5);
            c.shapes.reserve(static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i) c.shapes.emplace_back(model::Gaussian{-5.0 + 22.0 * u(rng), 0.05 + 2.5 * u(rng)});
            agg.low = -2.0;
            agg.high = 14.0;
        } else { // the tip calculator's Tip on [0, 30] or CheckPlusTip on [1, 1.3]
            const bool tip = k % 3 == 0;
            for (double m : {10.0, 15.0, 20.0})
                c.shapes.emplace_back(model::Gaussian{tip ? m : 1.0 + m / 100.0, tip ? 2.0 : 0.02});
            agg.low = tip ? 0.0 : 1.0;
            agg.high = tip ? 30.0 : 1.3;
        }
        for (const auto& sh : c.shapes) c.terms.push_back({&sh, 1.0, u(rng)});
        if (c.shapes.size() == 3) c.terms.push_back({&c.shapes[1], 1.0, u(rng)}); // rules 2 and 3
        if (k % 7 == 0) c.terms.back().degree = 1e-3 * u(rng);
        // copies of one Gaussian (equal products, shared since round 8): one term three times, one
        // more at an equal degree (equal under PROD too)
        if (k % 5 == 1) {
            c.terms.push_back({c.terms[0].shape, 1.0, u(rng)});
            c.terms.push_back({c.terms[0].shape, 1.0, u(rng)});
            c.terms.push_back(c.terms.back());
        }
        for (TNorm act : {TNorm::minimum, TNorm::product})
            for (SNorm acc : {SNorm::algebraic_sum, SNorm::unbounded_sum}) {
                agg.activation = act;
                agg.accumulation = acc;
                std::vector<double> cuts{agg.low, agg.high};
                for (const Activated& t : c.terms) {
                    const auto& g = std::get<model::Gaussian>(*t.shape);
                    if (act != TNorm::minimum || !(t.degree < t.height)) continue;
                    const double r = g.sd * std::sqrt(2.0 * std::log(t.height / t.degree));
                    for (double x : {g.mean - r, g.mean + r})
                        if (x > agg.low && x < agg.high) cuts.push_back(x);
                }
                std::sort(cuts.begin(), cuts.end());
                long double area = 0, moment = 0;
                for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
                    const double width = (cuts[j + 1] - cuts[j]) / 64, half = 0.5 * width;
                    for (int panel = 0; panel < 64; ++panel) {
                        const double centre = cuts[j] + half + width * panel;
                        for (std::size_t i = 0; i < 20; ++i) {
                            const double x = centre + half * legendre.nodes[20][i];
                            double g = 0.0;
                            for (const Activated& t : c.terms)
                                g = s_norm(acc, g, t_norm(act, t.degree, t.height * membership(*t.shape, x)));
                            area += static_cast<long double>(legendre.weights[20][i]) * half * g;
                            moment += static_cast<long double>(legendre.weights[20][i]) * half * g * x;
                        }
                    }
                }
                SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(act) << "/"
                                                  << model::keyword(acc));
                DefuzzifyReport report;
                const double cog = run(Defuzzifier::centroid, c, agg, true, &report);
                ASSERT_TRUE(report.exact); // the closed form ran
                if (std::isnan(cog)) { // the general method's tail cut: every Gaussian below 1e-17 in the range
                    EXPECT_LT(area, 1e-17L * (agg.high - agg.low));
                    continue;
                }
                if (!(area > 1e-200L)) continue;
                EXPECT_NEAR(cog, static_cast<double>(moment / area), 1e-12 * (agg.high - agg.low));
                EXPECT_NEAR(report.area, static_cast<double>(area), 1e-12 * static_cast<double>(area));
                ++checked;
            }
    }
    EXPECT_GT(checked, 2300);
}

TEST(DefuzzifyCurved, SmoothSumsOfSubnormalAreaStopAtTheResolution) {
    // A total area of 0 or subnormal made the area-relative tolerance 0 (or a few 2⁻¹⁰⁷⁴): the
    // refinement then bisected after rounding noise (up to 510 evaluations here where 68 suffice, up to
    // the 200-panel cap per piece). Now an area of 0 is answered at once (NaN) and the tolerance has the floor of
    // the integrand's resolution, 64·2⁻¹⁰⁷⁴ per unit length.
    using model::SNorm;
    const model::Membership gauss = model::Gaussian{5.0, 1.0};
    const model::Membership other = model::Gaussian{3.0, 0.5};
    for (const TNorm act : {TNorm::product, TNorm::einstein_product})
        for (const double degree : {1e-318, 3e-322, 5e-324}) {
            Aggregation agg;
            agg.activation = act;
            agg.accumulation = SNorm::einstein_sum;
            agg.low = 0.0;
            agg.high = 10.0;
            Case c;
            c.terms = {{&gauss, 1.0, degree, 0}, {&other, 1.0, degree, 1}};
            const std::vector<const model::Membership*> shapes{&gauss, &other};
            const CurvedOutput prepared = prepare_curved(Defuzzifier::centroid, shapes, agg);
            Aggregation with = agg;
            with.curved = &prepared;
            for (const Aggregation* a : {&agg, &with}) {
                SCOPED_TRACE(::testing::Message() << model::keyword(act) << " degree " << degree
                                                  << (a == &with ? " prepared" : ""));
                DefuzzifyReport report;
                const double cog = run(Defuzzifier::centroid, c, *a, true, &report);
                // the unprepared first pass is 34 evaluations per piece
                EXPECT_LE(report.evaluations, 34u * report.pieces + 34u * 8u);
                if (std::isnan(cog)) {
                    EXPECT_FALSE(report.area > 0.0);
                    continue;
                }
                // the areas' weighted means, to the bits that subnormals keep (about 20 at 1e-318;
                // at 3e-322 the values are multiples of 2⁻¹⁰⁷⁴ and only the range can be asserted)
                EXPECT_GE(cog, 0.0);
                EXPECT_LE(cog, 10.0);
                if (degree > 1e-320) {
                    EXPECT_NEAR(cog, (5.0 * 1.0 + 3.0 * 0.5) / 1.5, 1e-3);
                }
            }
        }
}

} // namespace
} // namespace fuzzy::eval
