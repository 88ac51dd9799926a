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
                // A crossing that rounds onto an end (a degree of 1e-300 on a rising side) leaves
                // one piece, flat at d where the line is above it.
                const double t = (d - u) / (v - u);
                const double x = std::clamp(a + t * (b - a), a, b);
                if (x > a && !piece(a, std::min(d, u), x, d)) return false;
                if (x < b && !piece(x, d, b, std::min(d, v))) return false;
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
                std::array<double, max_lines> own_cut; // where line j crosses its degree, or NaN
                for (std::size_t j = 0; j < m; ++j) {
                    const double d = deg[j], u = raw[j].u, v = raw[j].v;
                    own_cut[j] = std::numeric_limits<double>::quiet_NaN();
                    if ((u < d && v > d) || (u > d && v < d)) {
                        const double t = (d - u) / (v - u);
                        own_cut[j] = t;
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
                        const double u = raw[j].u, s = raw[j].v - raw[j].u, d = deg[j], tj = own_cut[j];
                        // Near its own cut a line is d + s·(t − tⱼ), exactly d at the cut: u + s·t
                        // would cancel there, and with d = 1e-12 a clipped side came out 1e-4
                        // relative below d, which ended the maximal plateau at the wrong vertex.
                        const auto at = [&](double t) { return std::isnan(tj) ? u + s * t : d + s * (t - tj); };
                        const double ya = c == 0 ? u : at(t0);
                        const double yb = c + 2 == n_cuts ? raw[j].v : at(t1);
                        lines[j] = {std::min(d, ya), std::min(d, yb)};
                    }
                    if (!envelope(xa, xb, lines.data(), m, piece)) return false;
                }
            }
        }
        a = b;
    }
}


/// A run of terms (in the order of their first vertex) whose supports overlap, joined by
/// overlaps of positive width; supports of different clusters are disjoint or touch.
struct Cluster {
    std::uint32_t begin, end;
    double area2;
};

/// Sums of ACT(d, v) over one term's support. (Returned, not accumulated into a reference, so
/// that the caller's running sums stay in registers.)
Sums term_sums(const Input& t, TNorm act) noexcept {
    const Vertex* v = t.vertices;
    const std::uint32_t n = t.count;
    Sums s;
    if (act == TNorm::product) {
        for (std::uint32_t k = 0; k + 1 < n; ++k)
            if (v[k + 1].x > v[k].x) s.piece(v[k].x, v[k].y, v[k + 1].x, v[k + 1].y);
        s.area2 *= t.degree;
        s.moment6 *= t.degree;
        return s;
    }
    const double d = t.degree;
    for (std::uint32_t k = 0; k + 1 < n; ++k)
        if (v[k + 1].x > v[k].x) s.clipped(v[k].x, v[k].y, v[k + 1].x, v[k + 1].y, d);
    return s;
}

/// min(cap, line 1, line 2) on [x0, x1], the lines given by their end values.
void lower_sums(double x0, double x1, double u1, double v1, double u2, double v2, double cap, Sums& s) noexcept {
    const double du = u1 - u2, dv = v1 - v2;
    if (du <= 0.0 && dv <= 0.0) {
        s.clipped(x0, u1, x1, v1, cap);
    } else if (du >= 0.0 && dv >= 0.0) {
        s.clipped(x0, u2, x1, v2, cap);
    } else {
        // The lines cross strictly inside.
        const double t = du / (du - dv);
        const double xc = std::clamp(x0 + t * (x1 - x0), x0, x1);
        const double yc = u1 + t * (v1 - u1);
        if (du < 0.0) {
            s.clipped(x0, u1, xc, yc, cap);
            s.clipped(xc, yc, x1, v2, cap);
        } else {
            s.clipped(x0, u2, xc, yc, cap);
            s.clipped(xc, yc, x1, v1, cap);
        }
    }
}

/// Index of the segment of a vertex list that holds (x, x + ε): v[k].x ≤ x < v[k + 1].x.
/// x must lie before the last vertex.
std::uint32_t segment_at(const Vertex* v, double x) noexcept {
    std::uint32_t k = 0;
    while (v[k + 1].x <= x) ++k;
    return k;
}

/// The value at x of the segment p–q (p.x ≤ x ≤ q.x, p.x < q.x), exact at its ends.
double on_segment(const Vertex& p, const Vertex& q, double x) noexcept {
    if (x == p.x) return p.y;
    if (x == q.x) return q.y;
    return lerp(p.x, p.y, q.x, q.y, x);
}

