// SPDX-License-Identifier: MIT
// The piecewise-linear exact defuzzifier against the general breakpoint sweep (forced with
// Aggregation::fast_paths = false) on random configurations, and its vertex lists against the
// membership formulas.
#include "eval/defuzzify.hpp"
#include "eval/defuzzify_pl.hpp"

#include "eval/membership.hpp"
#include "eval/norms.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace fuzzy::eval {
namespace {

using model::Defuzzifier;
using model::SNorm;
using model::TNorm;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

double run(Defuzzifier d, const std::vector<Activated>& terms, Aggregation agg, bool fast) {
    agg.fast_paths = fast;
    std::vector<double> scratch(scratch_size(terms));
    return defuzzify(d, terms, agg, scratch);
}

/// The aggregate as the general path defines it, for checking bisectors that land in a gap.
double aggregate(const std::vector<Activated>& terms, const Aggregation& agg, double x) {
    double g = 0.0;
    for (const Activated& t : terms)
        if (t.degree > 0.0) g = s_norm(agg.accumulation, g, t_norm(agg.activation, t.degree, t.height * membership(*t.shape, x)));
    return g;
}

/// Random coordinates, often on a coarse grid so that vertices coincide (across terms, with
/// each other and with the range ends).
class Shapes {
public:
    Shapes(std::uint64_t seed, double low, double high) : random_(seed), low_(low), high_(high) {}

    double coordinate() {
        const double span = high_ - low_;
        if (coin(0.4)) return low_ + span * std::round(uniform(-0.1, 1.1) * 8.0) / 8.0;
        return uniform(low_ - 0.1 * span, high_ + 0.1 * span);
    }

    std::vector<double> sorted(std::size_t n) {
        std::vector<double> v(n);
        for (auto& x : v) x = coordinate();
        std::sort(v.begin(), v.end());
        return v;
    }

    model::Membership shape() {
        switch (std::uniform_int_distribution<int>(0, 9)(random_)) {
        case 0: case 1: case 2: {
            auto v = sorted(3);
            if (coin(0.1)) v[1] = v[0];             // vertical left edge
            if (coin(0.1)) v[2] = v[1];             // vertical right edge
            if (coin(0.05)) v[0] = v[1] = v[2];     // zero width
            return model::Triangle{v[0], v[1], v[2]};
        }
        case 3: case 4: {
            auto v = sorted(4);
            if (coin(0.1)) v[1] = v[2];
            return model::Trapezoid{v[0], v[1], v[2], v[3]};
        }
        case 5: {
            auto v = sorted(2);
            return model::Rectangle{v[0], v[1]};
        }
        case 6: {
            auto v = sorted(2);
            return coin(0.5) ? model::Ramp{v[0], v[1]} : model::Ramp{v[1], v[0]};
        }
        case 7: case 8: {
            const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 6)(random_);
            model::Points p;
            p.x = sorted(n);
            for (std::size_t i = 0; i < n; ++i) p.y.push_back(coin(0.3) ? 0.0 : (coin(0.3) ? 1.0 : uniform(0.0, 1.0)));
            if (n > 2 && coin(0.2)) p.x[1] = p.x[2]; // a jump
            return p;
        }
        default: {
            if (coin(0.5)) return model::Binary{coordinate(), coin(0.5) ? inf : -inf};
            return model::Triangle{-inf, coordinate(), inf};
        }
        }
    }

    double degree() {
        if (coin(0.15)) return 0.0;
        if (coin(0.15)) return 1.0;
        return uniform(0.0, 1.0);
    }

    double height() { return coin(0.8) ? 1.0 : uniform(0.0, 1.5); }
    bool coin(double p) { return std::bernoulli_distribution(p)(random_); }
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(random_); }
    std::mt19937_64& random() { return random_; }

private:
    std::mt19937_64 random_;
    double low_, high_;
};

