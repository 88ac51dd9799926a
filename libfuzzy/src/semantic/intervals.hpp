// SPDX-License-Identifier: MIT
#pragma once

// Sets of real intervals with open or closed ends, for the support analysis of the lints
// (where a term is > 0, where it is 1, where a rule can fire).

#include <fuzzy/model/engine.hpp>

#include <limits>
#include <vector>

namespace fuzzy::semantic::detail {

struct Interval {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_closed = false;
    bool hi_closed = false;

    [[nodiscard]] bool empty() const noexcept { return lo > hi || (lo == hi && !(lo_closed && hi_closed)); }
    [[nodiscard]] bool contains(double x) const noexcept {
        return (x > lo || (x == lo && lo_closed)) && (x < hi || (x == hi && hi_closed));
    }
};

/// A sorted union of disjoint, non-empty intervals.
class IntervalSet {
public:
    IntervalSet() = default;
    static IntervalSet all();
    static IntervalSet of(Interval i);
    /// The union of many intervals, normalised once (add() in a loop is quadratic).
    static IntervalSet of_all(std::vector<Interval> parts);
    static IntervalSet closed(double lo, double hi) { return of({lo, hi, true, true}); }

    [[nodiscard]] bool empty() const noexcept { return parts_.empty(); }
    [[nodiscard]] const std::vector<Interval>& parts() const noexcept { return parts_; }
    [[nodiscard]] bool contains(double x) const noexcept;
    [[nodiscard]] bool is_all() const noexcept;

    [[nodiscard]] IntervalSet unite(const IntervalSet& other) const;
    [[nodiscard]] IntervalSet intersect(const IntervalSet& other) const;
    [[nodiscard]] IntervalSet complement() const;
    void add(Interval i);

    friend bool operator==(const IntervalSet& a, const IntervalSet& b);

private:
    void normalize();
    std::vector<Interval> parts_;
};

/// Where a term is > 0 (over-approximated: a superset) and where it is 1 (under-approximated).
struct TermSets {
    IntervalSet support;
    IntervalSet core;
};

[[nodiscard]] TermSets term_sets(const model::Term& term);
/// The sets after hedges, applied right to left.
[[nodiscard]] TermSets apply_hedges(TermSets sets, const std::vector<model::Hedge>& hedges);

} // namespace fuzzy::semantic::detail