/// Sums of min(ACT(dₐ, vₐ), ACT(d_b, v_b)) over [s, e], inside both supports (s < e).
Sums overlap_sums(const Input& a, const Input& b, double s, double e, TNorm act) noexcept {
    Sums out;
    const Vertex* va = a.vertices;
    const Vertex* vb = b.vertices;
    std::uint32_t ka = segment_at(va, s), kb = segment_at(vb, s);
    const bool product = act == TNorm::product;
    // Under MIN, min(min(dₐ, vₐ), min(d_b, v_b)) = min(min(dₐ, d_b), vₐ, v_b).
    const double cap = product ? inf : std::min(a.degree, b.degree);
    const double fa = product ? a.degree : 1.0, fb = product ? b.degree : 1.0;
    double x = s;
    for (;;) {
        const Vertex& pa = va[ka];
        const Vertex& qa = va[ka + 1];
        const Vertex& pb = vb[kb];
        const Vertex& qb = vb[kb + 1];
        const double xe = std::min({qa.x, qb.x, e});
        lower_sums(x, xe, fa * on_segment(pa, qa, x), fa * on_segment(pa, qa, xe), fb * on_segment(pb, qb, x),
                   fb * on_segment(pb, qb, xe), cap, out);
        if (!(xe < e)) return out;
        x = xe;
        while (va[ka + 1].x <= x) ++ka;
        while (vb[kb + 1].x <= x) ++kb;
    }
}

/// Whether the vertex list is a Tent (2 to 4 vertices; lists are 0 outside their first and last
/// vertex, so a first or last value > 0 is a vertical edge there).
[[gnu::always_inline]] inline bool tent_of(const Vertex* v, std::uint32_t count, Tent& out) noexcept {
    if (count == 3) {
        // The common case first: a triangle, or a trapezoid with a vertical edge at the range's end.
        if (v[0].y == 0.0 && v[2].y == 0.0) out = {v[0].x, v[1].x, v[1].x, v[2].x, v[1].y};
        else if (v[2].y == 0.0 && v[0].y == v[1].y) out = {v[0].x, v[0].x, v[1].x, v[2].x, v[0].y};
        else if (v[0].y == 0.0 && v[1].y == v[2].y) out = {v[0].x, v[1].x, v[2].x, v[2].x, v[1].y};
        else return false;
    } else if (count == 2) {
        if (v[1].y == 0.0) out = {v[0].x, v[0].x, v[0].x, v[1].x, v[0].y};
        else if (v[0].y == 0.0) out = {v[0].x, v[1].x, v[1].x, v[1].x, v[1].y};
        else if (v[0].y == v[1].y) out = {v[0].x, v[0].x, v[1].x, v[1].x, v[0].y};
        else return false;
    } else if (count == 4 && v[0].y == 0.0 && v[3].y == 0.0 && v[1].y == v[2].y) {
        out = {v[0].x, v[1].x, v[2].x, v[3].x, v[1].y};
    } else {
        return false;
    }
    return out.h > 0.0;
}

/// ACT(degree, T) of a Tent.
[[gnu::always_inline]] inline void tent_sums(const Tent& t, double degree, TNorm act, Sums& s) noexcept {
    const double w = t.d - t.a, alpha = t.b - t.a, beta = t.d - t.c;
    if (act == TNorm::product) trapezoid_sums(t.a, w, alpha, beta, degree * t.h, 1.0, s);
    else trapezoid_sums(t.a, w, alpha, beta, t.h, std::min(1.0, degree / t.h), s);
}