TEST(PiecewiseLinearDefuzzifier, VerticesReproduceTheMembership) {
    const double low = -3.0, high = 5.0;
    Shapes gen(7, low, high);
    for (int trial = 0; trial < 2000; ++trial) {
        const model::Membership m = gen.shape();
        const double h = gen.height();
        std::vector<pl::Vertex> v(pl::vertex_capacity(m));
        ASSERT_FALSE(v.empty());
        const auto count = pl::build(m, h, low, high, v.data());
        ASSERT_TRUE(count.has_value()) << trial;
        v.resize(*count);
        for (std::size_t i = 0; i + 1 < v.size(); ++i) ASSERT_LE(v[i].x, v[i + 1].x);
        for (int s = 0; s < 50; ++s) {
            const double x = gen.uniform(low, high);
            // Away from the vertices, where the one-sided limits are the value.
            bool near = false;
            for (const auto& p : v) near = near || std::abs(p.x - x) < 1e-9;
            if (near) continue;
            double y = 0.0;
            for (std::size_t i = 0; i + 1 < v.size(); ++i)
                if (v[i].x < x && x < v[i + 1].x)
                    y = v[i].y + (v[i + 1].y - v[i].y) * (x - v[i].x) / (v[i + 1].x - v[i].x);
            EXPECT_NEAR(y, h * membership(m, x), 1e-12) << trial << " x=" << x;
        }
    }
}

TEST(PiecewiseLinearDefuzzifier, RejectsWhatItCannotRepresent) {
    std::vector<pl::Vertex> v(16);
    EXPECT_FALSE(pl::build(model::Gaussian{0.0, 1.0}, 1.0, 0.0, 1.0, v.data()));
    EXPECT_FALSE(pl::build(model::Triangle{0.0, nan, 1.0}, 1.0, 0.0, 1.0, v.data()));
    EXPECT_FALSE(pl::build(model::Triangle{0.5, 0.2, 1.0}, 1.0, 0.0, 1.0, v.data())); // out of order
    EXPECT_FALSE(pl::build(model::Triangle{0.0, 0.5, 1.0}, -1.0, 0.0, 1.0, v.data())); // negative height
    EXPECT_FALSE(pl::build(model::Points{{0.0, 1.0}, {0.0, -0.5}}, 1.0, 0.0, 1.0, v.data()));
    EXPECT_FALSE(pl::build(model::Points{{1.0, 0.0}, {0.0, 1.0}}, 1.0, 0.0, 1.0, v.data()));
    EXPECT_EQ(pl::build(model::Triangle{2.0, 3.0, 4.0}, 1.0, 0.0, 1.0, v.data()), std::optional<std::size_t>(0));
    EXPECT_EQ(pl::build(model::Ramp{0.5, 0.5}, 1.0, 0.0, 1.0, v.data()), std::optional<std::size_t>(0));
}

struct Tally {
    int compared = 0, fast = 0, both_nan = 0;
};

void compare_random(Defuzzifier defuzzifier, TNorm activation, std::uint64_t seed, Tally& tally) {
    const double low = -2.0, high = 6.0;
    Shapes gen(seed, low, high);
    std::vector<model::Membership> shapes;
    for (int trial = 0; trial < 3000; ++trial) {
        const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 7)(gen.random());
        shapes.clear();
        for (std::size_t i = 0; i < n; ++i) shapes.push_back(gen.shape());
        std::vector<Activated> terms;
        for (std::size_t i = 0; i < n; ++i) {
            terms.push_back({&shapes[i], gen.height(), gen.degree()});
            if (gen.coin(0.1)) terms.push_back({&shapes[i], terms.back().height, gen.degree()}); // same term twice
        }
        if (gen.coin(0.05))
            for (auto& t : terms) t.degree = 0.0;
        Aggregation agg;
        agg.activation = activation;
        agg.accumulation = SNorm::maximum;
        agg.low = low;
        agg.high = high;
        const auto fast_value = pl::try_defuzzify(defuzzifier, terms, agg, nullptr);
        ASSERT_TRUE(fast_value.has_value()) << "trial " << trial;
        ++tally.fast;
        const double fast = run(defuzzifier, terms, agg, true);
        const double general = run(defuzzifier, terms, agg, false);
        ASSERT_EQ(std::isnan(fast), std::isnan(*fast_value));
        if (!std::isnan(fast)) {
            ASSERT_EQ(fast, *fast_value);
        }
        ++tally.compared;
        if (std::isnan(general) || std::isnan(fast)) {
            EXPECT_EQ(std::isnan(general), std::isnan(fast)) << "trial " << trial << " fast " << fast << " general " << general;
            tally.both_nan += std::isnan(general) && std::isnan(fast);
            continue;
        }
        const double tol = 1e-12 * std::max(std::abs(low), std::abs(high));
        if (std::abs(fast - general) <= tol) continue;
        if (defuzzifier == Defuzzifier::bisector) {
            // Any x in a gap where μ = 0 splits the area in half: both answers are right if μ
            // vanishes between them.
            bool gap = true;
            const double a = std::min(fast, general), b = std::max(fast, general);
            for (int s = 1; s < 64 && gap; ++s) gap = aggregate(terms, agg, a + (b - a) * s / 64.0) == 0.0;
            if (gap) continue;
        }
        ADD_FAILURE() << "trial " << trial << ": fast " << fast << " general " << general << " diff " << fast - general;
    }
}

