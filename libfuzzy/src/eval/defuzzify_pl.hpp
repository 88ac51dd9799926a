// SPDX-License-Identifier: MIT
#pragma once

// The exact defuzzifier specialised for the common Mamdani case: MAX accumulation, MIN or PROD
// activation, every activated term piecewise linear; centroid, bisector, or mean, smallest or
// largest of maximum. Each term is a list of vertices over the output range (built once, at
// compile time for a compiled engine). When no three active supports overlap (a fuzzy
// partition), ∫μ and ∫xμ are the terms' moments minus their pairwise overlaps', each in closed
// form (a trapezoid or triangle cut at its degree; the triangle where two neighbours overlap).
// Otherwise the evaluation sweeps the vertices of the active terms in increasing x, splits each
// elementary interval at the clip crossings (MIN), follows the upper envelope of the lines
// there, and adds up the closed-form moments of the linear pieces. No root finding, no
// quadrature. For the maxima the same pieces feed the general path's conventions for the
// maximal set (tolerance, first plateau, measure zero), after dropping the terms that cannot
// reach the maximum. The general breakpoint sweep in defuzzify.cpp computes the same numbers for
// everything else (and for these cases too when asked: Aggregation::fast_paths = false).

#include "eval/defuzzify.hpp"

#include <fuzzy/model/membership.hpp>
#include <fuzzy/model/operators.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

namespace fuzzy::eval::pl {

/// A vertex of height·μ. Between consecutive vertices μ is linear; two vertices with the same x
/// are a jump. A vertex list is 0 outside [first x, last x] and lies inside the output range.
struct Vertex {
    double x;
    double y;
};

/// Vertices build() may write for this shape: its own plus the two range ends (0 when it is not
/// piecewise linear).
[[nodiscard]] std::size_t vertex_capacity(const model::Membership& m) noexcept;

/// Writes height·μ on [low, high] as vertices into `out` (vertex_capacity(m) entries), trimmed
/// to where it is not 0. Returns the count (0: the term is 0 on the range),
/// or nullopt when the shape is not piecewise linear, its parameters are not finite or not in
/// order, or the height is negative or not finite: such terms need the general path.
[[nodiscard]] std::optional<std::size_t> build(const model::Membership& m, double height, double low, double high,
                                               Vertex* out) noexcept;

/// A vertex list that is a trapezoid: 0 at a, rising to h at b, h on [b, c], falling to 0 at d
/// (a = b or c = d: a vertical edge; b = c: a triangle). The usual output term.
struct Tent {
    double a, b, c, d, h;
};

/// What defuzzify() otherwise works out from a term's vertices on every call, computed once by
/// form_of(). For a Tent, with q the fraction of its height that is kept (q = min(1, degree/h)
/// under MIN; 1 under PROD, where the sums are multiplied by the degree):
///   2∫μ = q(area1 + q·area2),  6∫xμ = q(moment1 + q(moment2 + q·moment3)).
struct Form {
    Tent tent; ///< tent.h = 0: not a Tent, defuzzify() uses the vertices
    double inv_h;
    double area1, area2, moment1, moment2, moment3;
};

/// Twice ∫μ and six times ∫xμ of linear pieces (the factors 1/2 and 1/6 are applied once, at
/// the end): for μ linear on [xa, xb], h = xb − xa,
///   2∫μ = h(ya + yb),  6∫xμ = h(xa(2ya + yb) + xb(ya + 2yb)) = h((xa + xb)(ya + yb) + xa·ya + xb·yb).
struct Sums {
    double area2 = 0.0;
    double moment6 = 0.0;

