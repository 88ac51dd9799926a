// SPDX-License-Identifier: MIT
#include "eval/defuzzify.hpp"

#include "eval/membership.hpp"
#include "eval/norms.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fuzzy::eval {
namespace {

using model::Defuzzifier;
using model::SNorm;
using model::TNorm;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

const std::vector<SNorm> all_accumulations{
    SNorm::maximum, SNorm::algebraic_sum, SNorm::bounded_sum, SNorm::drastic_sum, SNorm::einstein_sum,
    SNorm::hamacher_sum, SNorm::nilpotent_maximum, SNorm::normalized_sum, SNorm::unbounded_sum};

double run(Defuzzifier d, const std::vector<Activated>& terms, const Aggregation& agg,
           DefuzzifyReport* report = nullptr) {
    std::vector<double> scratch(scratch_size(terms));
    return defuzzify(d, terms, agg, scratch, report);
}

// ---------------------------------------------------------------------------------------------
// Brute force: the midpoint rule on n cells in long double with Kahan sums.

struct Reference {
    double centroid = nan, bisector = nan, area = 0.0;
};

double aggregate(const std::vector<Activated>& terms, const Aggregation& agg, double x) {
    double g = 0.0;
    const SNorm acc = agg.accumulation == SNorm::normalized_sum && agg.nsum == model::NormalizedSumMode::global
                          ? SNorm::unbounded_sum : agg.accumulation;
    for (const Activated& t : terms)
        g = s_norm(acc, g, t_norm(agg.activation, t.degree, t.height * membership(*t.shape, x)));
    return g;
}

Reference brute_force(const std::vector<Activated>& terms, const Aggregation& agg, std::size_t n) {
    const long double dx = (static_cast<long double>(agg.high) - agg.low) / n;
    std::vector<double> y(n);
    double peak = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        y[i] = aggregate(terms, agg, static_cast<double>(agg.low + (i + 0.5L) * dx));
        peak = std::max(peak, y[i]);
    }
    // IEC NSUM: divide by max(1, max Σ) (does not change any defuzzifier; done for honesty)
    const double norm = agg.accumulation == SNorm::normalized_sum && agg.nsum == model::NormalizedSumMode::global
                            ? std::max(1.0, peak) : 1.0;
    long double area = 0, moment = 0, ca = 0, cm = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const long double x = agg.low + (i + 0.5L) * dx;
        const long double f = y[i] / norm;
        const long double ya = f - ca, ta = area + ya;
        ca = (ta - area) - ya; area = ta;
        const long double ym = f * x - cm, tm = moment + ym;
        cm = (tm - moment) - ym; moment = tm;
    }
    Reference r;
    r.area = static_cast<double>(area * dx);
    if (!(area > 0)) return r;
    r.centroid = static_cast<double>(moment / area);
    // bisector: the cell where the running sum crosses half, μ taken constant within the cell
    long double run_sum = 0;
    const long double half = area / 2;
    for (std::size_t i = 0; i < n; ++i) {
        const long double f = y[i] / norm;
        if (run_sum + f >= half) {
            const long double t = f > 0 ? (half - run_sum) / f : 0.5L;
            r.bisector = static_cast<double>(agg.low + (i + t) * dx);
            break;
        }
        run_sum += f;
    }
    return r;
}

// ---------------------------------------------------------------------------------------------

TEST(Defuzzify, JFuzzyLogicTipperExactCentroid) {
    // tipper.fcl: service = 3, food = 7
    const model::Membership poor = model::Points{{0, 4}, {1, 0}};
    const model::Membership good = model::Points{{1, 4, 6, 9}, {0, 1, 1, 0}};
    const model::Membership excellent = model::Points{{6, 9}, {0, 1}};
    const model::Membership rancid = model::Points{{0, 1, 3}, {1, 1, 0}};
    const model::Membership delicious = model::Points{{7, 9}, {0, 1}};
    const model::Membership cheap = model::Points{{0, 5, 10}, {0, 1, 0}};
    const model::Membership average = model::Points{{10, 15, 20}, {0, 1, 0}};
    const model::Membership generous = model::Points{{20, 25, 30}, {0, 1, 0}};
    const double service = 3, food = 7;
    const double r1 = std::max(membership(poor, service), membership(rancid, food));
    const double r2 = membership(good, service);
    const double r3 = std::min(membership(excellent, service), membership(delicious, food));
    const std::vector<Activated> terms{{&cheap, 1, r1}, {&average, 1, r2}, {&generous, 1, r3}};
    Aggregation agg;
    agg.low = 0;
    agg.high = 30;
    DefuzzifyReport report;
    EXPECT_NEAR(run(Defuzzifier::centroid, terms, agg, &report), 11.7015706806, 1e-10);
    EXPECT_TRUE(report.exact);
    EXPECT_EQ(report.area_error, 0.0);
    // fuzzylite 6.0 with Centroid 100 (anchors §4.3)
    agg.resolution = 100;
    EXPECT_NEAR(run(Defuzzifier::centroid, terms, agg), 11.7021031208, 1e-10);
}