TEST(PiecewiseLinearDefuzzifier, CentroidMinMatchesTheGeneralPath) {
    Tally t;
    compare_random(Defuzzifier::centroid, TNorm::minimum, 1, t);
    EXPECT_GT(t.compared - t.both_nan, 2000);
}

TEST(PiecewiseLinearDefuzzifier, CentroidProductMatchesTheGeneralPath) {
    Tally t;
    compare_random(Defuzzifier::centroid, TNorm::product, 2, t);
    EXPECT_GT(t.compared - t.both_nan, 2000);
}

TEST(PiecewiseLinearDefuzzifier, BisectorMinMatchesTheGeneralPath) {
    Tally t;
    compare_random(Defuzzifier::bisector, TNorm::minimum, 3, t);
    EXPECT_GT(t.compared - t.both_nan, 2000);
}

TEST(PiecewiseLinearDefuzzifier, BisectorProductMatchesTheGeneralPath) {
    Tally t;
    compare_random(Defuzzifier::bisector, TNorm::product, 4, t);
    EXPECT_GT(t.compared - t.both_nan, 2000);
}

TEST(PiecewiseLinearDefuzzifier, MaximaMinMatchTheGeneralPath) {
    std::uint64_t seed = 11;
    for (const auto d : {Defuzzifier::mean_of_maximum, Defuzzifier::smallest_of_maximum, Defuzzifier::largest_of_maximum}) {
        Tally t;
        compare_random(d, TNorm::minimum, seed++, t);
        EXPECT_GT(t.compared - t.both_nan, 2000);
    }
}

TEST(PiecewiseLinearDefuzzifier, MaximaProductMatchTheGeneralPath) {
    std::uint64_t seed = 21;
    for (const auto d : {Defuzzifier::mean_of_maximum, Defuzzifier::smallest_of_maximum, Defuzzifier::largest_of_maximum}) {
        Tally t;
        compare_random(d, TNorm::product, seed++, t);
        EXPECT_GT(t.compared - t.both_nan, 2000);
    }
}

/// Random fuzzy partitions, the case the closed forms of eval::pl are for: breakpoints
/// z₀ ≤ z₁ ≤ …, term i a trapezoid on z₂ᵢ … z₂ᵢ₊₃ (a triangle when its two middle points
/// coincide), so that neighbours share vertices and each overlap is one falling and one rising
/// side. Shoulders, terms cut by the range, vertical edges, gaps and touching supports; with some
/// probability a term is displaced (overlaps that are not aligned, three overlapping supports),
/// replaced by Points, or listed twice. Degrees include 1, equal neighbours and tiny values.
struct Partition {
    std::vector<model::Membership> shapes;
    std::vector<Activated> terms;
};

Partition random_partition(Shapes& gen, double low, double high) {
    Partition p;
    const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 7)(gen.random());
    std::vector<double> z(2 * n + 2);
    const double span = high - low;
    for (auto& x : z) {
        x = gen.coin(0.5) ? low + span * std::round(gen.uniform(-0.15, 1.15) * 12.0) / 12.0
                          : gen.uniform(low - 0.15 * span, high + 0.15 * span);
    }
    std::sort(z.begin(), z.end());
    for (std::size_t i = 0; i < n; ++i) {
        double a = z[2 * i], b = z[2 * i + 1], c = z[2 * i + 2], d = z[2 * i + 3];
        if (gen.coin(0.5)) b = c = gen.coin(0.5) ? b : c;             // a triangle
        if (gen.coin(0.08)) a = b;                                    // vertical edges
        if (gen.coin(0.08)) d = c;
        if (i == 0 && gen.coin(0.3)) a = b = std::min(b, low - 1.0);  // a shoulder
        if (i + 1 == n && gen.coin(0.3)) c = d = std::max(c, high + 1.0);
        if (gen.coin(0.1)) {
            // Displaced: the overlaps with its neighbours are no longer aligned.
            const double shift = gen.uniform(-0.3, 0.3) * (d - a + 0.5);
            a += shift, b += shift, c += shift, d += shift;
        }
        if (gen.coin(0.05)) {
            // Gap or touch: shrink the support to its core's side.
            a = b;
        }
        if (gen.coin(0.1)) {
            model::Points pts;
            pts.x = {a, b, c, d};
            pts.y = {0.0, 1.0, 1.0, 0.0};
            if (gen.coin(0.5)) {
                pts.x.insert(pts.x.begin() + 2, 0.5 * (b + c));
                pts.y.insert(pts.y.begin() + 2, gen.uniform(0.2, 1.0));
            }
            p.shapes.push_back(pts);
        } else if (gen.coin(0.05) && a < d) {
            p.shapes.push_back(model::Rectangle{b, c});
        } else {
            p.shapes.push_back(model::Trapezoid{a, b, c, d});
        }
    }
    p.shapes.reserve(p.shapes.size());
    auto degree = [&](double previous) {
        const double r = gen.uniform(0.0, 1.0);
        if (r < 0.1) return 1.0;
        if (r < 0.2) return previous > 0.0 ? previous : 0.5;
        if (r < 0.25) return 1e-300;
        if (r < 0.3) return 1e-12;
        if (r < 0.35) return std::pow(10.0, -gen.uniform(2.0, 6.0)); // clips a side near its foot
        if (r < 0.45) return 0.0;
        return gen.uniform(0.0, 1.0);
    };
    double previous = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double h = gen.coin(0.85) ? 1.0 : gen.uniform(0.1, 1.5);
        previous = degree(previous);
        p.terms.push_back({&p.shapes[i], h, previous});
        if (gen.coin(0.05)) p.terms.push_back({&p.shapes[i], h, degree(previous)}); // the same term twice
    }
    std::shuffle(p.terms.begin(), p.terms.end(), gen.random());
    return p;
}

