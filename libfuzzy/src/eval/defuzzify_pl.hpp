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

#include <cstddef>
#include <cstdint>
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