TEST(Defuzzify, MaximumDefuzzifiersOnAClippedPlateau) {
    const model::Membership a = model::Triangle{0, 5, 10};
    const model::Membership b = model::Triangle{10, 15, 20};
    const std::vector<Activated> terms{{&a, 1, 0.25}, {&b, 1, 2.0 / 3.0}};
    Aggregation agg;
    agg.low = 0;
    agg.high = 30;
    EXPECT_NEAR(run(Defuzzifier::smallest_of_maximum, terms, agg), 10 + 5.0 * 2 / 3, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::largest_of_maximum, terms, agg), 20 - 5.0 * 2 / 3, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, terms, agg), 15, 1e-12);
    // two equal plateaus: SOM/LOM span both, MOM is the first plateau's middle (fuzzylite 6.0)
    const std::vector<Activated> twin{{&a, 1, 0.5}, {&b, 1, 0.5}};
    EXPECT_NEAR(run(Defuzzifier::smallest_of_maximum, twin, agg), 2.5, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::largest_of_maximum, twin, agg), 17.5, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, twin, agg), 5, 1e-12);
    // an unclipped peak (PROD): a single point
    agg.activation = TNorm::product;
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, terms, agg), 15, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::smallest_of_maximum, terms, agg), 15, 1e-12);
    // a rectangle's plateau includes its ends
    const model::Membership r = model::Rectangle{3, 4};
    const std::vector<Activated> rect{{&r, 1, 1.0}};
    EXPECT_NEAR(run(Defuzzifier::smallest_of_maximum, rect, agg), 3, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::largest_of_maximum, rect, agg), 4, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::centroid, rect, agg), 3.5, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::bisector, rect, agg), 3.5, 1e-12);
    // curved: the maximum of a sum of two Gaussians lies between their means
    const model::Membership g1 = model::Gaussian{4, 1};
    const model::Membership g2 = model::Gaussian{5, 1};
    const std::vector<Activated> gs{{&g1, 1, 1}, {&g2, 1, 1}};
    agg.accumulation = SNorm::unbounded_sum;
    agg.low = -20; // the tails matter at 1e-9
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, gs, agg), 4.5, 1e-7);
    EXPECT_NEAR(run(Defuzzifier::centroid, gs, agg), 4.5, 1e-9);
}

TEST(Defuzzify, EmptyZeroAreaAndBadRange) {
    const model::Membership a = model::Triangle{0, 5, 10};
    const model::Membership s = model::Singleton{3};
    Aggregation agg;
    agg.low = 0;
    agg.high = 10;
    for (Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum,
                          Defuzzifier::smallest_of_maximum, Defuzzifier::largest_of_maximum}) {
        for (std::uint32_t res : {0u, 100u}) {
            agg.resolution = res;
            agg.low = 0;
            agg.high = 10;
            EXPECT_TRUE(std::isnan(run(d, {}, agg)));
            EXPECT_TRUE(std::isnan(run(d, {{&a, 1, 0.0}}, agg)));
            EXPECT_TRUE(std::isnan(run(d, {{&s, 1, 1.0}}, agg))) << "singletons have no area";
            agg.low = 20;
            agg.high = 30; // the term lies outside the range
            EXPECT_TRUE(std::isnan(run(d, {{&a, 1, 1.0}}, agg)));
            agg.low = -inf;
            EXPECT_TRUE(std::isnan(run(d, {{&a, 1, 1.0}}, agg)));
            agg.low = 0;
            agg.high = nan;
            EXPECT_TRUE(std::isnan(run(d, {{&a, 1, 1.0}}, agg)));
        }
    }
    std::vector<double> tiny(1);
    const std::vector<Activated> one{{&a, 1, 1.0}};
    agg.low = 0;
    agg.high = 10;
    agg.resolution = 0;
    EXPECT_TRUE(std::isnan(defuzzify(Defuzzifier::centroid, one, agg, tiny))) << "too little scratch";
    EXPECT_TRUE(std::isnan(defuzzify(Defuzzifier::weighted_average, one, agg, tiny)));
}