/// A coordinate in full precision, so that a failing case can be replayed.
std::string exact(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

std::string describe(const std::vector<Activated>& terms) {
    std::string out;
    for (const Activated& t : terms) {
        out += "\n  h=" + exact(t.height) + " d=" + exact(t.degree) + ":";
        std::visit([&](const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<M, model::Trapezoid>)
                out += " trapezoid " + exact(m.a) + " " + exact(m.b) + " " + exact(m.c) + " " + exact(m.d);
            else if constexpr (std::is_same_v<M, model::Rectangle>)
                out += " rectangle " + exact(m.start) + " " + exact(m.end);
            else if constexpr (std::is_same_v<M, model::Points>)
                for (std::size_t i = 0; i < m.x.size(); ++i) out += " (" + exact(m.x[i]) + ", " + exact(m.y[i]) + ")";
            else
                out += " other";
        }, *t.shape);
    }
    return out;
}

void compare_partitions(Defuzzifier defuzzifier, TNorm activation, std::uint64_t seed, Tally& tally) {
    Shapes gen(seed, 0.0, 1.0);
    for (int trial = 0; trial < 3000; ++trial) {
        const double low = gen.uniform(-10.0, 5.0), high = low + gen.uniform(0.5, 20.0);
        // Degrees of 1e-12 and 1e-300 for every defuzzifier: the general path solves the bisector
        // in units of the piece's end value, and takes the end values of a piece at a clip to
        // the rounding of the clip's position.
        const Partition p = random_partition(gen, low, high);
        Aggregation agg;
        agg.activation = activation;
        agg.accumulation = SNorm::maximum;
        agg.low = low;
        agg.high = high;
        DefuzzifyReport report;
        const auto fast = pl::try_defuzzify(defuzzifier, p.terms, agg, &report);
        ASSERT_TRUE(fast.has_value()) << "trial " << trial;
        const bool maxima = defuzzifier != Defuzzifier::centroid && defuzzifier != Defuzzifier::bisector;
        const double general = run(defuzzifier, p.terms, agg, false);
        ++tally.compared;
        if (std::isnan(general) || std::isnan(*fast)) {
            EXPECT_EQ(std::isnan(general), std::isnan(*fast)) << "trial " << trial << " fast " << *fast << " general " << general;
            tally.both_nan += std::isnan(general) && std::isnan(*fast);
            continue;
        }
        const double tol = 1e-12 * std::max({std::abs(low), std::abs(high), high - low});
        if (defuzzifier == Defuzzifier::centroid || defuzzifier == Defuzzifier::bisector) {
            // The area the report gives is the general path's, to rounding.
            DefuzzifyReport general_report;
            agg.fast_paths = false;
            std::vector<double> scratch(scratch_size(p.terms));
            (void)defuzzify(defuzzifier, p.terms, agg, scratch, &general_report);
            EXPECT_NEAR(report.area, general_report.area, 1e-12 * std::max(1.0, general_report.area) * (high - low))
                << "trial " << trial;
        }
        if (std::abs(*fast - general) <= tol) continue;
        if (maxima) {
            const double at_fast = aggregate(p.terms, agg, *fast), at_general = aggregate(p.terms, agg, general);
            // A maximum on a vertical sliver one rounding wide (a vertex a hair inside the
            // range's end), which the general path's inner points step over.
            if (at_fast > at_general * (1.0 + 1e-9)) continue;
        }
        if (defuzzifier == Defuzzifier::bisector) {
            bool gap = true;
            const double a = std::min(*fast, general), b = std::max(*fast, general);
            for (int s = 1; s < 64 && gap; ++s) gap = aggregate(p.terms, agg, a + (b - a) * s / 64.0) == 0.0;
            if (gap) continue;
        }
        ADD_FAILURE() << "defuzzifier " << static_cast<int>(defuzzifier) << " act " << static_cast<int>(activation) << " trial " << trial << " [" << low << ", " << high << "]: fast " << *fast << " general " << general
                      << " diff " << *fast - general << describe(p.terms);
    }
}

