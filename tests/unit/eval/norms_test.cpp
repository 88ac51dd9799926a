// SPDX-License-Identifier: MIT
#include "eval/norms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fuzzy::eval {
namespace {

using model::Hedge;
using model::SNorm;
using model::TNorm;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct TRow { TNorm n; double a, b, expected; };
struct SRow { SNorm n; double a, b, expected; };
struct HRow { Hedge h; double mu, expected; };

void expect_value(double got, double expected) {
    if (std::isnan(expected)) EXPECT_TRUE(std::isnan(got)) << got;
    else EXPECT_NEAR(got, expected, 1e-15);
}

TEST(Norms, TNormTable) {
    const std::vector<TRow> rows{
        {TNorm::minimum, 0.3, 0.7, 0.3},
        {TNorm::minimum, 0.0, 1.0, 0.0},
        {TNorm::minimum, nan, 0.5, nan},
        {TNorm::minimum, 0.5, nan, nan},
        {TNorm::bounded_difference, nan, 0.5, nan},
        {TNorm::drastic_product, nan, 1.0, nan},
        {TNorm::nilpotent_minimum, 0.5, nan, nan},
        {TNorm::product, 0.3, 0.7, 0.21},
        {TNorm::product, nan, 0.7, nan},
        {TNorm::bounded_difference, 0.3, 0.7, 0.0},
        {TNorm::bounded_difference, 0.6, 0.7, 0.3},
        {TNorm::drastic_product, 1.0, 0.4, 0.4},
        {TNorm::drastic_product, 0.4, 1.0, 0.4},
        {TNorm::drastic_product, 0.9, 0.9, 0.0},
        {TNorm::einstein_product, 0.5, 0.5, 0.25 / (2.0 - 0.75)},
        {TNorm::einstein_product, 1.0, 0.3, 0.3},
        {TNorm::hamacher_product, 0.5, 0.5, 0.25 / 0.75},
        {TNorm::hamacher_product, 0.0, 0.0, 0.0},
        {TNorm::hamacher_product, 1.0, 0.3, 0.3},
        {TNorm::nilpotent_minimum, 0.6, 0.7, 0.6},
        {TNorm::nilpotent_minimum, 0.3, 0.7, 0.0}, // a + b = 1 is not > 1
        {TNorm::nilpotent_minimum, 0.2, 0.3, 0.0},
    };
    for (const auto& r : rows) {
        SCOPED_TRACE(::testing::Message() << int(r.n) << " " << r.a << " " << r.b);
        expect_value(t_norm(r.n, r.a, r.b), r.expected);
    }
}

TEST(Norms, SNormTable) {
    const std::vector<SRow> rows{
        {SNorm::maximum, 0.3, 0.7, 0.7},
        {SNorm::algebraic_sum, 0.3, 0.7, 0.79},
        {SNorm::bounded_sum, 0.3, 0.6, 0.9},
        {SNorm::bounded_sum, 0.5, 0.7, 1.0},
        {SNorm::drastic_sum, 0.0, 0.4, 0.4},
        {SNorm::drastic_sum, 0.4, 0.0, 0.4},
        {SNorm::drastic_sum, 0.1, 0.1, 1.0},
        {SNorm::einstein_sum, 0.5, 0.5, 1.0 / 1.25},
        {SNorm::hamacher_sum, 0.5, 0.5, 0.5 / 0.75},
        {SNorm::hamacher_sum, 1.0, 1.0, 1.0},
        {SNorm::nilpotent_maximum, 0.2, 0.3, 0.3},
        {SNorm::nilpotent_maximum, 0.3, 0.7, 1.0}, // a + b = 1 is not < 1
        {SNorm::normalized_sum, 0.2, 0.3, 0.5},
        {SNorm::normalized_sum, 0.7, 0.8, 1.0},
        {SNorm::unbounded_sum, 0.7, 0.8, 1.5},
        {SNorm::maximum, nan, 0.5, nan},
        {SNorm::maximum, 0.5, nan, nan},
        {SNorm::bounded_sum, 0.5, nan, nan},
        {SNorm::drastic_sum, 0.0, nan, nan},
        {SNorm::nilpotent_maximum, nan, 0.1, nan},
        {SNorm::normalized_sum, nan, 0.1, nan},
        {SNorm::algebraic_sum, nan, 0.5, nan},
    };
    for (const auto& r : rows) {
        SCOPED_TRACE(::testing::Message() << int(r.n) << " " << r.a << " " << r.b);
        expect_value(s_norm(r.n, r.a, r.b), r.expected);
    }
}

TEST(Norms, IdentitiesOnAGrid) {
    for (int i = 0; i <= 20; ++i) {
        const double a = i / 20.0;
        for (int n = 0; n <= int(TNorm::nilpotent_minimum); ++n) {
            EXPECT_NEAR(t_norm(TNorm(n), a, 1.0), a, 1e-15) << n;  // 1 is neutral
            EXPECT_NEAR(t_norm(TNorm(n), a, 0.0), 0.0, 1e-15) << n;
        }
        for (int n = 0; n <= int(SNorm::unbounded_sum); ++n) {
            EXPECT_NEAR(s_norm(SNorm(n), a, 0.0), a, 1e-15) << n;  // 0 is neutral
            for (int j = 0; j <= 20; ++j) {
                const double b = j / 20.0;
                EXPECT_NEAR(s_norm(SNorm(n), a, b), s_norm(SNorm(n), b, a), 1e-15) << n;
            }
        }
    }
}

TEST(Norms, DeMorganDuals) {
    for (int n = 0; n <= int(TNorm::nilpotent_minimum); ++n) {
        const auto t = TNorm(n);
        const auto s = model::dual(t);
        ASSERT_TRUE(s.has_value());
        ASSERT_EQ(model::dual(*s), t);
        for (int i = 0; i <= 16; ++i)
            for (int j = 0; j <= 16; ++j) {
                const double a = i / 16.0, b = j / 16.0;
                EXPECT_NEAR(s_norm(*s, a, b), 1.0 - t_norm(t, 1.0 - a, 1.0 - b), 1e-14)
                    << model::keyword(t) << "/" << model::keyword(*s) << " a=" << a << " b=" << b;
            }
    }
    EXPECT_FALSE(model::dual(SNorm::normalized_sum).has_value());
    EXPECT_FALSE(model::dual(SNorm::unbounded_sum).has_value());
}

TEST(Norms, HamacherSumHasNoCancellationNearOne) {
    // The textbook (a + b − 2ab)/(1 − ab) gives 2 here, and 1 + 2⁻⁵² for (1, 0.19).
    const double below_one = std::nextafter(1.0, 0.0);
    EXPECT_EQ(s_norm(SNorm::hamacher_sum, below_one, 1.0), 1.0);
    EXPECT_EQ(s_norm(SNorm::hamacher_sum, 1.0, below_one), 1.0);
    EXPECT_EQ(s_norm(SNorm::hamacher_sum, 1.0, 0.19235141224988705), 1.0);
    EXPECT_EQ(s_norm(SNorm::hamacher_sum, 1.0, 1.0), 1.0);
    // Stays in [0, 1] and close to the formula evaluated in long double.
    for (double a = 0.0; a <= 1.0; a += 1.0 / 64) {
        for (double b = 0.0; b <= 1.0; b += 1.0 / 64) {
            const double got = s_norm(SNorm::hamacher_sum, a, b);
            EXPECT_GE(got, 0.0);
            EXPECT_LE(got, 1.0);
            const long double la = a, lb = b;
            const long double want = la * lb == 1.0L ? 1.0L : (la + lb - 2 * la * lb) / (1 - la * lb);
            EXPECT_NEAR(got, static_cast<double>(want), 1e-15) << a << " " << b;
        }
    }
    EXPECT_TRUE(std::isnan(s_norm(SNorm::hamacher_sum, nan, 0.7)));
}

TEST(Norms, PointwiseNormalizedSumIsBoundedSum) {
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j)
            EXPECT_DOUBLE_EQ(s_norm(SNorm::normalized_sum, i / 20.0, j / 20.0),
                             s_norm(SNorm::bounded_sum, i / 20.0, j / 20.0));
}