// ---------------------------------------------------------------------------------------------
// Random aggregates against brute force.

struct Case {
    std::vector<model::Membership> shapes;
    std::vector<Activated> terms;
};

Case random_linear_case(std::mt19937& rng, bool continuous) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Case c;
    const int n = 2 + static_cast<int>(rng() % 5);
    c.shapes.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i < n; ++i) {
        const double a = -1.0 + 10.0 * u(rng);
        const double w1 = 0.2 + 3.0 * u(rng), w2 = 3.0 * u(rng), w3 = 0.2 + 3.0 * u(rng);
        switch (rng() % (continuous ? 3 : 5)) {
        case 0: c.shapes.emplace_back(model::Triangle{a, a + w1, a + w1 + w3}); break;
        case 1: c.shapes.emplace_back(model::Trapezoid{a, a + w1, a + w1 + w2, a + w1 + w2 + w3}); break;
        case 2: c.shapes.emplace_back(model::Points{{a, a + w1, a + w1 + w2, a + w1 + w2 + w3},
                                                    {0.2 * u(rng), 1.0, 0.5 * u(rng) + 0.3, 0.0}}); break;
        case 3: c.shapes.emplace_back(model::Rectangle{a, a + w1}); break;
        default: c.shapes.emplace_back(model::Ramp{a, a + (rng() % 2 ? w1 : -w1)}); break;
        }
    }
    for (const auto& s : c.shapes) c.terms.push_back({&s, 0.5 + 0.5 * u(rng), 0.05 + 0.95 * u(rng)});
    // the same term twice (two rules): sums must count it twice
    c.terms.push_back({&c.shapes[0], c.terms[0].height, 0.3 + 0.5 * u(rng)});
    return c;
}

Case random_curved_case(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Case c;
    const int n = 2 + static_cast<int>(rng() % 4);
    c.shapes.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double m = 1.0 + 8.0 * u(rng), s = 0.3 + 1.5 * u(rng);
        switch (rng() % 10) {
        case 0: c.shapes.emplace_back(model::Gaussian{m, s}); break;
        case 1: c.shapes.emplace_back(model::Bell{m, s, 1.0 + 2.0 * u(rng)}); break;
        case 2: c.shapes.emplace_back(model::Sigmoid{m, (rng() % 2 ? 1.0 : -1.0) * (0.5 + 3.0 * u(rng))}); break;
        case 3: c.shapes.emplace_back(model::Cosine{m, 1.0 + 4.0 * u(rng)}); break;
        case 4: c.shapes.emplace_back(model::PiShape{m - 2 * s, m - s * u(rng), m + s * u(rng), m + 2 * s}); break;
        case 5: c.shapes.emplace_back(model::SShape{m - s, m + s}); break;
        case 6: c.shapes.emplace_back(model::Spike{m, 2.0 + 8.0 * u(rng)}); break;
        case 7: c.shapes.emplace_back(model::GaussianProduct{m, s, m + s * u(rng), 0.5 * s + 0.2}); break;
        case 8: c.shapes.emplace_back(model::SigmoidDifference{m - s, 2.0 + 2 * u(rng), 2.0 + 2 * u(rng), m + s, false}); break;
        default: c.shapes.emplace_back(model::Triangle{m - s, m, m + 2 * s}); break; // mixed with a PL term
        }
    }
    for (const auto& s : c.shapes) c.terms.push_back({&s, 0.6 + 0.4 * u(rng), 0.1 + 0.9 * u(rng)});
    return c;
}

std::string label(SNorm s, TNorm t, model::NormalizedSumMode m) {
    std::string r(model::keyword(s));
    if (s == SNorm::normalized_sum) r += m == model::NormalizedSumMode::global ? "(global)" : "(pointwise)";
    return r + "/" + std::string(model::keyword(t));
}

bool discontinuous(SNorm s) { return s == SNorm::drastic_sum || s == SNorm::nilpotent_maximum; }

