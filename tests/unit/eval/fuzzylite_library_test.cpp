// SPDX-License-Identifier: MIT
// Shapes, norms, hedges and Tsukamoto inverses against the fuzzylite 6.0 library itself
// (built only when Debian's libfuzzylite-dev is installed; only this test links it).

#include "eval/membership.hpp"
#include "eval/norms.hpp"

#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace fuzzy::eval {
namespace {

struct Pair {
    model::Membership ours;
    std::unique_ptr<fl::Term> theirs;
    double lo, hi;
};

std::vector<Pair> pairs() {
    std::vector<Pair> p;
    const auto add = [&](model::Membership m, fl::Term* t, double lo, double hi) {
        p.push_back({std::move(m), std::unique_ptr<fl::Term>(t), lo, hi});
    };
    add(model::Triangle{1, 3, 6}, new fl::Triangle("", 1, 3, 6), 0, 7);
    add(model::Triangle{1, 1, 6}, new fl::Triangle("", 1, 1, 6), 0, 7);
    add(model::Trapezoid{1, 2, 4, 6}, new fl::Trapezoid("", 1, 2, 4, 6), 0, 7);
    add(model::Trapezoid{1, 1, 4, 4}, new fl::Trapezoid("", 1, 1, 4, 4), 0, 7);
    add(model::Rectangle{2, 5}, new fl::Rectangle("", 2, 5), 0, 7);
    add(model::Ramp{2, 5}, new fl::Ramp("", 2, 5), 0, 7);
    add(model::Ramp{5, 2}, new fl::Ramp("", 5, 2), 0, 7);
    add(model::Points{{1, 2, 4, 6}, {0.2, 1, 0.5, 0}},
        new fl::Discrete("", {{1, 0.2}, {2, 1}, {4, 0.5}, {6, 0}}), -1, 8);
    add(model::Gaussian{3, 1.3}, new fl::Gaussian("", 3, 1.3), -3, 9);
    add(model::GaussianProduct{2, 0.7, 4, 1.1}, new fl::GaussianProduct("", 2, 0.7, 4, 1.1), -2, 9);
    add(model::GaussianProduct{4, 0.7, 2, 1.1}, new fl::GaussianProduct("", 4, 0.7, 2, 1.1), -2, 9);
    add(model::Bell{3, 1.5, 2.5}, new fl::Bell("", 3, 1.5, 2.5), -3, 9);
    add(model::Cosine{3, 4}, new fl::Cosine("", 3, 4), -1, 7);
    add(model::Sigmoid{3, 2.5}, new fl::Sigmoid("", 3, 2.5), -3, 9);
    add(model::Sigmoid{3, -1.5}, new fl::Sigmoid("", 3, -1.5), -3, 9);
    add(model::SigmoidDifference{2, 3, 2, 5, false}, new fl::SigmoidDifference("", 2, 3, 2, 5), -2, 9);
    add(model::SigmoidDifference{5, 3, 2, 2, false}, new fl::SigmoidDifference("", 5, 3, 2, 2), -2, 9);
    add(model::SigmoidProduct{2, 3, -2, 5}, new fl::SigmoidProduct("", 2, 3, -2, 5), -2, 9);
    add(model::PiShape{1, 3, 4, 7}, new fl::PiShape("", 1, 3, 4, 7), 0, 8);
    add(model::SShape{1, 4}, new fl::SShape("", 1, 4), 0, 5);
    add(model::ZShape{1, 4}, new fl::ZShape("", 1, 4), 0, 5);
    add(model::Spike{3, 2}, new fl::Spike("", 3, 2), 0, 6);
    add(model::Binary{3, 10}, new fl::Binary("", 3, 10), 0, 6);
    add(model::Binary{3, -10}, new fl::Binary("", 3, -10), 0, 6);
    add(model::Concave{2, 4}, new fl::Concave("", 2, 4), -3, 9);
    add(model::Concave{4, 2}, new fl::Concave("", 4, 2), -3, 9);
    add(model::Constant{0.4}, new fl::Constant("", 0.4), -3, 9);
    return p;
}

TEST(FuzzyliteLibrary, EveryShapeMatchesAtRandomPoints) {
    std::mt19937 rng(3);
    for (const auto& p : pairs()) {
        std::uniform_real_distribution<double> u(p.lo, p.hi);
        SCOPED_TRACE(p.theirs->className());
        for (int i = 0; i < 2000; ++i) {
            const double x = u(rng);
            ASSERT_NEAR(membership(p.ours, x), p.theirs->membership(x), 1e-14) << "x = " << x;
        }
        // NaN in gives NaN out (fuzzylite's Constant alone ignores x, even NaN)
        EXPECT_TRUE(std::isnan(membership(p.ours, std::nan(""))));
        if (!std::holds_alternative<model::Constant>(p.ours)) {
            EXPECT_TRUE(std::isnan(p.theirs->membership(fl::nan)));
        }
        // the same limits at ±inf wherever fuzzylite has one
        for (double x : {-fl::inf, fl::inf}) {
            const double theirs = p.theirs->membership(x);
            if (!std::isnan(theirs)) {
                EXPECT_EQ(membership(p.ours, x), theirs) << "x = " << x;
            }
        }
    }
}

TEST(FuzzyliteLibrary, NormsAndHedgesMatchOnAGrid) {
    const std::vector<std::pair<model::TNorm, fl::TNorm*>> tnorms{
        {model::TNorm::minimum, new fl::Minimum}, {model::TNorm::product, new fl::AlgebraicProduct},
        {model::TNorm::bounded_difference, new fl::BoundedDifference},
        {model::TNorm::drastic_product, new fl::DrasticProduct},
        {model::TNorm::einstein_product, new fl::EinsteinProduct},
        {model::TNorm::hamacher_product, new fl::HamacherProduct},
        {model::TNorm::nilpotent_minimum, new fl::NilpotentMinimum}};
    const std::vector<std::pair<model::SNorm, fl::SNorm*>> snorms{
        {model::SNorm::maximum, new fl::Maximum}, {model::SNorm::algebraic_sum, new fl::AlgebraicSum},
        {model::SNorm::bounded_sum, new fl::BoundedSum}, {model::SNorm::drastic_sum, new fl::DrasticSum},
        {model::SNorm::einstein_sum, new fl::EinsteinSum}, {model::SNorm::hamacher_sum, new fl::HamacherSum},
        {model::SNorm::nilpotent_maximum, new fl::NilpotentMaximum},
        {model::SNorm::normalized_sum, new fl::NormalizedSum}, {model::SNorm::unbounded_sum, new fl::UnboundedSum}};
    for (int i = 0; i <= 16; ++i)
        for (int j = 0; j <= 16; ++j) {
            const double a = i / 16.0, b = j / 16.0;
            for (const auto& [ours, theirs] : tnorms)
                EXPECT_NEAR(t_norm(ours, a, b), theirs->compute(a, b), 1e-15) << theirs->className() << a << " " << b;
            for (const auto& [ours, theirs] : snorms)
                EXPECT_NEAR(s_norm(ours, a, b), theirs->compute(a, b), 1e-15) << theirs->className() << a << " " << b;
        }
    for (auto& t : tnorms) delete t.second;
    for (auto& s : snorms) delete s.second;
    const std::vector<std::pair<model::Hedge, fl::Hedge*>> hedges{
        {model::Hedge::negation, new fl::Not}, {model::Hedge::very, new fl::Very},
        {model::Hedge::somewhat, new fl::Somewhat}, {model::Hedge::extremely, new fl::Extremely},
        {model::Hedge::seldom, new fl::Seldom}, {model::Hedge::any, new fl::Any}};
    for (int i = 0; i <= 64; ++i)
        for (const auto& [ours, theirs] : hedges)
            EXPECT_NEAR(hedge(ours, i / 64.0), theirs->hedge(i / 64.0), 1e-15) << theirs->name();
    for (auto& h : hedges) delete h.second;
}

TEST(FuzzyliteLibrary, TsukamotoInversesMatch) {
    const auto check = [](const model::Membership& ours, const fl::Term& theirs) {
        for (int i = 0; i <= 20; ++i) {
            const double w = i / 20.0;
            const double a = tsukamoto(ours, w, -5, 15), b = theirs.tsukamoto(w, -5, 15);
            if (std::isnan(b)) {
                EXPECT_TRUE(std::isnan(a)) << theirs.className() << " w=" << w;
            } else if (std::isinf(b)) {
                EXPECT_EQ(a, b) << theirs.className() << " w=" << w;
            } else {
                EXPECT_NEAR(a, b, 1e-12) << theirs.className() << " w=" << w;
            }
        }
    };
    check(model::Ramp{2, 7}, fl::Ramp("", 2, 7));
    check(model::Ramp{7, 2}, fl::Ramp("", 7, 2));
    check(model::Sigmoid{3, 2}, fl::Sigmoid("", 3, 2));
    check(model::Sigmoid{3, -2}, fl::Sigmoid("", 3, -2));
    check(model::SShape{1, 5}, fl::SShape("", 1, 5));
    check(model::ZShape{1, 5}, fl::ZShape("", 1, 5));
    check(model::Concave{2, 5}, fl::Concave("", 2, 5));
    check(model::Concave{5, 2}, fl::Concave("", 5, 2));
}

} // namespace
} // namespace fuzzy::eval
