// SPDX-License-Identifier: MIT
#include "semantic/intervals.hpp"

#include <algorithm>

namespace fuzzy::semantic::detail {

IntervalSet IntervalSet::all() { return of(Interval{}); }

IntervalSet IntervalSet::of(Interval i) {
    IntervalSet s;
    s.add(i);
    return s;
}

bool IntervalSet::contains(double x) const noexcept {
    return std::any_of(parts_.begin(), parts_.end(), [x](const Interval& i) { return i.contains(x); });
}

bool IntervalSet::is_all() const noexcept {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return parts_.size() == 1 && parts_[0].lo == -inf && parts_[0].hi == inf;
}

IntervalSet IntervalSet::of_all(std::vector<Interval> parts) {
    IntervalSet s;
    for (const Interval& i : parts)
        if (!i.empty()) s.parts_.push_back(i);
    s.normalize();
    return s;
}

void IntervalSet::add(Interval i) {
    if (i.empty()) return;
    parts_.push_back(i);
    normalize();
}

void IntervalSet::normalize() {
    std::sort(parts_.begin(), parts_.end(), [](const Interval& a, const Interval& b) {
        if (a.lo != b.lo) return a.lo < b.lo;
        return a.lo_closed && !b.lo_closed;
    });
    std::vector<Interval> out;
    for (const Interval& i : parts_) {
        if (!out.empty()) {
            Interval& last = out.back();
            const bool touches = i.lo < last.hi || (i.lo == last.hi && (i.lo_closed || last.hi_closed));
            if (touches) {
                if (i.hi > last.hi) {
                    last.hi = i.hi;
                    last.hi_closed = i.hi_closed;
                } else if (i.hi == last.hi) {
                    last.hi_closed = last.hi_closed || i.hi_closed;
                }
                continue;
            }
        }
        out.push_back(i);
    }
    parts_ = std::move(out);
}

IntervalSet IntervalSet::unite(const IntervalSet& other) const {
    IntervalSet s = *this;
    s.parts_.insert(s.parts_.end(), other.parts_.begin(), other.parts_.end());
    s.normalize();
    return s;
}

IntervalSet IntervalSet::intersect(const IntervalSet& other) const {
    IntervalSet s;
    for (const Interval& a : parts_) {
        for (const Interval& b : other.parts_) {
            Interval i;
            if (a.lo > b.lo) {
                i.lo = a.lo;
                i.lo_closed = a.lo_closed;
            } else if (b.lo > a.lo) {
                i.lo = b.lo;
                i.lo_closed = b.lo_closed;
            } else {
                i.lo = a.lo;
                i.lo_closed = a.lo_closed && b.lo_closed;
            }
            if (a.hi < b.hi) {
                i.hi = a.hi;
                i.hi_closed = a.hi_closed;
            } else if (b.hi < a.hi) {
                i.hi = b.hi;
                i.hi_closed = b.hi_closed;
            } else {
                i.hi = a.hi;
                i.hi_closed = a.hi_closed && b.hi_closed;
            }
            if (!i.empty()) s.parts_.push_back(i);
        }
    }
    s.normalize();
    return s;
}

IntervalSet IntervalSet::complement() const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    IntervalSet s;
    double lo = -inf;
    bool lo_closed = false;
    for (const Interval& i : parts_) {
        Interval gap{lo, i.lo, lo_closed, !i.lo_closed};
        if (!gap.empty() && !(gap.lo == -inf && gap.hi == -inf)) s.parts_.push_back(gap);
        lo = i.hi;
        lo_closed = !i.hi_closed;
    }
    Interval tail{lo, inf, lo_closed, false};
    if (!tail.empty() && lo != inf) s.parts_.push_back(tail);
    s.normalize();
    return s;
}

bool operator==(const IntervalSet& a, const IntervalSet& b) {
    if (a.parts_.size() != b.parts_.size()) return false;
    for (std::size_t k = 0; k < a.parts_.size(); ++k) {
        const Interval &x = a.parts_[k], &y = b.parts_[k];
        if (x.lo != y.lo || x.hi != y.hi || x.lo_closed != y.lo_closed || x.hi_closed != y.hi_closed) return false;
    }
    return true;
}

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

IntervalSet open(double lo, double hi, bool lo_closed = false, bool hi_closed = false) {
    return IntervalSet::of({lo, hi, lo_closed, hi_closed});
}