void check_against_brute_force(bool curved, int cases, std::size_t samples) {
    std::mt19937 rng(curved ? 20261213u : 1213u);
    for (int k = 0; k < cases; ++k) {
        const Case c = curved ? random_curved_case(rng) : random_linear_case(rng, k % 3 != 0);
        const bool has_jumps = !curved && k % 3 == 0;
        for (TNorm act : {TNorm::minimum, TNorm::product}) {
            for (SNorm acc : all_accumulations) {
                for (auto mode : {model::NormalizedSumMode::pointwise, model::NormalizedSumMode::global}) {
                    if (mode == model::NormalizedSumMode::global && acc != SNorm::normalized_sum) continue;
                    Aggregation agg;
                    agg.activation = act;
                    agg.accumulation = acc;
                    agg.nsum = mode;
                    agg.low = -2;
                    agg.high = 14;
                    const Reference ref = brute_force(c.terms, agg, samples);
                    DefuzzifyReport report;
                    const double cog = run(Defuzzifier::centroid, c.terms, agg, &report);
                    const double coa = run(Defuzzifier::bisector, c.terms, agg);
                    const double range = agg.high - agg.low;
                    const double h = range / static_cast<double>(samples);
                    // A jump inside a cell makes the midpoint reference err by O(h); smooth
                    // pieces and kinks only by O(h²).
                    const double tol = (has_jumps || discontinuous(acc))
                                           ? 20.0 * h
                                           : (curved ? 1e-8 : 1e-9) * range;
                    SCOPED_TRACE(::testing::Message() << "case " << k << " " << label(acc, act, mode));
                    EXPECT_NEAR(cog, ref.centroid, tol);
                    EXPECT_NEAR(coa, ref.bisector, std::max(tol, 1e-8 * range));
                    // report.area is before IEC NSUM scaling
                    if (mode == model::NormalizedSumMode::pointwise) {
                        EXPECT_NEAR(report.area, ref.area, std::max(tol, 1e-9) * std::max(1.0, ref.area));
                    }
                    double peak = 0.0;
                    for (const auto& t : c.terms) peak = std::max(peak, t.height);
                    EXPECT_LE(report.area_error, 1e-9 * range * peak);
                    if (!curved && acc != SNorm::einstein_sum && acc != SNorm::hamacher_sum) {
                        EXPECT_TRUE(report.exact);
                    }
                }
            }
        }
    }
}

TEST(Defuzzify, PiecewiseLinearMatchesBruteForce) { check_against_brute_force(false, 9, 2'000'000); }
TEST(Defuzzify, CurvedMatchesBruteForce) { check_against_brute_force(true, 6, 2'000'000); }

TEST(Defuzzify, EveryActivationMatchesBruteForce) {
    std::mt19937 rng(99);
    for (int k = 0; k < 4; ++k) {
        const Case c = k % 2 ? random_curved_case(rng) : random_linear_case(rng, true);
        for (int t = 0; t <= int(TNorm::nilpotent_minimum); ++t) {
            for (SNorm acc : {SNorm::maximum, SNorm::unbounded_sum, SNorm::algebraic_sum, SNorm::bounded_sum}) {
                Aggregation agg;
                agg.activation = TNorm(t);
                agg.accumulation = acc;
                agg.low = -2;
                agg.high = 14;
                const std::size_t n = 1'000'000;
                const Reference ref = brute_force(c.terms, agg, n);
                const double h = (agg.high - agg.low) / n;
                // NMIN and DPROD jump where μ crosses 1 − degree (or reaches 1): O(h) reference
                const bool jumps = agg.activation == TNorm::nilpotent_minimum ||
                                   agg.activation == TNorm::drastic_product;
                const double tol = jumps ? 20 * h : 1e-8 * (agg.high - agg.low);
                SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(TNorm(t)) << "/"
                                                  << model::keyword(acc));
                if (std::isnan(ref.centroid)) {
                    EXPECT_TRUE(std::isnan(run(Defuzzifier::centroid, c.terms, agg)));
                    continue;
                }
                EXPECT_NEAR(run(Defuzzifier::centroid, c.terms, agg), ref.centroid, tol);
                EXPECT_NEAR(run(Defuzzifier::bisector, c.terms, agg), ref.bisector, std::max(tol, 1e-7));
            }
        }
    }
}