TEST(PiecewiseLinearDefuzzifier, PartitionsMatchTheGeneralPath) {
    std::uint64_t seed = 101;
    for (const auto d : {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum,
                         Defuzzifier::smallest_of_maximum, Defuzzifier::largest_of_maximum}) {
        for (const auto act : {TNorm::minimum, TNorm::product}) {
            Tally t;
            compare_partitions(d, act, seed++, t);
            EXPECT_GT(t.compared - t.both_nan, 2000) << static_cast<int>(d) << " " << static_cast<int>(act);
        }
    }
}

/// A random partition's terms over [low, high] as compile() keeps them: vertex lists (those 0 on
/// the range left out; with only_active, also those of degree 0) and their Forms, each Input with
/// its Form and the term's degree.
struct Compiled {
    double low = 0.0, high = 1.0;
    Partition partition;
    std::vector<std::vector<pl::Vertex>> vertices; // each list's buffer stays put when this grows
    std::vector<pl::Form> forms;                   // reserved: the Inputs point into it
    std::vector<pl::Input> inputs;
};

void compile_terms(const Partition& p, double low, double high, bool only_active, Compiled& c) {
    c.forms.reserve(p.terms.size());
    for (const Activated& t : p.terms) {
        if (only_active && !(t.degree > 0.0)) continue;
        std::vector<pl::Vertex> v(pl::vertex_capacity(*t.shape));
        const auto count = pl::build(*t.shape, t.height, low, high, v.data());
        ASSERT_TRUE(count.has_value());
        if (*count == 0) continue;
        v.resize(*count);
        c.vertices.push_back(std::move(v));
        const auto& kept = c.vertices.back();
        const auto n = static_cast<std::uint32_t>(kept.size());
        c.forms.push_back(pl::form_of(kept.data(), n));
        c.inputs.push_back({kept.data(), n, 0, t.degree, &c.forms.back()});
    }
}

/// compile_terms() of a random partition over a random range.
void random_compiled(Shapes& gen, bool only_active, Compiled& c) {
    c.low = gen.uniform(-10.0, 5.0);
    c.high = c.low + gen.uniform(0.5, 20.0);
    c.partition = random_partition(gen, c.low, c.high);
    compile_terms(c.partition, c.low, c.high, only_active, c);
}