/// Piecewise linear through (x, y), flat outside: where y > 0 and where y = 1.
TermSets points_sets(const std::vector<double>& x, const std::vector<double>& y) {
    TermSets s;
    const std::size_t n = x.size();
    if (n == 0) return s;
    // Collected, then normalised once: adding one by one made a 100 000-point term take minutes.
    std::vector<Interval> support, core;
    if (y[0] > 0) support.push_back({-inf, x[0], false, true});
    if (y[n - 1] > 0) support.push_back({x[n - 1], inf, true, false});
    if (y[0] >= 1) core.push_back({-inf, x[0], false, true});
    if (y[n - 1] >= 1) core.push_back({x[n - 1], inf, true, false});
    for (std::size_t i = 0; i < n; ++i) {
        if (y[i] > 0) support.push_back({x[i], x[i], true, true});
        if (y[i] >= 1) core.push_back({x[i], x[i], true, true});
        if (i + 1 < n) {
            if (y[i] > 0 || y[i + 1] > 0) support.push_back({x[i], x[i + 1], y[i] > 0, y[i + 1] > 0});
            if (y[i] >= 1 && y[i + 1] >= 1) core.push_back({x[i], x[i + 1], true, true});
        }
    }
    s.support = IntervalSet::of_all(std::move(support));
    s.core = IntervalSet::of_all(std::move(core));
    return s;
}

} // namespace

TermSets term_sets(const model::Term& term) {
    if (!term.bindings.empty()) return {IntervalSet::all(), {}};
    if (!(term.height > 0)) return {};
    TermSets s = std::visit(
        [](const auto& m) -> TermSets {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, model::Triangle>)
                return {open(m.a, m.c, m.a == m.b, m.b == m.c).unite(IntervalSet::closed(m.b, m.b)),
                        IntervalSet::closed(m.b, m.b)};
            else if constexpr (std::is_same_v<T, model::Trapezoid>)
                return {open(m.a, m.d, m.a == m.b, m.c == m.d).unite(IntervalSet::closed(m.b, m.c)),
                        IntervalSet::closed(m.b, m.c)};
            else if constexpr (std::is_same_v<T, model::PiShape>)
                return {open(m.bottom_left, m.bottom_right, m.bottom_left == m.top_left,
                             m.top_right == m.bottom_right)
                            .unite(IntervalSet::closed(m.top_left, m.top_right)),
                        IntervalSet::closed(m.top_left, m.top_right)};
            else if constexpr (std::is_same_v<T, model::Rectangle>)
                return {IntervalSet::closed(m.start, m.end), IntervalSet::closed(m.start, m.end)};
            else if constexpr (std::is_same_v<T, model::Ramp>) {
                if (m.start < m.end) return {open(m.start, inf), open(m.end, inf, true)};
                if (m.start > m.end) return {open(-inf, m.start), open(-inf, m.end, false, true)};
                return {IntervalSet::all(), {}};
            } else if constexpr (std::is_same_v<T, model::SShape>) {
                if (m.start < m.end) return {open(m.start, inf), open(m.end, inf, true)};
                return {IntervalSet::all(), {}};
            } else if constexpr (std::is_same_v<T, model::ZShape>) {
                if (m.start < m.end) return {open(-inf, m.end), open(-inf, m.start, false, true)};
                return {IntervalSet::all(), {}};
            } else if constexpr (std::is_same_v<T, model::Points>) return points_sets(m.x, m.y);
            else if constexpr (std::is_same_v<T, model::Singleton>)
                return {IntervalSet::closed(m.x, m.x), IntervalSet::closed(m.x, m.x)};
            else if constexpr (std::is_same_v<T, model::Singletons>) {
                std::vector<Interval> support, core;
                for (std::size_t i = 0; i < m.x.size(); ++i) {
                    if (m.y[i] > 0) support.push_back({m.x[i], m.x[i], true, true});
                    if (m.y[i] >= 1) core.push_back({m.x[i], m.x[i], true, true});
                }
                return TermSets{IntervalSet::of_all(std::move(support)), IntervalSet::of_all(std::move(core))};
            } else if constexpr (std::is_same_v<T, model::Cosine>)
                return {open(m.center - m.width / 2, m.center + m.width / 2), IntervalSet::closed(m.center, m.center)};
            else if constexpr (std::is_same_v<T, model::Gaussian>)
                return {IntervalSet::all(), IntervalSet::closed(m.mean, m.mean)};
            else if constexpr (std::is_same_v<T, model::Bell>)
                return {IntervalSet::all(), IntervalSet::closed(m.center, m.center)};
            else if constexpr (std::is_same_v<T, model::Constant>)
                return {m.value > 0 ? IntervalSet::all() : IntervalSet{},
                        m.value >= 1 ? IntervalSet::all() : IntervalSet{}};
            else return {IntervalSet::all(), {}}; // curves that never reach 0, or unknown
        },
        term.shape);
    if (term.height < 1) s.core = {};
    return s;
}

TermSets apply_hedges(TermSets sets, const std::vector<model::Hedge>& hedges) {
    for (auto it = hedges.rbegin(); it != hedges.rend(); ++it) {
        switch (*it) {
        case model::Hedge::negation: sets = {sets.core.complement(), sets.support.complement()}; break;
        case model::Hedge::any: sets = {IntervalSet::all(), IntervalSet::all()}; break;
        default: break; // very, somewhat, extremely, seldom keep 0 at 0 and 1 at 1
        }
    }
    return sets;
}

} // namespace fuzzy::semantic::detail