/// ∫μ and ∫xμ (as Sums) when no three supports overlap (the usual fuzzy partition): then
/// μ = MAX(f, g) = f + g − MIN(f, g) wherever two terms are non-zero, so
///   ∫μ = Σᵢ ∫ACT(dᵢ, vᵢ) − Σ over overlapping pairs ∫ MIN(ACT(dᵢ, vᵢ), ACT(dⱼ, vⱼ)),
/// each term in closed form over its own vertices and each overlap over the merged vertices of
/// its two terms. Sorts `terms` by their first vertex. Returns false (and the caller runs the
/// sweep) when three supports overlap somewhere or there are more than max_lines terms.
/// `clusters` (max_lines entries, may be null) receives the runs of overlapping terms.
template <bool with_clusters>
[[gnu::always_inline]] inline bool partition_sums(std::span<Input> terms, TNorm act, Sums& total, Cluster* clusters,
                    std::size_t& n_clusters) noexcept {
    const std::size_t n = terms.size();
    if (n > max_lines) return false;
    for (std::size_t i = 1; i < n; ++i) {
        if (!(terms[i].vertices[0].x < terms[i - 1].vertices[0].x)) continue;
        const Input t = terms[i];
        std::size_t j = i;
        for (; j > 0 && t.vertices[0].x < terms[j - 1].vertices[0].x; --j) terms[j] = terms[j - 1];
        terms[j] = t;
    }
    // The largest and second largest support ends so far, and the term with the largest.
    double end1 = -inf, end2 = -inf;
    std::size_t i1 = 0;
    Tent tent1{}; // of terms[i1] when is_tent1
    bool is_tent1 = false;
    Sums sums, over;
    n_clusters = 0;
    double cluster_start = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const Input& t = terms[k];
        const double s = t.vertices[0].x, e = t.vertices[t.count - 1].x;
        if (!(e > s)) continue; // zero width, no area
        if (s < end2) return false;
        const Form* form = t.form;
        Tent tent{};
        const bool is_tent = form ? (tent = form->tent).h > 0.0 : tent_of(t.vertices, t.count, tent);
        if (s < end1) {
            if (!(is_tent && is_tent1 && tent_overlap(tent1, terms[i1].degree, tent, t.degree, act, over))) {
                const Sums o = overlap_sums(terms[i1], t, s, std::min(e, end1), act);
                over.area2 += o.area2;
                over.moment6 += o.moment6;
            }
        } else if (with_clusters) {
            if (n_clusters > 0) clusters[n_clusters - 1].area2 = (sums.area2 - over.area2) - cluster_start;
            cluster_start = sums.area2 - over.area2;
            clusters[n_clusters++] = {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k), 0.0};
        }
        if (with_clusters) clusters[n_clusters - 1].end = static_cast<std::uint32_t>(k + 1);
        if (form && is_tent) form_sums(*form, t.degree, act, sums);
        else if (is_tent) tent_sums(tent, t.degree, act, sums);
        else {
            const Sums o = term_sums(t, act);
            sums.area2 += o.area2;
            sums.moment6 += o.moment6;
        }
        if (e > end1) {
            end2 = end1;
            end1 = e;
            i1 = k;
            tent1 = tent;
            is_tent1 = is_tent;
        } else if (e > end2) {
            end2 = e;
        }
    }
    if (with_clusters && n_clusters > 0) clusters[n_clusters - 1].area2 = (sums.area2 - over.area2) - cluster_start;
    total.area2 = sums.area2 - over.area2;
    total.moment6 = sums.moment6 - over.moment6;
    return true;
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

Form form_of(const Vertex* vertices, std::uint32_t count) noexcept {
    Form f{};
    Tent t{};
    if (!tent_of(vertices, count, t)) return f;
    // trapezoid_sums() as polynomials in q.
    const double w = t.d - t.a, alpha = t.b - t.a, beta = t.d - t.c;
    f.tent = t;
    f.inv_h = 1.0 / t.h;
    f.area1 = 2.0 * t.h * w;
    f.area2 = -t.h * (alpha + beta);
    f.moment1 = 3.0 * t.a * f.area1 + 3.0 * t.h * w * w;
    f.moment2 = 3.0 * t.a * f.area2 - 3.0 * t.h * w * beta;
    f.moment3 = t.h * (beta - alpha) * (beta + alpha);
    return f;
}

bool partition_of(std::span<const Input> terms, std::span<std::uint8_t> overlaps_previous) noexcept {
    const std::size_t n = terms.size();
    if (n > max_lines || overlaps_previous.size() != n) return false;
    const auto start = [&](std::size_t k) { return terms[k].vertices[0].x; };
    const auto end = [&](std::size_t k) { return terms[k].vertices[terms[k].count - 1].x; };
    for (std::size_t k = 0; k < n; ++k) {
        // partition_sums() takes a form with a Tent and skips a term of zero width.
        if (terms[k].form == nullptr || !(terms[k].form->tent.h > 0.0) || !(end(k) > start(k))) return false;
        overlaps_previous[k] = 0;
        if (k == 0) continue;
        if (!(start(k) >= start(k - 1))) return false;
        // Apart from its neighbour, every earlier support ends at or before this one starts.
        for (std::size_t i = 0; i + 1 < k; ++i)
            if (start(k) < end(i)) return false;
        if (start(k) < end(k - 1)) {
            // tent_overlap()'s placement: the earlier one falls where the later one rises.
            const Tent& a = terms[k - 1].form->tent;
            const Tent& b = terms[k].form->tent;
            if (!(a.c <= b.a && a.d <= b.b)) return false;
            overlaps_previous[k] = 1;
        }
    }
    return true;
}