TEST(Defuzzify, FunctionTermsReadVariables) {
    // μ(x) = max(0, 1 − |x − v0| / 2) as a Function term centred on a variable
    using Op = model::Expression::Op;
    model::Function f;
    const auto node = [](Op op, double v = 0.0, std::uint32_t var = 0) {
        return model::Expression::Node{op, v, static_cast<model::VariableId>(var)};
    };
    f.expr.tape = {node(Op::number, 0.0), node(Op::number, 1.0), node(Op::argument), node(Op::variable, 0, 0),
                   node(Op::subtract), node(Op::abs), node(Op::number, 2.0), node(Op::divide),
                   node(Op::subtract), node(Op::max)};
    const model::Membership shape = f;
    const std::vector<double> vars{3.25};
    const std::vector<Activated> terms{{&shape, 1.0, 0.5}};
    Aggregation agg;
    agg.low = 0;
    agg.high = 10;
    agg.variable_values = vars;
    EXPECT_NEAR(run(Defuzzifier::centroid, terms, agg), 3.25, 1e-9);
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, terms, agg), 3.25, 1e-9);
    agg.resolution = 100;
    EXPECT_NEAR(run(Defuzzifier::centroid, terms, agg), 3.25, 1e-9);
}

TEST(Defuzzify, MaximaMatchDenseSampling) {
    std::mt19937 rng(77);
    for (int k = 0; k < 20; ++k) {
        const bool curved = k % 2 == 1;
        const Case c = curved ? random_curved_case(rng) : random_linear_case(rng, true);
        for (SNorm acc : {SNorm::maximum, SNorm::unbounded_sum, SNorm::algebraic_sum, SNorm::einstein_sum}) {
            Aggregation agg;
            agg.accumulation = acc;
            agg.low = -2;
            agg.high = 14;
            const std::size_t n = 400'000;
            const double dx = (agg.high - agg.low) / n;
            double best = -1, som = nan, lom = nan;
            for (std::size_t i = 0; i < n; ++i) {
                const double x = agg.low + (i + 0.5) * dx;
                const double y = aggregate(c.terms, agg, x);
                if (y > best * (1 + 1e-9)) { best = y; som = lom = x; }
                else if (y >= best * (1 - 1e-9)) lom = x;
            }
            SCOPED_TRACE(::testing::Message() << "case " << k << " " << model::keyword(acc));
            // plateaus are found exactly; a smooth single peak is located to the sampling step
            EXPECT_NEAR(run(Defuzzifier::smallest_of_maximum, c.terms, agg), som, curved ? 2e-4 : 2 * dx);
            EXPECT_NEAR(run(Defuzzifier::largest_of_maximum, c.terms, agg), lom, curved ? 2e-4 : 2 * dx);
        }
    }
}

// ---------------------------------------------------------------------------------------------

// ---------------------------------------------------------------------------------------------
// Scale and clip regressions of the general path (Aggregation::fast_paths = false), which the
// piecewise-linear fast path exposed.

double general(Defuzzifier d, const std::vector<Activated>& terms, Aggregation agg) {
    agg.fast_paths = false;
    return run(d, terms, agg);
}