    void piece(double xa, double ya, double xb, double yb) noexcept {
        const double h = xb - xa, sy = ya + yb;
        area2 += h * sy;
        moment6 += h * ((xa + xb) * sy + xa * ya + xb * yb);
    }
    void flat(double xa, double xb, double y) noexcept {
        const double hy = (xb - xa) * y;
        area2 += 2.0 * hy;
        moment6 += 3.0 * hy * (xa + xb);
    }
    /// min(d, μ) for μ linear from (xa, ya) to (xb, yb).
    void clipped(double xa, double ya, double xb, double yb, double d) noexcept {
        if (ya <= d && yb <= d) {
            piece(xa, ya, xb, yb);
        } else if (ya >= d && yb >= d) {
            flat(xa, xb, d);
        } else {
            // One crossing, strictly inside: ya ≠ yb. A vertical piece (xa = xb) gives x = xa.
            const double x = std::clamp(xa + (d - ya) * ((xb - xa) / (yb - ya)), xa, xb);
            if (ya < d) {
                piece(xa, ya, x, d);
                flat(x, xb, d);
            } else {
                flat(xa, x, d);
                piece(x, d, xb, yb);
            }
        }
    }
};

/// Sums of min(q·h, T(x)) for the trapezoid T with feet a and a + w, sides of widths α (rising)
/// and β (falling), height h, cut at the fraction q ∈ (0, 1] of its height. With u = y/h the
/// cut region is the strips a + αu ≤ x ≤ a + w − βu for 0 ≤ u ≤ q, so
///   ∫μ  = h·q·(w − q(α + β)/2),
///   ∫xμ = a∫μ + (h/2)·q·(w² − wβq + (β² − α²)q²/3);
/// q = 1 is the whole trapezoid. No difference of nearly equal areas: exact for tiny q too.
[[gnu::always_inline]] inline void trapezoid_sums(double a, double w, double alpha, double beta, double h, double q, Sums& s) noexcept {
    const double hq = h * q;
    const double area2 = hq * ((w + w) - q * (alpha + beta));
    s.area2 += area2;
    s.moment6 += 3.0 * a * area2 + hq * (3.0 * w * (w - beta * q) + (beta - alpha) * (beta + alpha) * (q * q));
}

/// ACT(degree, T) of a Tent from its Form.
[[gnu::always_inline]] inline void form_sums(const Form& f, double degree, model::TNorm act, Sums& s) noexcept {
    if (act == model::TNorm::product) {
        s.area2 += degree * (f.area1 + f.area2);
        s.moment6 += degree * (f.moment1 + (f.moment2 + f.moment3));
        return;
    }
    const double q = std::min(1.0, degree * f.inv_h);
    s.area2 += q * (f.area1 + q * f.area2);
    s.moment6 += q * (f.moment1 + q * (f.moment2 + q * f.moment3));
}

/// The overlap of two Tents of a fuzzy partition: the earlier one (i) only falls and the later
/// one (j) only rises on it (cᵢ ≤ aⱼ < dᵢ ≤ bⱼ). There MIN(fᵢ, fⱼ) is a triangle on [aⱼ, dᵢ]
/// whose apex is where the two lines cross; under MIN it is cut at min(dᵢ, dⱼ) as well. Returns
/// false when the two are not placed so.
[[gnu::always_inline]] inline bool tent_overlap(const Tent& i, double di, const Tent& j, double dj, model::TNorm act, Sums& s) noexcept {
    if (!(i.c <= j.a && i.d <= j.b)) return false;
    const double w = i.d - j.a;
    // The falling line of i at aⱼ and the rising line of j at dᵢ (each exact when on a vertex).
    double p = i.h * ((i.d - j.a) / (i.d - i.c));
    double q = j.h * ((i.d - j.a) / (j.b - j.a));
    if (act == model::TNorm::product) {
        p *= di;
        q *= dj;
    }
    const double t = p / (p + q);
    const double alpha = t * w;
    const double apex = p * (1.0 - t);
    if (!(apex > 0.0)) return true;
    const double cut = act == model::TNorm::product ? 1.0 : std::min(1.0, std::min(di, dj) / apex);
    trapezoid_sums(j.a, w, alpha, w - alpha, apex, cut, s);
    return true;
}

/// The Form of a vertex list written by build(). Meant for compile time: keep one per term next
/// to its vertices and pass it in Input::form.
[[nodiscard]] Form form_of(const Vertex* vertices, std::uint32_t count) noexcept;

/// One active term for defuzzify(): its vertices and the degree it was activated with (> 0).
/// `cursor` is working state of the sweep.
struct Input {
    const Vertex* vertices;
    std::uint32_t count;
    std::uint32_t cursor;
    double degree;
    /// Optional: form_of(vertices, count), kept with the vertices. Null: defuzzify() recognises
    /// the shape on each call (the same numbers, to rounding).
    const Form* form = nullptr;
};

/// The centroid of MAX_i ACT(dᵢ, Tᵢ) over Tents of a partition known at compile time
/// (partition_of), fed one by one in their order: defuzzify()'s value for those terms as Inputs
/// with their Forms, bit for bit (the same sums, added in the same order), without the Input
/// list, the sort and the checks.
struct Partition {
    Sums sums, over;