bool applies(Defuzzifier defuzzifier, TNorm activation, SNorm accumulation) noexcept {
    return accumulation == SNorm::maximum && (activation == TNorm::minimum || activation == TNorm::product) &&
           (defuzzifier == Defuzzifier::centroid || defuzzifier == Defuzzifier::bisector || of_maximum(defuzzifier));
}

namespace {

[[gnu::noinline]] double defuzzify_swept(Defuzzifier defuzzifier, std::span<Input> terms, TNorm activation, DefuzzifyReport* report,
                       bool* overflow) noexcept {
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
        if (terms.size() <= max_lines) {
            // Only the terms that reach the maximum matter: one whose own maximum is below the
            // aggregate's by more than the tracker's tolerance (1e-12 relative) never brings an
            // event into it, with or without its pieces. Zero-width terms are not seen at all.
            std::array<double, max_lines> top;
            double best = 0.0;
            for (std::size_t k = 0; k < terms.size(); ++k) {
                const Vertex* v = terms[k].vertices;
                const std::uint32_t n = terms[k].count;
                const Form* form = terms[k].form;
                // The largest one-sided limit: a vertex counts at the end of a segment that is not
                // vertical. For a Tent of positive width that is its height (every vertex is 0 or h,
                // and some h ends a segment that is not vertical).
                double peak = 0.0;
                if (form != nullptr && form->tent.h > 0.0 && form->tent.d > form->tent.a) {
                    peak = form->tent.h;
                } else {
                    for (std::uint32_t i = 0; i < n; ++i)
                        if ((i > 0 && v[i - 1].x < v[i].x) || (i + 1 < n && v[i + 1].x > v[i].x)) peak = std::max(peak, v[i].y);
                }
                const double d = terms[k].degree;
                top[k] = activation == TNorm::product ? d * peak : std::min(d, peak);
                best = std::max(best, top[k]);
            }
            std::size_t kept = 0;
            for (std::size_t k = 0; k < terms.size(); ++k) {
                if (!(top[k] >= best * (1.0 - 1e-9))) continue;
                std::swap(terms[kept], terms[k]);
                ++kept;
            }
            terms = terms.first(kept);
            Tent t{};
            if (kept == 1 && best > 0.0 &&
                (terms[0].form != nullptr ? (t = terms[0].form->tent).h > 0.0
                                          : tent_of(terms[0].vertices, terms[0].count, t))) {
                // One term holds the maximum: its plateau, cut at the degree under MIN.
                double l = t.b, r = t.c;
                if (activation == TNorm::minimum && terms[0].degree < t.h) {
                    const double q = terms[0].degree / t.h;
                    l = t.a + (t.b - t.a) * q;
                    r = t.d - (t.d - t.c) * q;
                }
                if (overflow) *overflow = false;
                if (report) report->pieces = 1;
                if (defuzzifier == Defuzzifier::smallest_of_maximum) return l;
                if (defuzzifier == Defuzzifier::largest_of_maximum) return r;
                return 0.5 * (l + r);
            }
        }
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
    std::array<Cluster, max_lines> clusters;
    std::size_t n_clusters = 0;
    Sums sums;
    const bool bisector = defuzzifier == Defuzzifier::bisector;
    if (!(bisector ? partition_sums<true>(terms, activation, sums, clusters.data(), n_clusters)
                   : partition_sums<false>(terms, activation, sums, nullptr, n_clusters))) {
        // Three supports overlap somewhere: the sweep.
        const bool complete = sweep(terms, activation, add, over);
        if (overflow) *overflow = over;
        if (!complete) return nan;
        if (report) {
            report->area = total.area;
            report->pieces = total.pieces;
        }
        if (!(total.area > 0.0)) return nan;
        if (defuzzifier == Defuzzifier::centroid) return total.moment / total.area;
        if (!bisector) return nan;
        n_clusters = 1;
        clusters[0] = {0, static_cast<std::uint32_t>(terms.size()), 2.0 * total.area};
    } else {
        if (overflow) *overflow = false;
        total.area = 0.5 * sums.area2;
        if (report) {
            report->area = total.area;
            report->pieces = static_cast<std::uint32_t>(terms.size());
        }
        if (!(total.area > 0.0)) return nan;
        if (defuzzifier == Defuzzifier::centroid) return sums.moment6 / (3.0 * sums.area2);
        if (!bisector) return nan;
    }

    // Bisector: the cluster holding half the area, its piece holding half, then μ(xa + s) = ya + βs with
    // ∫₀ˢ = ya·s + βs²/2 = target.
    const double half = 0.5 * total.area;
    double cumulative = 0.0, result = nan;
    std::size_t c = 0;
    while (c + 1 < n_clusters && cumulative + 0.5 * clusters[c].area2 < half) cumulative += 0.5 * clusters[c++].area2;
    const std::span<Input> cluster = terms.subspan(clusters[c].begin, clusters[c].end - clusters[c].begin);
    auto find = [&](double xa, double ya, double xb, double yb) {
        const double h = xb - xa;
        const double area = 0.5 * h * (ya + yb);
        if (cumulative + area < half) {
            cumulative += area;
            return true;
        }
        // In units of the piece's larger end value, so that ya² cannot underflow (degrees of 1e-300).
        const double scale = std::max(ya, yb);
        if (!(scale > 0.0)) {
            result = xa;
            return false;
        }
        const double target = (half - cumulative) / scale;
        const double y0 = ya / scale;
        const double beta = (yb / scale - y0) / h;
        const double disc = std::max(0.0, y0 * y0 + 2.0 * beta * target);
        const double den = y0 + std::sqrt(disc);
        result = den > 0.0 ? xa + 2.0 * target / den : xa;
        result = std::clamp(result, xa, xb);
        return false;
    };
    (void)sweep(cluster, activation, find, over);
    if (std::isnan(result)) {
        // Rounding left the running sum a hair below half: the bisector is the end of the cluster's last piece.
        double last = nan;
        auto end = [&](double, double, double xb, double) { last = xb; return true; };
        (void)sweep(cluster, activation, end, over);
        result = last;
    }
    return result;
}

} // namespace

