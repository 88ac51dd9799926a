// SPDX-License-Identifier: MIT
#include "eval/defuzzify_pl.hpp"
#include "eval/max_tracker.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <variant>

namespace fuzzy::eval::pl {
namespace {

using model::Defuzzifier;
using model::SNorm;
using model::TNorm;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

/// A shape's own vertices (before clipping to the range) and whether it stays at its first /
/// last value beyond them (Points, ramps, infinite triangle feet) or drops to 0.
struct Raw {
    const double* xs = nullptr;
    const double* ys = nullptr;
    std::size_t n = 0;
    bool flat_left = false, flat_right = false;
};

double lerp(double x0, double y0, double x1, double y1, double x) noexcept {
    return y0 + (y1 - y0) * ((x - x0) / (x1 - x0));
}

/// lim μ(t) as t ↓ x.
double right_limit(const Raw& r, double x) noexcept {
    if (x < r.xs[0]) return r.flat_left ? r.ys[0] : 0.0;
    std::size_t k = 0;
    while (k + 1 < r.n && r.xs[k + 1] <= x) ++k;
    if (k + 1 == r.n) return r.flat_right ? r.ys[k] : 0.0;
    return x == r.xs[k] ? r.ys[k] : lerp(r.xs[k], r.ys[k], r.xs[k + 1], r.ys[k + 1], x);
}

/// lim μ(t) as t ↑ x.
double left_limit(const Raw& r, double x) noexcept {
    if (x > r.xs[r.n - 1]) return r.flat_right ? r.ys[r.n - 1] : 0.0;
    std::size_t k = 0;
    while (r.xs[k] < x) ++k; // stops at n − 1 at the latest
    if (k == 0) return r.flat_left ? r.ys[0] : 0.0;
    return x == r.xs[k] ? r.ys[k] : lerp(r.xs[k - 1], r.ys[k - 1], r.xs[k], r.ys[k], x);
}

/// Clips a raw list to [low, high], scales it by `height` and trims the runs of 0 at both ends.
std::size_t clip(const Raw& r, double height, double low, double high, Vertex* out) noexcept {
    std::size_t n = 0;
    out[n++] = {low, height * right_limit(r, low)};
    for (std::size_t i = 0; i < r.n; ++i)
        if (r.xs[i] > low && r.xs[i] < high) out[n++] = {r.xs[i], height * r.ys[i]};
    out[n++] = {high, height * left_limit(r, high)};
    std::size_t first = 0, last = n - 1;
    while (first + 1 < n && out[first].y == 0.0 && out[first + 1].y == 0.0) ++first;
    while (last > first && out[last].y == 0.0 && out[last - 1].y == 0.0) --last;
    if (last == first) return 0;
    if (first > 0) std::copy(out + first, out + last + 1, out);
    return last - first + 1;
}

bool finite(double v) noexcept { return std::isfinite(v); }

bool ordered(const double* xs, std::size_t n) noexcept {
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (!(xs[i] <= xs[i + 1])) return false;
    return true;
}

/// One line over the current elementary interval: values at its two ends.
struct Line {
    double u, v;
};

/// Moments of the pieces fed in increasing x.
struct Moments {
    double area = 0.0;
    double moment = 0.0;
    std::uint32_t pieces = 0;
};

/// Follows the upper envelope of `lines` over [x0, x1] (values at the ends, all ≥ 0) and calls
/// piece(xa, ya, xb, yb) for each linear piece, left to right; piece returns false to stop.
/// The envelope of lines is convex: from the top line at the left end, the next top line is the
/// steeper one that crosses it first, so each switch raises the slope and there are fewer
/// switches than lines.
template <class Piece>
inline bool envelope(double x0, double x1, const Line* lines, std::size_t m, Piece& piece) noexcept {
    std::size_t c = 0;
    for (std::size_t j = 1; j < m; ++j) {
        const Line& l = lines[j];
        const Line& b = lines[c];
        if (l.u > b.u || (l.u == b.u && l.v > b.v)) c = j;
    }
    const double w = x1 - x0;
    double t = 0.0, xt = x0, yt = lines[c].u;
    for (;;) {
        const Line& lc = lines[c];
        const double sc = lc.v - lc.u;
        double best = 1.0, best_slope = 0.0;
        std::size_t next = m;
        for (std::size_t j = 0; j < m; ++j) {
            if (j == c) continue;
            const double sj = lines[j].v - lines[j].u;
            const double ds = sj - sc;
            if (!(ds > 0.0)) continue;
            double tj = (lc.u - lines[j].u) / ds; // where lines j and c meet
            if (tj < t) tj = t;
            if (tj < best || (next != m && tj == best && sj > best_slope)) {
                best = tj;
                best_slope = sj;
                next = j;
            }
        }
        const double xe = next == m ? x1 : x0 + best * w;
        const double ye = next == m ? lc.v : lc.u + sc * best;
        if (xe > xt && !piece(xt, yt, xe, ye)) return false;
        if (next == m) return true;
        t = best;
        c = next;
        xt = xe;
        yt = lines[c].u + (lines[c].v - lines[c].u) * t;
    }
}

/// Calls piece(xa, ya, xb, yb) for every linear piece of μ = MAX_i ACT(dᵢ, vᵢ) where it is not
/// all 0, in increasing x. Returns false when piece stopped the sweep or too many lines
/// overlapped (`overflow`).
template <class Piece>
bool sweep(std::span<Input> terms, TNorm act, Piece& piece, bool& overflow) noexcept {
    std::array<Line, max_lines> lines;  // uninitialised: only the first m are read
    std::array<Line, max_lines> raw;    // the unclipped values (MIN)
    std::array<double, max_lines> deg;
    std::array<double, max_lines + 2> cuts;
    overflow = false;
    double a = inf;
    for (auto& t : terms) {
        t.cursor = 0;
        a = std::min(a, t.vertices[0].x);
    }
    for (;;) {
        // The next vertex after a among the terms: the end of the elementary interval [a, b].
        double b = inf;
        std::size_t m = 0;
        for (auto& t : terms) {
            const Vertex* v = t.vertices;
            std::uint32_t k = t.cursor;
            while (k + 1 < t.count && v[k + 1].x <= a) ++k;
            t.cursor = k;
            if (v[k].x > a) b = std::min(b, v[k].x);
            else if (k + 1 < t.count) b = std::min(b, v[k + 1].x);
        }
        if (b == inf) return true;
        for (auto& t : terms) {
            const std::uint32_t k = t.cursor;
            const Vertex* v = t.vertices;
            if (v[k].x > a || k + 1 >= t.count) continue;
            const Vertex& p = v[k];
            const Vertex& q = v[k + 1]; // p.x ≤ a < b ≤ q.x
            const double ya = a == p.x ? p.y : lerp(p.x, p.y, q.x, q.y, a);
            const double yb = b == q.x ? q.y : lerp(p.x, p.y, q.x, q.y, b);
            if (ya == 0.0 && yb == 0.0) continue;
            if (m == max_lines) { overflow = true; return false; }
            raw[m] = {ya, yb};
            deg[m] = t.degree;
            ++m;
        }
        if (m == 1) {
            // One live term, the usual case between neighbouring terms' overlaps.
            const double d = deg[0], u = raw[0].u, v = raw[0].v;
            if (act == TNorm::product) {
                if (!piece(a, d * u, b, d * v)) return false;
            } else if ((u < d && v > d) || (u > d && v < d)) {
                const double t = (d - u) / (v - u);
                const double x = a + t * (b - a);
                if (x > a && x < b) {
                    if (!piece(a, std::min(d, u), x, d) || !piece(x, d, b, std::min(d, v))) return false;
                } else if (!piece(a, std::min(d, u), b, std::min(d, v))) {
                    return false;
                }
            } else if (!piece(a, std::min(d, u), b, std::min(d, v))) {
                return false;
            }
        } else if (m > 1) {
            if (act == TNorm::product) {
                for (std::size_t j = 0; j < m; ++j) lines[j] = {deg[j] * raw[j].u, deg[j] * raw[j].v};
                if (!envelope(a, b, lines.data(), m, piece)) return false;
            } else {
                // MIN: each line is cut where it crosses its degree; between the cuts every
                // clipped line is linear.
                std::size_t n_cuts = 0;
                cuts[n_cuts++] = 0.0;
                for (std::size_t j = 0; j < m; ++j) {
                    const double d = deg[j], u = raw[j].u, v = raw[j].v;
                    if ((u < d && v > d) || (u > d && v < d)) {
                        const double t = (d - u) / (v - u);
                        if (t > 0.0 && t < 1.0) cuts[n_cuts++] = t;
                    }
                }
                cuts[n_cuts++] = 1.0;
                if (n_cuts > 3) std::sort(cuts.data() + 1, cuts.data() + n_cuts - 1);
                const double w = b - a;
                for (std::size_t c = 0; c + 1 < n_cuts; ++c) {
                    const double t0 = cuts[c], t1 = cuts[c + 1];
                    if (!(t1 > t0)) continue;
                    const double xa = c == 0 ? a : a + t0 * w;
                    const double xb = c + 2 == n_cuts ? b : a + t1 * w;
                    if (!(xb > xa)) continue;
                    for (std::size_t j = 0; j < m; ++j) {
                        const double u = raw[j].u, s = raw[j].v - raw[j].u;
                        const double ya = c == 0 ? u : u + s * t0;
                        const double yb = c + 2 == n_cuts ? raw[j].v : u + s * t1;
                        lines[j] = {std::min(deg[j], ya), std::min(deg[j], yb)};
                    }
                    if (!envelope(xa, xb, lines.data(), m, piece)) return false;
                }
            }
        }
        a = b;
    }
}


bool of_maximum(Defuzzifier d) noexcept {
    return d == Defuzzifier::mean_of_maximum || d == Defuzzifier::smallest_of_maximum ||
           d == Defuzzifier::largest_of_maximum;
}

} // namespace

std::size_t vertex_capacity(const model::Membership& m) noexcept {
    if (const auto* p = std::get_if<model::Points>(&m)) return p->x.size() + 2;
    if (std::holds_alternative<model::Triangle>(m) || std::holds_alternative<model::Trapezoid>(m) ||
        std::holds_alternative<model::Rectangle>(m) || std::holds_alternative<model::Ramp>(m) ||
        std::holds_alternative<model::Binary>(m) || std::holds_alternative<model::Constant>(m))
        return 6;
    return 0;
}

std::optional<std::size_t> build(const model::Membership& m, double height, double low, double high,
                                 Vertex* out) noexcept {
    if (!finite(height) || height < 0.0 || !finite(low) || !finite(high) || !(high > low)) return std::nullopt;
    std::array<double, 4> xs{}, ys{};
    Raw r;
    r.xs = xs.data();
    r.ys = ys.data();
    const auto put = [&](double x, double y) {
        xs[r.n] = x;
        ys[r.n] = y;
        ++r.n;
    };
    if (const auto* t = std::get_if<model::Triangle>(&m)) {
        // 0 at a, 1 at b, 0 at c; an infinite foot keeps 1 on that side.
        if (std::isnan(t->a) || std::isnan(t->c) || !finite(t->b) || !(t->a <= t->b && t->b <= t->c) ||
            t->a == inf || t->c == -inf)
            return std::nullopt;
        if (t->a == -inf) r.flat_left = true; else put(t->a, 0.0);
        put(t->b, 1.0);
        if (t->c == inf) r.flat_right = true; else put(t->c, 0.0);
    } else if (const auto* z = std::get_if<model::Trapezoid>(&m)) {
        if (std::isnan(z->a) || std::isnan(z->d) || !finite(z->b) || !finite(z->c) ||
            !(z->a <= z->b && z->b <= z->c && z->c <= z->d) || z->a == inf || z->d == -inf)
            return std::nullopt;
        if (z->a == -inf) r.flat_left = true; else put(z->a, 0.0);
        put(z->b, 1.0);
        put(z->c, 1.0);
        if (z->d == inf) r.flat_right = true; else put(z->d, 0.0);
    } else if (const auto* q = std::get_if<model::Rectangle>(&m)) {
        if (!finite(q->start) || !finite(q->end) || !(q->start <= q->end)) return std::nullopt;
        put(q->start, 0.0);
        put(q->start, 1.0);
        put(q->end, 1.0);
        put(q->end, 0.0);
    } else if (const auto* p = std::get_if<model::Ramp>(&m)) {
        if (!finite(p->start) || !finite(p->end)) return std::nullopt;
        if (p->start == p->end) return 0;
        if (p->start < p->end) {
            put(p->start, 0.0);
            put(p->end, 1.0);
            r.flat_right = true;
        } else {
            put(p->end, 1.0);
            put(p->start, 0.0);
            r.flat_left = true;
        }
    } else if (const auto* s = std::get_if<model::Binary>(&m)) {
        if (!finite(s->start) || std::isnan(s->direction)) return std::nullopt;
        if (s->direction > s->start) {
            put(s->start, 0.0);
            put(s->start, 1.0);
            r.flat_right = true;
        } else if (s->direction < s->start) {
            put(s->start, 1.0);
            put(s->start, 0.0);
            r.flat_left = true;
        } else {
            return 0;
        }
    } else if (const auto* c = std::get_if<model::Constant>(&m)) {
        if (!finite(c->value) || c->value < 0.0) return std::nullopt;
        put(low, c->value);
        r.flat_left = r.flat_right = true;
    } else if (const auto* pts = std::get_if<model::Points>(&m)) {
        // Held flat at the end values outside the points (shapes::points).
        if (pts->x.empty() || pts->x.size() != pts->y.size()) return std::nullopt;
        for (std::size_t i = 0; i < pts->x.size(); ++i)
            if (!finite(pts->x[i]) || !finite(pts->y[i]) || pts->y[i] < 0.0) return std::nullopt;
        if (!ordered(pts->x.data(), pts->x.size())) return std::nullopt;
        Raw pr;
        pr.xs = pts->x.data();
        pr.ys = pts->y.data();
        pr.n = pts->x.size();
        pr.flat_left = pr.flat_right = true;
        return clip(pr, height, low, high, out);
    } else {
        return std::nullopt;
    }
    if (r.n == 0) {
        // Both feet infinite: a triangle that is 1 everywhere cannot happen (b is finite), so
        // this is unreachable; keep it total.
        return std::nullopt;
    }
    return clip(r, height, low, high, out);
}

bool applies(Defuzzifier defuzzifier, TNorm activation, SNorm accumulation) noexcept {
    return accumulation == SNorm::maximum && (activation == TNorm::minimum || activation == TNorm::product) &&
           (defuzzifier == Defuzzifier::centroid || defuzzifier == Defuzzifier::bisector || of_maximum(defuzzifier));
}

double defuzzify(Defuzzifier defuzzifier, std::span<Input> terms, TNorm activation, DefuzzifyReport* report,
                 bool* overflow) noexcept {
    if (report) *report = {};
    bool over = false;
    Moments total;
    auto add = [&](double xa, double ya, double xb, double yb) {
        // ∫μ = h(ya + yb)/2, ∫xμ = h(xa(2ya + yb) + xb(ya + 2yb))/6 for μ linear on [xa, xb].
        const double h = xb - xa;
        total.area += 0.5 * h * (ya + yb);
        total.moment += h * (xa * (2.0 * ya + yb) + xb * (ya + 2.0 * yb)) / 6.0;
        ++total.pieces;
        return true;
    };
    if (terms.empty()) return nan;
    if (of_maximum(defuzzifier)) {
        detail::MaxTracker max;
        double end = nan;
        std::uint32_t pieces = 0;
        auto track = [&](double xa, double ya, double xb, double yb) {
            if (!std::isnan(end) && xa > end) {
                // μ = 0 between the previous piece and this one.
                max.event(end, 0.0);
                max.event(xa, 0.0);
            }
            max.event(xa, ya);
            max.event(xb, yb);
            end = xb;
            ++pieces;
            return true;
        };
        const bool done = sweep(terms, activation, track, over);
        if (overflow) *overflow = over;
        if (!done) return nan;
        if (report) report->pieces = pieces;
        return max.value(defuzzifier);
    }
    const bool complete = sweep(terms, activation, add, over);
    if (overflow) *overflow = over;
    if (!complete) return nan;
    if (report) {
        report->area = total.area;
        report->pieces = total.pieces;
    }
    if (!(total.area > 0.0)) return nan;
    if (defuzzifier == Defuzzifier::centroid) return total.moment / total.area;
    if (defuzzifier != Defuzzifier::bisector) return nan;

    // Bisector: the piece holding half the area, then μ(xa + s) = ya + βs with
    // ∫₀ˢ = ya·s + βs²/2 = target.
    const double half = 0.5 * total.area;
    double cumulative = 0.0, result = nan;
    auto find = [&](double xa, double ya, double xb, double yb) {
        const double h = xb - xa;
        const double area = 0.5 * h * (ya + yb);
        if (cumulative + area < half) {
            cumulative += area;
            return true;
        }
        const double target = half - cumulative;
        const double beta = (yb - ya) / h;
        const double disc = std::max(0.0, ya * ya + 2.0 * beta * target);
        const double den = ya + std::sqrt(disc);
        result = den > 0.0 ? xa + 2.0 * target / den : xa;
        result = std::clamp(result, xa, xb);
        return false;
    };
    (void)sweep(terms, activation, find, over);
    if (std::isnan(result)) {
        // Rounding left the running sum a hair below half: the bisector is the end of the last piece.
        double last = nan;
        auto end = [&](double, double, double xb, double) { last = xb; return true; };
        (void)sweep(terms, activation, end, over);
        result = last;
    }
    return result;
}

std::optional<double> try_defuzzify(Defuzzifier defuzzifier, std::span<const Activated> terms,
                                    const Aggregation& agg, DefuzzifyReport* report) noexcept {
    if (agg.resolution != 0 || !agg.fast_paths) return std::nullopt;
    if (!applies(defuzzifier, agg.activation, agg.accumulation)) return std::nullopt;
    if (!finite(agg.low) || !finite(agg.high) || !(agg.high > agg.low)) return std::nullopt;
    constexpr std::size_t vertex_room = 512, input_room = 128;
    std::array<Vertex, vertex_room> vertices;
    std::array<Input, input_room> inputs;
    std::size_t used = 0, n = 0;
    for (const Activated& t : terms) {
        if (!(t.degree > 0.0)) continue;
        const model::Membership& m = *t.shape;
        // Zero-measure shapes add nothing to ∫μ (the general path skips them as well).
        if (std::holds_alternative<model::Singleton>(m) || std::holds_alternative<model::Singletons>(m) ||
            std::holds_alternative<model::Linear>(m))
            continue;
        const std::size_t cap = vertex_capacity(m);
        if (cap == 0 || used + cap > vertex_room || n == input_room) return std::nullopt;
        const auto count = build(m, t.height, agg.low, agg.high, vertices.data() + used);
        if (!count) return std::nullopt;
        if (*count == 0) continue;
        inputs[n++] = {vertices.data() + used, static_cast<std::uint32_t>(*count), 0, t.degree};
        used += *count;
    }
    if (report) *report = {};
    if (n == 0) return nan;
    bool overflow = false;
    const double value = defuzzify(defuzzifier, std::span<Input>(inputs.data(), n), agg.activation, report, &overflow);
    if (overflow) return std::nullopt;
    return value;
}

} // namespace fuzzy::eval::pl