TEST(Hedges, Table) {
    const std::vector<HRow> rows{
        {Hedge::negation, 0.3, 0.7},   {Hedge::very, 0.5, 0.25},
        {Hedge::somewhat, 0.25, 0.5},  {Hedge::extremely, 0.25, 0.125},
        {Hedge::extremely, 0.75, 1.0 - 2.0 * 0.0625}, {Hedge::extremely, 0.5, 0.5},
        {Hedge::seldom, 0.32, 0.4},    {Hedge::seldom, 0.68, 0.6},
        {Hedge::seldom, 0.5, 0.5},     {Hedge::any, 0.1, 1.0},
        {Hedge::any, nan, 1.0},        {Hedge::very, nan, nan},
        {Hedge::negation, nan, nan},
    };
    for (const auto& r : rows) {
        SCOPED_TRACE(::testing::Message() << model::keyword(r.h) << " " << r.mu);
        expect_value(hedge(r.h, r.mu), r.expected);
    }
}

TEST(Keywords, Spelling) {
    EXPECT_EQ(model::keyword(TNorm::bounded_difference), "BDIF");
    EXPECT_EQ(model::keyword(SNorm::algebraic_sum), "ASUM");
    EXPECT_EQ(model::keyword(SNorm::unbounded_sum), "SUM");
    EXPECT_EQ(model::keyword(Hedge::somewhat), "somewhat");
    EXPECT_EQ(model::keyword(model::Defuzzifier::centroid), "COG");
    EXPECT_EQ(model::keyword(model::Defuzzifier::weighted_average), "COGS");
}

} // namespace
} // namespace fuzzy::eval
