// SPDX-License-Identifier: MIT
#include "semantic/intervals.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace fuzzy::semantic::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(IntervalSet, UniteMergesTouchingClosedEnds) {
    IntervalSet a = IntervalSet::closed(0, 1).unite(IntervalSet::closed(1, 2));
    ASSERT_EQ(a.parts().size(), 1u);
    EXPECT_EQ(a.parts()[0].lo, 0);
    EXPECT_EQ(a.parts()[0].hi, 2);
    // (0, 1) ∪ (1, 2) keeps the hole at 1
    IntervalSet b = IntervalSet::of({0, 1, false, false}).unite(IntervalSet::of({1, 2, false, false}));
    EXPECT_EQ(b.parts().size(), 2u);
    EXPECT_FALSE(b.contains(1));
    EXPECT_TRUE(b.contains(0.5));
}

TEST(IntervalSet, ComplementAndIntersect) {
    IntervalSet a = IntervalSet::of({0, 1, false, true});
    IntervalSet c = a.complement();
    ASSERT_EQ(c.parts().size(), 2u);
    EXPECT_TRUE(c.contains(0));
    EXPECT_FALSE(c.contains(1));
    EXPECT_TRUE(c.contains(1.5));
    EXPECT_EQ(c.parts()[0].lo, -inf);
    EXPECT_TRUE(IntervalSet::all().complement().empty());
    EXPECT_TRUE(IntervalSet{}.complement().is_all());
    IntervalSet i = a.intersect(IntervalSet::closed(0.5, 3));
    ASSERT_EQ(i.parts().size(), 1u);
    EXPECT_EQ(i.parts()[0].lo, 0.5);
    EXPECT_TRUE(i.parts()[0].hi_closed);
    EXPECT_TRUE(a.intersect(IntervalSet::closed(2, 3)).empty());
}

TEST(TermSets, PiecewiseLinearSupportsAreExact) {
    model::Term tri{"t", model::Triangle{0, 5, 10}, 1.0, {}, {}, {}};
    TermSets s = term_sets(tri);
    EXPECT_FALSE(s.support.contains(0));
    EXPECT_TRUE(s.support.contains(0.001));
    EXPECT_FALSE(s.support.contains(10));
    EXPECT_TRUE(s.core.contains(5));
    EXPECT_FALSE(s.core.contains(4.9));

    model::Term shoulder{"s", model::Trapezoid{0, 0, 2, 6}, 1.0, {}, {}, {}};
    s = term_sets(shoulder);
    EXPECT_TRUE(s.support.contains(0));
    EXPECT_FALSE(s.support.contains(6));

    model::Term pts{"p", model::Points{{2, 4}, {0, 1}}, 1.0, {}, {}, {}};
    s = term_sets(pts);
    EXPECT_FALSE(s.support.contains(1)); // flat at 0 below the first point
    EXPECT_TRUE(s.support.contains(100)); // flat at 1 above the last
    EXPECT_TRUE(s.core.contains(100));

    model::Term gauss{"g", model::Gaussian{0, 1}, 1.0, {}, {}, {}};
    EXPECT_TRUE(term_sets(gauss).support.is_all());
}

TEST(TermSets, NegationSwapsSupportAndCore) {
    model::Term tri{"t", model::Triangle{0, 5, 10}, 1.0, {}, {}, {}};
    TermSets s = apply_hedges(term_sets(tri), {model::Hedge::negation});
    EXPECT_FALSE(s.support.contains(5));
    EXPECT_TRUE(s.support.contains(4));
    EXPECT_TRUE(s.core.contains(10));
    EXPECT_TRUE(s.core.contains(-3));
    s = apply_hedges(term_sets(tri), {model::Hedge::very});
    EXPECT_FALSE(s.support.contains(10));
}

} // namespace
} // namespace fuzzy::semantic::detail