TEST(Defuzzify, BisectorDoesNotDependOnACommonScale) {
    // μ = d·trapezoid under PROD: the bisector of trapezoid 0-2-3-4 on [1, 4] (area 2.25) is
    // 2.375 for every d > 0. It squared the piece's end value, which underflows at 1e-300 (2.75).
    Aggregation agg;
    agg.activation = TNorm::product;
    agg.low = 1.0;
    agg.high = 10.0;
    const model::Membership trapezoid = model::Trapezoid{0.0, 2.0, 3.0, 4.0};
    for (const double d : {1.0, 0.5, 1e-10, 1e-100, 1e-200, 1e-300, 2.5e-308}) {
        EXPECT_NEAR(general(Defuzzifier::bisector, {{&trapezoid, 1.0, d}}, agg), 2.375, 1e-12) << d;
        EXPECT_NEAR(general(Defuzzifier::centroid, {{&trapezoid, 1.0, d}}, agg),
                    general(Defuzzifier::centroid, {{&trapezoid, 1.0, 1.0}}, agg), 1e-12) << d;
    }
    // Random piecewise-linear terms, one alone or several with degrees s·rᵢ (MAX of sᵢ-scaled
    // terms is s times the MAX): the bisector and centroid at s are those at s = 1.
    std::mt19937_64 random(4242);
    const auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); };
    for (int trial = 0; trial < 400; ++trial) {
        const double low = uniform(-10.0, 5.0), high = low + uniform(0.5, 20.0);
        agg.low = low;
        agg.high = high;
        const std::size_t n = trial % 2 == 0 ? 1 : 1 + trial % 5;
        std::vector<model::Membership> shapes;
        for (std::size_t i = 0; i < n; ++i) {
            std::vector<double> v(4);
            for (double& x : v) x = uniform(low - 0.1 * (high - low), high + 0.1 * (high - low));
            std::sort(v.begin(), v.end());
            if (trial % 7 == 0) v[1] = v[0]; // a vertical edge
            if (i % 3 == 0) shapes.push_back(model::Triangle{v[0], v[1], v[3]});
            else if (i % 3 == 1) shapes.push_back(model::Trapezoid{v[0], v[1], v[2], v[3]});
            else {
                model::Points pts;
                pts.x = v;
                pts.y = {0.0, uniform(0.2, 1.0), uniform(0.2, 1.0), 0.0};
                shapes.push_back(pts);
            }
        }
        std::vector<double> r(n);
        for (double& x : r) x = uniform(0.1, 1.0);
        const auto scaled = [&](double s) {
            std::vector<Activated> terms;
            for (std::size_t i = 0; i < n; ++i) terms.push_back({&shapes[i], 1.0, s * r[i]});
            return terms;
        };
        const double tol = 1e-11 * std::max({std::abs(low), std::abs(high), high - low});
        const double b1 = general(Defuzzifier::bisector, scaled(1.0), agg);
        const double c1 = general(Defuzzifier::centroid, scaled(1.0), agg);
        for (int k = 1; k <= 300; k += 23) {
            const double s = std::pow(10.0, -k);
            if (std::isnan(b1)) {
                EXPECT_TRUE(std::isnan(general(Defuzzifier::bisector, scaled(s), agg))) << trial;
                continue;
            }
            EXPECT_NEAR(general(Defuzzifier::bisector, scaled(s), agg), b1, tol) << "trial " << trial << " s " << s;
            EXPECT_NEAR(general(Defuzzifier::centroid, scaled(s), agg), c1, tol) << "trial " << trial << " s " << s;
        }
    }
}

TEST(Defuzzify, CurvedBisectorDoesNotDependOnACommonScale) {
    // Curved terms under PROD and MAX: the envelope method (defuzzify_curved.cpp, a Newton solve
    // to a tolerance relative to the area) and the general path, whose Gauss–Kronrod tolerance
    // is relative to a bound on the activated terms (it was relative to 1 below degree 1: the
    // centroid moved by 2.5e-10 from degree 1 to 1e-10).
    Aggregation agg;
    agg.activation = TNorm::product;
    agg.low = -4.0;
    agg.high = 6.0;
    const model::Membership g = model::Gaussian{0.5, 0.8};
    const model::Membership c = model::Cosine{3.0, 2.5};
    const model::Membership b = model::Bell{3.0, 1.5, 2.0};
    const model::Membership t = model::Triangle{1.0, 2.0, 5.5};
    for (const model::Membership* second : {&c, &b}) {
        const auto scaled = [&](double s) {
            return std::vector<Activated>{{&g, 1.0, s}, {second, 1.0, 0.6 * s}, {&t, 1.0, 0.8 * s}};
        };
        for (const bool fast : {true, false}) {
            agg.fast_paths = fast;
            const double b1 = run(Defuzzifier::bisector, scaled(1.0), agg), c1 = run(Defuzzifier::centroid, scaled(1.0), agg);
            ASSERT_FALSE(std::isnan(b1));
            for (const double s : {1e-10, 1e-100, 1e-200, 1e-300}) {
                EXPECT_NEAR(run(Defuzzifier::bisector, scaled(s), agg), b1, 1e-12) << s << " fast " << fast;
                EXPECT_NEAR(run(Defuzzifier::centroid, scaled(s), agg), c1, 1e-12) << s << " fast " << fast;
            }
        }
    }
}