    /// The next active term (degree > 0).
    void add(const Form& f, double degree, model::TNorm act) noexcept { form_sums(f, degree, act, sums); }
    /// Before add(f, degree): the term overlaps the active term before it, `previous`.
    void add_overlap(const Form& previous, double previous_degree, const Form& f, double degree, model::TNorm act) noexcept {
        (void)tent_overlap(previous.tent, previous_degree, f.tent, degree, act, over);
    }
    /// NaN when the area is 0.
    [[nodiscard]] double centroid() const noexcept {
        const double area2 = sums.area2 - over.area2;
        const double moment6 = sums.moment6 - over.moment6;
        return area2 > 0.0 ? moment6 / (3.0 * area2) : std::numeric_limits<double>::quiet_NaN();
    }
};

/// Whether Partition gives defuzzify()'s centroid for every non-empty subset of `terms` (each
/// with its Form; the degrees are not read), taken in this order: at most max_lines terms, each
/// a Tent of positive width, first vertices non-decreasing (defuzzify()'s sort keeps the order),
/// each support overlapping only those of its neighbours in the list (so no three overlap, and a
/// term overlaps the active term before it only when that is its neighbour), and each
/// overlapping pair as tent_overlap() takes it. overlaps_previous[k] (terms.size() entries; k ≥
/// 1): whether term k overlaps term k − 1.
[[nodiscard]] bool partition_of(std::span<const Input> terms, std::span<std::uint8_t> overlaps_previous) noexcept;

/// Whether defuzzify() below handles this aggregation.
[[nodiscard]] bool applies(model::Defuzzifier defuzzifier, model::TNorm activation, model::SNorm accumulation) noexcept;

/// Centroid, bisector, or mean / smallest / largest of maximum of μ(x) = MAX_i ACT(degreeᵢ, vᵢ(x)),
/// ACT = MIN or PROD, from the terms' vertices, exactly (to rounding). NaN when the area (for
/// the maxima: the maximum) is 0. `terms` is modified: reordered (sorted by first vertex; for
/// the maxima, the terms that reach the maximum first) and its cursors used.
/// Allocation-free; at most max_lines terms may be non-zero at any one x (more: NaN, and
/// `overflow` set when given).
[[nodiscard]] double defuzzify(model::Defuzzifier defuzzifier, std::span<Input> terms, model::TNorm activation,
                               DefuzzifyReport* report = nullptr, bool* overflow = nullptr) noexcept;

inline constexpr std::size_t max_lines = 64;

/// The entry from eval::defuzzify(): the value when the fast path applies to these arguments
/// (exact mode, fast_paths on, applies(), every active term buildable and few enough), else
/// nullopt and the caller runs the general path. Builds the vertex lists on the stack.
[[nodiscard]] std::optional<double> try_defuzzify(model::Defuzzifier defuzzifier, std::span<const Activated> terms,
                                                  const Aggregation& aggregation, DefuzzifyReport* report) noexcept;

} // namespace fuzzy::eval::pl