TEST(PiecewiseLinearDefuzzifier, FormsGiveTheSameNumbers) {
    // Input::form (form_of() of the vertices, kept at compile time) against recognising the
    // shape on each call, on random partitions.
    Shapes gen(77, 0.0, 1.0);
    int with_tent = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        Compiled c;
        random_compiled(gen, true, c);
        const double low = c.low, high = c.high;
        const std::vector<pl::Input>& formed = c.inputs;
        std::vector<pl::Input> plain = formed;
        for (auto& t : plain) t.form = nullptr;
        for (const auto& f : c.forms) with_tent += f.tent.h > 0.0;
        if (plain.empty()) continue;
        for (const auto d : {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum,
                             Defuzzifier::smallest_of_maximum, Defuzzifier::largest_of_maximum}) {
            for (const auto act : {TNorm::minimum, TNorm::product}) {
                auto a = plain, b = formed;
                const double x = pl::defuzzify(d, a, act), y = pl::defuzzify(d, b, act);
                ASSERT_EQ(std::isnan(x), std::isnan(y)) << "trial " << trial;
                if (d != Defuzzifier::centroid && d != Defuzzifier::bisector) {
                    // The maxima read the Tent's height and plateau from the Form: the same numbers.
                    EXPECT_TRUE(std::isnan(x) || std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y))
                        << "trial " << trial << ": " << x << " vs " << y;
                } else if (!std::isnan(x)) {
                    EXPECT_NEAR(x, y, 1e-12 * std::max({std::abs(low), std::abs(high), high - low})) << "trial " << trial;
                }
            }
        }
    }
    EXPECT_GT(with_tent, 3000);
    // Not a trapezoid: no Tent.
    const std::vector<pl::Vertex> wave{{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.5}, {3.0, 1.0}, {4.0, 0.0}};
    EXPECT_EQ(pl::form_of(wave.data(), 5).tent.h, 0.0);
    const std::vector<pl::Vertex> triangle{{0.0, 0.0}, {1.0, 2.0}, {4.0, 0.0}};
    const pl::Form f = pl::form_of(triangle.data(), 3);
    EXPECT_EQ(f.tent.h, 2.0);
    EXPECT_DOUBLE_EQ(0.5 * (f.area1 + f.area2), 4.0);                          // ∫ = 2·4/2
    EXPECT_DOUBLE_EQ((f.moment1 + f.moment2 + f.moment3) / 6.0, 4.0 * 5.0 / 3.0); // centroid (0+1+4)/3
}

TEST(PiecewiseLinearDefuzzifier, PartitionGivesTheCentroidBitForBit) {
    // pl::Partition over the terms partition_of() accepts (every term of a random partition, as
    // compile() lists them), fed the active ones in order, against pl::defuzzify on their list
    // with forms: the same bits, for every subset the degrees pick.
    Shapes gen(79, 0.0, 1.0);
    int accepted = 0, overlapping = 0, compared = 0;
    for (int trial = 0; trial < 12000; ++trial) {
        Compiled c;
        random_compiled(gen, false, c);
        const std::vector<pl::Input>& all = c.inputs;
        std::vector<double> degrees;
        for (const auto& t : all) degrees.push_back(t.degree);
        std::vector<std::uint8_t> overlaps(all.size());
        if (all.empty() || !pl::partition_of(all, overlaps)) continue;
        ++accepted;
        for (const auto act : {TNorm::minimum, TNorm::product}) {
            pl::Partition partition;
            std::vector<pl::Input> active;
            std::size_t previous = all.size();
            for (std::size_t k = 0; k < all.size(); ++k) {
                if (!(degrees[k] > 0.0)) continue;
                if (overlaps[k] != 0 && previous == k - 1) {
                    partition.add_overlap(*all[k - 1].form, degrees[k - 1], *all[k].form, degrees[k], act);
                    ++overlapping;
                }
                partition.add(*all[k].form, degrees[k], act);
                active.push_back(all[k]);
                active.back().degree = degrees[k];
                previous = k;
            }
            if (active.empty()) continue;
            const double expected = pl::defuzzify(Defuzzifier::centroid, active, act);
            const double got = partition.centroid();
            ++compared;
            EXPECT_TRUE((std::isnan(expected) && std::isnan(got)) ||
                        std::bit_cast<std::uint64_t>(expected) == std::bit_cast<std::uint64_t>(got))
                << "trial " << trial << ": " << got << " vs " << expected;
        }
    }
    EXPECT_GT(accepted, 1000);
    EXPECT_GT(overlapping, 500);
    EXPECT_GT(compared, 2000);

    // What partition_of() turns down: out of order, an overlap beyond the neighbour (a term
    // inside another), a term that is not a Tent.
    const std::vector<pl::Vertex> t1{{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}}, t2{{1.0, 0.0}, {2.0, 1.0}, {3.0, 0.0}},
        t3{{2.0, 0.0}, {3.0, 1.0}, {4.0, 0.0}}, wide{{0.0, 0.0}, {2.0, 1.0}, {5.0, 0.0}},
        wave{{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.5}, {3.0, 1.0}, {4.0, 0.0}};
    const pl::Form f1 = pl::form_of(t1.data(), 3), f2 = pl::form_of(t2.data(), 3), f3 = pl::form_of(t3.data(), 3),
                   fw = pl::form_of(wide.data(), 3), fv = pl::form_of(wave.data(), 5);
    const pl::Input i1{t1.data(), 3, 0, 1.0, &f1}, i2{t2.data(), 3, 0, 1.0, &f2}, i3{t3.data(), 3, 0, 1.0, &f3},
        iw{wide.data(), 3, 0, 1.0, &fw}, iv{wave.data(), 5, 0, 1.0, &fv};
    std::vector<std::uint8_t> flags(3);
    EXPECT_TRUE(pl::partition_of(std::vector<pl::Input>{i1, i2, i3}, flags));
    EXPECT_EQ(flags, (std::vector<std::uint8_t>{0, 1, 1}));
    EXPECT_FALSE(pl::partition_of(std::vector<pl::Input>{i2, i1, i3}, flags));
    EXPECT_FALSE(pl::partition_of(std::vector<pl::Input>{iw, i2, i3}, flags));
    flags.resize(1);
    EXPECT_FALSE(pl::partition_of(std::vector<pl::Input>{iv}, flags));
}