double defuzzify(Defuzzifier defuzzifier, std::span<Input> terms, TNorm activation, DefuzzifyReport* report,
                 bool* overflow) noexcept {
    if (report) *report = {};
    if (defuzzifier == Defuzzifier::centroid && terms.size() == 1) {
        // One active term, most calls on a fuzzy partition (70 % on the AUV pitch controller).
        const Input& only = terms[0];
        Tent t{};
        if (only.form ? (t = only.form->tent).h > 0.0 : tent_of(only.vertices, only.count, t)) {
            Sums sums;
            if (only.form) form_sums(*only.form, only.degree, activation, sums);
            else tent_sums(t, only.degree, activation, sums);
            if (overflow) *overflow = false;
            if (report) {
                report->area = 0.5 * sums.area2;
                report->pieces = 1;
            }
            return sums.area2 > 0.0 ? sums.moment6 / (3.0 * sums.area2) : nan;
        }
    }
    if (defuzzifier == Defuzzifier::centroid && !terms.empty()) {
        // The common case, kept short.
        Sums sums;
        std::size_t n_clusters = 0;
        if (partition_sums<false>(terms, activation, sums, nullptr, n_clusters)) {
            if (overflow) *overflow = false;
            if (report) {
                report->area = 0.5 * sums.area2;
                report->pieces = static_cast<std::uint32_t>(terms.size());
            }
            return sums.area2 > 0.0 ? sums.moment6 / (3.0 * sums.area2) : nan;
        }
    }
    return defuzzify_swept(defuzzifier, terms, activation, report, overflow);
}

std::optional<double> try_defuzzify(Defuzzifier defuzzifier, std::span<const Activated> terms,
                                    const Aggregation& agg, DefuzzifyReport* report) noexcept {
    if (agg.resolution != 0 || !agg.fast_paths) return std::nullopt;
    if (!applies(defuzzifier, agg.activation, agg.accumulation)) return std::nullopt;
    if (!finite(agg.low) || !finite(agg.high) || !(agg.high > agg.low)) return std::nullopt;
    // A curved activated term rules it out: decided before the arrays below are set up (their
    // Inputs' initialisers cost more than the test).
    for (const Activated& t : terms)
        if (t.degree > 0.0 && vertex_capacity(*t.shape) == 0 && !std::holds_alternative<model::Singleton>(*t.shape) &&
            !std::holds_alternative<model::Singletons>(*t.shape) && !std::holds_alternative<model::Linear>(*t.shape))
            return std::nullopt;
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