TEST(Defuzzify, MaximaOfAClippedSide) {
    // 1 at -1.785005 (a jump), falling to 0 at -1.773065, clipped at 0.05: the plateau is
    // [-1.785005, x*], x* = -1.773065 - 0.05·0.01194. The root x* is known to rounding only, and
    // the falling side, 83.75 steep, extrapolated to it rose above the clip by more than 1e-12
    // relative: the maximum started at x* (MOM -1.773662).
    Aggregation agg;
    agg.low = -2.94;
    agg.high = -1.11;
    const model::Membership edge = model::Trapezoid{-1.785005, -1.785005, -1.785005, -1.773065};
    const std::vector<Activated> terms{{&edge, 1.0, 0.05}};
    const double x_star = -1.773065 - 0.05 * (-1.773065 + 1.785005);
    EXPECT_NEAR(general(Defuzzifier::smallest_of_maximum, terms, agg), -1.785005, 1e-12);
    EXPECT_NEAR(general(Defuzzifier::largest_of_maximum, terms, agg), x_star, 1e-12);
    EXPECT_NEAR(general(Defuzzifier::mean_of_maximum, terms, agg), 0.5 * (-1.785005 + x_star), 1e-12);
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, terms, agg), 0.5 * (-1.785005 + x_star), 1e-12);

    // Random trapezoids, plateaus that begin or end with a jump or on a side, clipped by MIN
    // degrees from 0.3 down to 1e-9: the maximal set is [a + d(b − a), dd − d(dd − c)] within the
    // range, for the general path and the fast one alike.
    std::mt19937_64 random(977);
    const auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); };
    for (int trial = 0; trial < 3000; ++trial) {
        const double low = uniform(-10.0, 5.0), high = low + uniform(0.5, 20.0);
        agg.low = low;
        agg.high = high;
        std::vector<double> v(4);
        for (double& x : v) x = uniform(low, high);
        std::sort(v.begin(), v.end());
        switch (trial % 4) {
        case 0: v[1] = v[0]; break;               // starts with a jump
        case 1: v[2] = v[3]; break;               // ends with a jump
        case 2: v[1] = v[0]; v[2] = v[1]; break;  // a jump, then a falling side only
        default: break;
        }
        const double d = std::pow(10.0, -uniform(0.5, 9.0));
        const model::Membership shape = model::Trapezoid{v[0], v[1], v[2], v[3]};
        const std::vector<Activated> one{{&shape, 1.0, d}};
        const double lo = std::max(low, v[0] + d * (v[1] - v[0]));
        const double hi = std::min(high, v[3] - d * (v[3] - v[2]));
        const double tol = 1e-12 * std::max({std::abs(low), std::abs(high), high - low});
        for (const bool fast : {false, true}) {
            Aggregation a = agg;
            a.fast_paths = fast;
            EXPECT_NEAR(run(Defuzzifier::smallest_of_maximum, one, a), lo, tol) << "trial " << trial << " fast " << fast;
            EXPECT_NEAR(run(Defuzzifier::largest_of_maximum, one, a), hi, tol) << "trial " << trial << " fast " << fast;
            EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, one, a), 0.5 * (lo + hi), tol) << "trial " << trial << " fast " << fast;
        }
    }
}

