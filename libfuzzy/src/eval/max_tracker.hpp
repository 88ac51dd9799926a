// SPDX-License-Identifier: MIT
#pragma once

// The maximum of an aggregated set and where it is attained, shared by the general exact
// defuzzifier (defuzzify.cpp) and the piecewise-linear fast path (defuzzify_pl.cpp) so that both
// follow one convention: a value attains the maximum within a relative 1e-12; the maximal set
// is taken up to measure zero (runs of positive width, > 1e-9 relative, win over isolated
// points); mean of maximum is the middle of the first maximal plateau.

#include <fuzzy/model/operators.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fuzzy::eval::detail {

/// Tracks the maximum and its first plateau over a stream of (x, μ) events in increasing x,
/// consecutive events being joined by pieces on which μ lies between them (linear) or was
/// sampled for dips.
struct MaxTracker {
    double best = -std::numeric_limits<double>::infinity();
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double smallest = nan, largest = nan, plateau_end = nan;
    bool open = false;
    // The maximal set up to measure zero: runs of events at the maximum of positive width. An
    // isolated point at the maximum (a Triangle's apex reaching the level of a later plateau)
    // has measure zero; every sampled method, at any resolution, sees the plateau instead.
    double run_start = nan, run_end = nan;
    double wide_smallest = nan, wide_first_end = nan, wide_largest = nan;
    bool first_wide_open = false;

    [[nodiscard]] double tolerance() const noexcept {
        return 1e-12 * std::max(std::abs(best), 1e-300);
    }

    void extend_run(double x) noexcept {
        run_end = x;
        if (!(run_end - run_start > 1e-9 * std::max(1.0, std::abs(run_start)))) return;
        if (std::isnan(wide_smallest)) {
            wide_smallest = run_start;
            first_wide_open = true;
        }
        if (first_wide_open) wide_first_end = run_end;
        wide_largest = run_end;
    }

    void event(double x, double y) noexcept {
        if (std::isnan(y)) return;
        if (best == -std::numeric_limits<double>::infinity() || y > best + tolerance()) {
            best = y;
            smallest = largest = plateau_end = x;
            open = true;
            run_start = run_end = x;
            wide_smallest = wide_first_end = wide_largest = nan;
            first_wide_open = false;
        } else if (y >= best - tolerance()) {
            largest = x;
            if (open) plateau_end = x;
            if (std::isnan(run_start)) run_start = x;
            extend_run(x);
        } else {
            open = false;
            run_start = run_end = nan;
            first_wide_open = false;
        }
    }

    /// The smallest, largest or mean of maximum; NaN when the maximum is not positive.
    [[nodiscard]] double value(model::Defuzzifier d) const noexcept {
        if (!(best > 0.0)) return nan;
        switch (d) {
        case model::Defuzzifier::smallest_of_maximum: return std::isnan(wide_smallest) ? smallest : wide_smallest;
        case model::Defuzzifier::largest_of_maximum: return std::isnan(wide_largest) ? largest : wide_largest;
        case model::Defuzzifier::mean_of_maximum:
            return std::isnan(wide_smallest) ? 0.5 * (smallest + plateau_end) : 0.5 * (wide_smallest + wide_first_end);
        default: return nan;
        }
    }
};

} // namespace fuzzy::eval::detail