TEST(PiecewiseLinearDefuzzifier, TinyDegrees) {
    // min(d, μ) with d = 1e-300 is d wherever μ ≥ d: on a trapezoid 0-2-3-4 seen on [1, 10],
    // the flat strip [1, 4), to within 1e-300 of its ends.
    Aggregation agg;
    agg.low = 1.0;
    agg.high = 10.0;
    const model::Membership trapezoid = model::Trapezoid{0.0, 2.0, 3.0, 4.0};
    const std::vector<Activated> terms{{&trapezoid, 1.0, 1e-300}};
    EXPECT_NEAR(run(Defuzzifier::centroid, terms, agg, true), 2.5, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::bisector, terms, agg, true), 2.5, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::smallest_of_maximum, terms, agg, true), 1.0, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::largest_of_maximum, terms, agg, true), 4.0, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, terms, agg, true), 2.5, 1e-12);
    // Under PROD the shape is kept: the bisector of the trapezoid on [1, 4] (area 2.25) is 2.375.
    agg.activation = TNorm::product;
    EXPECT_NEAR(run(Defuzzifier::bisector, terms, agg, true), 2.375, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::centroid, terms, agg, true), run(Defuzzifier::centroid, {{&trapezoid, 1.0, 1.0}}, agg, true), 1e-12);
    // A plateau that begins with a jump: clipped at 0.05, 0-0-0-1 is 0.05 on [0, 0.95].
    agg.activation = TNorm::minimum;
    agg.low = -1.0;
    const model::Membership edge = model::Trapezoid{0.0, 0.0, 0.0, 1.0};
    EXPECT_NEAR(run(Defuzzifier::mean_of_maximum, {{&edge, 1.0, 0.05}}, agg, true), 0.475, 1e-12);
    EXPECT_NEAR(run(Defuzzifier::largest_of_maximum, {{&edge, 1.0, 0.05}}, agg, true), 0.95, 1e-12);
}

TEST(PiecewiseLinearDefuzzifier, MaximaOfTheTermsThatReachIt) {
    Aggregation agg;
    agg.low = 0.0;
    agg.high = 10.0;
    // A vertical spike to 1 at x = 1 has measure zero: the maximum is 0.7, on the trapezoid.
    model::Points spike;
    spike.x = {0.0, 1.0, 1.0, 1.0, 2.0};
    spike.y = {0.0, 0.5, 1.0, 0.5, 0.0};
    const model::Membership spiked = spike;
    const model::Membership plateau = model::Trapezoid{4.0, 5.0, 6.0, 7.0};
    const model::Membership low = model::Triangle{6.0, 8.0, 9.0};
    const model::Membership twin = model::Trapezoid{8.0, 8.5, 9.5, 10.0};
    for (const TNorm act : {TNorm::minimum, TNorm::product}) {
        agg.activation = act;
        const std::vector<std::vector<Activated>> cases{
            // One term holds the maximum, the others are below it.
            {{&spiked, 1.0, 1.0}, {&plateau, 1.0, 0.7}, {&low, 1.0, 0.3}},
            // Two terms at the same level: the first plateau, the smallest and the largest x.
            {{&plateau, 1.0, 0.7}, {&twin, 1.0, 0.7}, {&low, 1.0, 0.2}},
            // The maximum on the lower term's apex (PROD: 0.9 · 1 against 0.7 · 1).
            {{&plateau, 1.0, 0.7}, {&low, 1.0, 0.9}},
            // Degree above the height: the whole plateau.
            {{&plateau, 0.6, 0.9}, {&low, 1.0, 0.1}},
        };
        for (std::size_t c = 0; c < cases.size(); ++c) {
            for (const auto d : {Defuzzifier::mean_of_maximum, Defuzzifier::smallest_of_maximum, Defuzzifier::largest_of_maximum}) {
                const double fast = run(d, cases[c], agg, true), general = run(d, cases[c], agg, false);
                EXPECT_NEAR(fast, general, 1e-12 * 10.0) << "case " << c << " defuzzifier " << static_cast<int>(d);
            }
        }
    }
    agg.activation = TNorm::minimum;
    const std::vector<Activated> one{{&spiked, 1.0, 1.0}, {&plateau, 1.0, 0.7}, {&low, 1.0, 0.3}};
    EXPECT_DOUBLE_EQ(run(Defuzzifier::smallest_of_maximum, one, agg, true), 4.7);
    EXPECT_DOUBLE_EQ(run(Defuzzifier::largest_of_maximum, one, agg, true), 6.3);
    EXPECT_DOUBLE_EQ(run(Defuzzifier::mean_of_maximum, one, agg, true), 5.5);
}

