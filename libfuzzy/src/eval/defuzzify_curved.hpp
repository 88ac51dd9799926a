// SPDX-License-Identifier: MIT
#pragma once

// The exact centroid and bisector of outputs with curved terms: under MAX (MIN or PROD
// activation) integrated term by term on the pieces of the upper envelope, under ASUM/SUM of
// Gaussians as sums of products of Gaussians, and under ESUM or the other sums (MIN, PROD, EPROD,
// HPROD) as one smooth aggregate per piece (docs/numerics.md, "Curved terms"). defuzzify() tries
// it first; everything it does not cover goes to the general breakpoint method.

#include "eval/defuzzify.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fuzzy::eval {

/// What the curved fast path computes for an output's terms without the degrees, once per
/// compiled output (prepare_curved()); immutable afterwards, shared by every evaluation.
struct CurvedOutput {
    /// A term's own breakpoints low = x₀ < … < x_{n−1} = high (between them it is monotonic) at
    /// own_x[begin …], and μ just inside the ends of own interval i (1e-12 of its length in) at
    /// own_mu_l[begin + i] and own_mu_r[begin + i]. n = 0: not prepared (a shape the fast path
    /// does not know, or NaN there).
    /// Also the term's classification for the fast path, as the evaluation would find it from
    /// the shape (known false: found on each call): its kind, whether it is curved, a Bell's
    /// whole 2·slope.
    struct Own {
        std::uint32_t begin = 0, n = 0;
        bool known = false, curved = false;
        std::uint8_t kind = 0, bell_power = 0;
        /// the smallest and the largest of own_mu_l and own_mu_r over its own intervals
        double mu_min = 0.0, mu_max = 0.0;
    };
    double low = 0.0, high = 0.0; ///< the range it was prepared for (others: not used)
    std::vector<Own> own;         ///< by term index (Activated::term)
    std::vector<double> own_x, own_mu_l, own_mu_r;
    /// Sums of Gaussians (ASUM, SUM or global NSUM under MIN or PROD, every term a Gaussian, at
    /// most 8 terms): per subset of the terms (bit i: term i; entry 0 unused) the product of their
    /// Gaussians e^{−αᵢ(x − mᵢ)²} as the closed form makes it (exponent e, c = eᵉ, precision A, mean
    /// M, √A, its area and moment factors), and erfc(|z|) and e^{−z²} at low and high, z = √A·(x − M),
    /// which depend neither on the degrees nor on the heights (entry 2ⁱ has term i's α = 1/(2σ²)
    /// and mean). Empty: not prepared.
    struct GaussProduct {
        double e, c, a, m, r, area, first;
        double erfc_low, exp_low, erfc_high, exp_high;
    };
    std::vector<GaussProduct> gauss_products;
    /// Smooth sums without a clip (PROD, EPROD or HPROD under ESUM, ASUM, SUM or global NSUM): the
    /// own breakpoints of all terms together at sums_mu[0 … sums_n_breaks − 1], then on each
    /// interval between them μ of every term at the nodes of the 20- and 14-point Gauss–Legendre
    /// rules, sums_mu[sums_n_breaks + (interval·terms + term)·34 + node] (20-point nodes first).
    /// Empty: not prepared. (One vector: the compiled output stays the size it was.)
    std::vector<double> sums_mu;
    std::uint32_t sums_n_breaks = 0;
    /// Bells of a whole 2·slope p = bell_power in [2, 64] (that of the first such term): the
    /// antiderivatives F(t) = ∫₀ᵗ ds/(1 + sᵖ) and G(t) = ∫₀ᵗ s ds/(1 + sᵖ) on [0, bell_end]
    /// (bell_endᵖ ≥ 16), in panels of width bell_panel: per panel F and G at its start, then the
    /// Chebyshev coefficients of F − F(start) and G − G(start) interleaved (bell_coefficients
    /// pairs). Then, for p ≥ 3, the tails R(t) = ∫ₜ^∞ ds/(1 + sᵖ) and Q(t) = ∫ₜ^∞ s ds/(1 + sᵖ) on
    /// [bell_end, T₂] (T₂ᵖ ≥ 2²⁴, or 96 panels; the series above) in panels of the same width, their
    /// coefficients interleaved. bell_table starts with the counts of both kinds of panels, T₂, and
    /// R and Q at bell_end (bell_header doubles). bell_power 0: not prepared.
    static constexpr std::size_t bell_coefficients = 17, bell_header = 5;
    unsigned bell_power = 0;
    double bell_panel = 0.0, bell_end = 0.0;
    std::vector<double> bell_table;
};

/// Prepares an output's terms for the curved fast path: `shapes` by term index (null: not
/// prepared, e.g. a shape with parameters bound at run time), `aggregation` the output's
/// operators and range (its `curved` is ignored). Allocates; call it at compile time.
[[nodiscard]] CurvedOutput prepare_curved(model::Defuzzifier defuzzifier,
                                          std::span<const model::Membership* const> shapes,
                                          const Aggregation& aggregation);

} // namespace fuzzy::eval

namespace fuzzy::eval::detail {

/// Defuzzifies as defuzzify() does when the fast path applies: centroid or bisector, resolution
/// 0, only shapes it knows, and either accumulation MAX with activation MIN or PROD and at least
/// one curved activated term, or ASUM/SUM/global NSUM of Gaussians under MIN or PROD, or ESUM,
/// ASUM, SUM or global NSUM under MIN, PROD, EPROD or HPROD (with a curved term, or EPROD, HPROD
/// or ESUM). Returns false, touching nothing but `report`, when it does not apply; then `result`
/// is unspecified. Allocation-free; uses no scratch.
[[nodiscard]] bool defuzzify_curved(model::Defuzzifier defuzzifier, std::span<const Activated> terms,
                                    const Aggregation& aggregation, DefuzzifyReport* report,
                                    double& result) noexcept;

} // namespace fuzzy::eval::detail