TEST(Scratch, DefuzzifyStaysInsideScratchSize) {
    std::mt19937 rng(5);
    for (int k = 0; k < 30; ++k) {
        const Case c = k % 2 ? random_curved_case(rng) : random_linear_case(rng, false);
        std::vector<model::Term> terms;
        for (const auto& s : c.shapes) terms.push_back(model::Term{"t", s, 1.0, {}, {}, {}});
        const std::size_t from_terms = scratch_size(terms, c.terms.size());
        const std::size_t needed = scratch_size(c.terms);
        EXPECT_GE(from_terms, needed);
        for (Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum}) {
            for (std::uint32_t res : {0u, 50u}) {
                std::vector<double> buffer(needed + 64, 12345.0);
                Aggregation agg;
                agg.low = -2;
                agg.high = 14;
                agg.resolution = res;
                agg.accumulation = k % 3 ? SNorm::maximum : SNorm::algebraic_sum;
                const double r = defuzzify(d, c.terms, agg, std::span<double>(buffer.data(), needed));
                EXPECT_FALSE(std::isnan(r));
                for (std::size_t i = needed; i < buffer.size(); ++i) ASSERT_EQ(buffer[i], 12345.0);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------

TEST(Weighted, AverageSumAndMerging) {
    const std::vector<Weighted> items{{0.5, 10.0}, {0.25, 20.0}, {0.0, 1e9}, {0.25, 10.0}};
    EXPECT_DOUBLE_EQ(weighted(Defuzzifier::weighted_average, items), (5.0 + 5.0 + 2.5) / 1.0);
    EXPECT_DOUBLE_EQ(weighted(Defuzzifier::weighted_sum, items), 5.0 + 5.0 + 2.5);
    // jFuzzyLogic COGS: the two entries at 10 merge by MAX first
    WeightedOptions jfl;
    jfl.merge_equal_values = true;
    jfl.accumulation = SNorm::maximum;
    EXPECT_DOUBLE_EQ(weighted(Defuzzifier::weighted_average, items, jfl), (0.5 * 10 + 0.25 * 20) / 0.75);
    jfl.accumulation = SNorm::bounded_sum;
    EXPECT_DOUBLE_EQ(weighted(Defuzzifier::weighted_average, items, jfl), (0.75 * 10 + 0.25 * 20) / 1.0);
    EXPECT_TRUE(std::isnan(weighted(Defuzzifier::weighted_average, {})));
    EXPECT_TRUE(std::isnan(weighted(Defuzzifier::weighted_sum, std::vector<Weighted>{{0.0, 3.0}})));
    EXPECT_TRUE(std::isnan(weighted(Defuzzifier::weighted_average, std::vector<Weighted>{{0.5, 1.0}, {-0.5, 2.0}})));
    EXPECT_TRUE(std::isnan(weighted(Defuzzifier::centroid, items)));
}

TEST(Weighted, TsukamotoThroughTheInverse) {
    const model::Membership r = model::Ramp{0, 10};
    const std::vector<Weighted> items{{0.2, tsukamoto(r, 0.2, 0, 10)}, {0.6, tsukamoto(r, 0.6, 0, 10)}};
    EXPECT_DOUBLE_EQ(weighted(Defuzzifier::weighted_average, items), (0.2 * 2 + 0.6 * 6) / 0.8);
}

// ---------------------------------------------------------------------------------------------
// Rough timings for the report (printed, never asserted).

TEST(Timing, PrintsRoughNanoseconds) {
    const model::Membership cheap = model::Points{{0, 5, 10}, {0, 1, 0}};
    const model::Membership average = model::Points{{10, 15, 20}, {0, 1, 0}};
    const model::Membership generous = model::Points{{20, 25, 30}, {0, 1, 0}};
    const std::vector<Activated> tipper{{&cheap, 1, 0.25}, {&average, 1, 2.0 / 3.0}, {&generous, 1, 0.1}};
    std::vector<model::Membership> curved;
    curved.reserve(20);
    for (int i = 0; i < 20; ++i) {
        const double m = 0.5 + i;
        switch (i % 4) {
        case 0: curved.emplace_back(model::Gaussian{m, 0.6}); break;
        case 1: curved.emplace_back(model::Bell{m, 0.7, 2.0}); break;
        case 2: curved.emplace_back(model::Gaussian{m, 0.9}); break;
        default: curved.emplace_back(model::PiShape{m - 1.5, m - 0.3, m + 0.3, m + 1.5}); break;
        }
    }
    std::vector<Activated> twenty;
    for (int i = 0; i < 20; ++i) twenty.push_back({&curved[static_cast<std::size_t>(i)], 1.0, 0.2 + 0.04 * i});
    const auto time = [](const std::vector<Activated>& t, double hi, std::uint32_t res, Defuzzifier d, int reps) {
        Aggregation agg;
        agg.low = 0;
        agg.high = hi;
        agg.resolution = res;
        std::vector<double> scratch(scratch_size(t));
        double sink = 0;
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < reps; ++i) sink += defuzzify(d, t, agg, scratch);
        const auto stop = std::chrono::steady_clock::now();
        const double ns = std::chrono::duration<double, std::nano>(stop - start).count() / reps;
        return std::pair{ns, sink / reps};
    };
    const auto [t_exact, v1] = time(tipper, 30, 0, Defuzzifier::centroid, 20000);
    const auto [t_s100, v2] = time(tipper, 30, 100, Defuzzifier::centroid, 20000);
    const auto [c_exact, v3] = time(twenty, 20, 0, Defuzzifier::centroid, 500);
    const auto [c_s100, v4] = time(twenty, 20, 100, Defuzzifier::centroid, 5000);
    const auto [c_bis, v5] = time(twenty, 20, 0, Defuzzifier::bisector, 200);
    std::printf("[timing] tipper 3 terms: exact COG %.0f ns (%.10f), sampled 100 %.0f ns (%.10f)\n", t_exact, v1,
                t_s100, v2);
    std::printf("[timing] 20 curved terms: exact COG %.0f ns (%.10f), sampled 100 %.0f ns (%.10f), exact COA %.0f ns (%.10f)\n",
                c_exact, v3, c_s100, v4, c_bis, v5);
    SUCCEED();
}

} // namespace
} // namespace fuzzy::eval