TEST(PiecewiseLinearDefuzzifier, DegenerateCases) {
    Aggregation agg;
    agg.low = 0.0;
    agg.high = 10.0;
    const model::Membership spike = model::Triangle{5.0, 5.0, 5.0};
    const model::Membership left = model::Triangle{0.0, 0.0, 4.0};    // apex on the range's end
    const model::Membership right = model::Trapezoid{6.0, 10.0, 10.0, 12.0};
    const model::Membership twin = model::Triangle{0.0, 0.0, 4.0};
    // Zero width only: no area, NaN as before.
    EXPECT_TRUE(std::isnan(run(Defuzzifier::centroid, {{&spike, 1.0, 1.0}}, agg, true)));
    // Every degree 0: NaN.
    EXPECT_TRUE(std::isnan(run(Defuzzifier::centroid, {{&left, 1.0, 0.0}, {&right, 1.0, 0.0}}, agg, true)));
    EXPECT_TRUE(std::isnan(run(Defuzzifier::centroid, {}, agg, true)));
    // Terms touching the range ends, equal vertices, the same term twice.
    for (const TNorm act : {TNorm::minimum, TNorm::product}) {
        agg.activation = act;
        const std::vector<Activated> terms{{&left, 1.0, 0.7}, {&right, 1.0, 0.4}, {&twin, 1.0, 0.3}, {&spike, 1.0, 1.0}};
        for (const Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector}) {
            const double fast = run(d, terms, agg, true), general = run(d, terms, agg, false);
            EXPECT_NEAR(fast, general, 1e-12 * 10.0);
        }
    }
    // A closed form: one triangle 0-0-4 clipped at 1 (no clip) has its centroid at 4/3.
    agg.activation = TNorm::minimum;
    EXPECT_NEAR(run(Defuzzifier::centroid, {{&left, 1.0, 1.0}}, agg, true), 4.0 / 3.0, 1e-15);
    // Not handled: the fast path declines and the general path answers.
    agg.accumulation = SNorm::algebraic_sum;
    EXPECT_FALSE(pl::try_defuzzify(Defuzzifier::centroid, std::vector<Activated>{{&left, 1.0, 1.0}}, agg, nullptr));
    agg.accumulation = SNorm::maximum;
    agg.resolution = 100;
    EXPECT_FALSE(pl::try_defuzzify(Defuzzifier::centroid, std::vector<Activated>{{&left, 1.0, 1.0}}, agg, nullptr));
    agg.resolution = 0;
    EXPECT_FALSE(pl::try_defuzzify(Defuzzifier::weighted_average, std::vector<Activated>{{&left, 1.0, 1.0}}, agg, nullptr));
    // Mean of maximum of a trapezoid 1-2-3-4 clipped at 0.5: the middle of [1.5, 3.5].
    const model::Membership trapezoid = model::Trapezoid{1.0, 2.0, 3.0, 4.0};
    agg.low = 0.0;
    agg.high = 5.0;
    EXPECT_DOUBLE_EQ(*pl::try_defuzzify(Defuzzifier::mean_of_maximum, std::vector<Activated>{{&trapezoid, 1.0, 0.5}}, agg, nullptr), 2.5);
    EXPECT_DOUBLE_EQ(*pl::try_defuzzify(Defuzzifier::smallest_of_maximum, std::vector<Activated>{{&trapezoid, 1.0, 0.5}}, agg, nullptr), 1.5);
    EXPECT_DOUBLE_EQ(*pl::try_defuzzify(Defuzzifier::largest_of_maximum, std::vector<Activated>{{&trapezoid, 1.0, 0.5}}, agg, nullptr), 3.5);
}

} // namespace
} // namespace fuzzy::eval
