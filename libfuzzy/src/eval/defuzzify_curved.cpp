// SPDX-License-Identifier: MIT
#include "eval/defuzzify_curved.hpp"

#include "eval/fast_erfc.hpp"
#include "eval/fast_exp.hpp"
#include "eval/fast_log.hpp"
#include "eval/norms.hpp"
#include "eval/quadrature.hpp"
#include "eval/shapes.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>
#include <variant>
#include <vector>

// The upper envelope of MIN- or PROD-activated terms, piece by piece. Every term is monotonic
// between its own kinks (modes, vertices, joins); under MIN the points where it crosses its
// clip level are kinks too. Between consecutive kinks of all terms, each term is therefore a
// constant or one monotonic formula, and the envelope switches between terms only where two of
// them cross. Those crossings are found exactly (closed forms, or a bracketed root when at most
// one crossing is possible), and each piece integrates its one term: in closed form for
// constants, polynomials, Gaussians, Cosines, Spikes, Sigmoids, Concaves and Bells of integer
// 2·slope, by adaptive Gauss–Kronrod otherwise. Where two terms could cross more than once and
// no closed form is known, the leader is resolved by bisection down to a grid of cells, stopped
// early where a Lipschitz bound certifies that it cannot change (docs/numerics.md).

namespace fuzzy::eval::detail {
namespace {

using model::Defuzzifier;
using model::SNorm;
using model::TNorm;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

constexpr std::size_t max_terms = 32;  // more activated terms: the general method
constexpr std::size_t max_own = 20;    // own breakpoints of a term, with the range ends
constexpr std::size_t max_breaks = max_terms * max_own;
constexpr std::size_t max_pieces = 256;
constexpr std::size_t max_cuts = 24;   // envelope switches inside one base interval

/// The x in [lo, hi] where area(x) = target, area increasing with derivative density(x) ≥ 0:
/// Newton's method from x, kept inside a shrinking bracket (bisection when a step leaves it),
/// until |area(x) − target| ≤ tolerance or the step is below rounding; at most 60 steps.
template <class Area, class Density>
double solve_area(const Area& area, const Density& density, double lo, double hi, double x, double target,
                  double tolerance) noexcept {
    for (int it = 0; it < 60; ++it) {
        const double phi = area(x) - target;
        if (std::abs(phi) <= tolerance) break;
        if (phi > 0.0) hi = x; else lo = x;
        const double f = density(x);
        double next = f > 0.0 ? x - phi / f : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 1e-15 * std::max(std::abs(x), 1.0)) return next;
        x = next;
    }
    return x;
}

enum class Kind : std::uint8_t {
    polynomial, // straight segments, or the quadratics of Pi, S and Z shapes
    gaussian, gauss2, gauss_product, bell, cosine, sigmoid, sigmoid_product, spike, concave,
    sigmoid_difference,
};

// No default member initialisers: Engine holds max_terms of them, and make_term() sets what a
// term reads before prepare() and the sweep set the rest.
struct Term {
    const model::Membership* shape;
    Kind kind;
    bool linear;         // straight segments between its kinks
    unsigned bell_power; // a Bell's 2·slope when that is an integer in [1, 64]
    double k;            // the activated value is min(clip, k·μ(x))
    double clip;
    // Own breakpoints px[0] = low < … < px[np − 1] = high, and on each own interval c the
    // activated values just inside its ends.
    std::array<double, max_own> px;
    std::array<double, max_own> in_l;
    std::array<double, max_own> in_r;
    std::size_t np;
    std::size_t cursor;
    // The own breakpoints and μ just inside them, when prepare_curved() computed them (own_n > 0).
    const double* own_x;
    const double* own_mu_l;
    const double* own_mu_r;
    std::size_t own_n;
    double own_min, own_max; // CurvedOutput::Own's mu_min and mu_max (when own_n > 0)
    // A Bell's prepared antiderivatives (CurvedOutput::bell_table) when its power has them, else null.
    const CurvedOutput* bell_table;
    // On the current base interval: activated values just inside its ends.
    double vl, vr;
    bool constant;
};

/// Shapes whose logarithm is concave between their kinks: straight segments and the quadratics
/// of Pi, S and Z shapes, Gaussians and their products, sigmoids and their products, Spike,
/// Cosine, and SigmoidDifference: where s₁ > s₂, with sᵢ = σ(aᵢ), aᵢ affine in x,
/// s₁ − s₂ = (e^{−a₂} − e^{−a₁})·σ(a₁)σ(a₂), so ln(s₁ − s₂) = −a₂ + ln(1 − e^{a₂ − a₁}) + ln σ(a₁) +
/// ln σ(a₂), each concave (ln(1 − eᵘ) for u < 0, ln σ), and likewise s₂ − s₁ where s₂ > s₁; its
/// kinks include where s₁ = s₂. (Concave, a hyperbola, is log-convex; a Bell is neither.)
[[nodiscard]] bool log_concave(Kind k) noexcept {
    return k == Kind::polynomial || k == Kind::gaussian || k == Kind::gauss2 || k == Kind::gauss_product ||
           k == Kind::sigmoid || k == Kind::sigmoid_product || k == Kind::spike || k == Kind::cosine ||
           k == Kind::sigmoid_difference;
}

/// tⁿ by squaring (n ≥ 1), as the pointwise Bell takes it.
using shapes::whole_power;

/// fast_exp for mu() and sigmoid_pair(), out of line: with their calls inline GCC stops inlining
/// fast_exp into the Gaussian sums' loops (mamdani_tip_calculator 11 841 -> 12 184 instructions).
[[gnu::noinline]] double exp_of(double x) noexcept { return fast_exp(x); }

/// μ of a term by its kind, the formulas of shapes::evaluate() inline, without the variant's
/// dispatch: the envelope evaluates memberships at every end, crossing and sample (on AllTerms
/// about 170 per evaluation before round 8 of performance.md). The exponentials of sigmoids and
/// Spikes are fast_exp (within 1 ulp of std::exp), so those may differ from shapes::evaluate() by
/// an ulp; the other kinds are the same operations, so the same bits.
[[nodiscard]] double mu(const Term& t, double x) noexcept {
    switch (t.kind) {
    case Kind::gaussian: {
        const auto& g = *std::get_if<model::Gaussian>(t.shape);
        return shapes::gauss(x, g.mean, g.sd);
    }
    case Kind::bell: {
        if (t.bell_power == 0) break;
        // 1/(1 + |u|^{2s}) with 2s a small integer (MATLAB's usual slopes): squarings instead of
        // pow, equal to it within a few ulps
        const auto& b = *std::get_if<model::Bell>(t.shape);
        if (std::isnan(x)) return x;
        return 1.0 / (1.0 + whole_power(std::abs((x - b.center) / b.width), t.bell_power));
    }
    case Kind::sigmoid_difference: {
        // s₁ − s₂ as the integration of a piece takes it (Quadrature::single): where both
        // arguments are positive, as s̄₂ − s̄₁ of the mirrored sigmoids s̄ = 1 − s. The direct
        // difference of two sigmoids near 1 rounds to 0 over a whole neighbourhood of the point
        // where they are equal (about 1e-6 wide at slopes 12 and 17 with both at 1 − 5e-12), so
        // a clip crossing found with it can lie far from the true one, and the piece between them
        // was integrated unclipped (2.3e-22 for the area 1.6e-299 at degree 1e-300).
        const auto& s = *std::get_if<model::SigmoidDifference>(t.shape);
        const double a1 = s.rising * (x - s.left), a2 = s.falling * (x - s.right);
        const double d = a1 > 0.0 && a2 > 0.0 ? 1.0 / (1.0 + exp_of(a2)) - 1.0 / (1.0 + exp_of(a1))
                                              : 1.0 / (1.0 + exp_of(-a1)) - 1.0 / (1.0 + exp_of(-a2));
        return s.clamped ? std::max(0.0, d) : std::abs(d);
    }
    case Kind::sigmoid: { // classify() admits no zero slope
        const auto& s = *std::get_if<model::Sigmoid>(t.shape);
        return 1.0 / (1.0 + exp_of(-s.slope * (x - s.inflection)));
    }
    case Kind::sigmoid_product: {
        const auto& s = *std::get_if<model::SigmoidProduct>(t.shape);
        return 1.0 / (1.0 + exp_of(-s.rising * (x - s.left))) * (1.0 / (1.0 + exp_of(-s.falling * (x - s.right))));
    }
    case Kind::concave:
        if (std::isnan(x)) return x;
        return shapes::concave(*std::get_if<model::Concave>(t.shape), x);
    case Kind::spike: {
        // exp(−|10/w · (x − c)|), 1 at the centre (where 10/w may overflow)
        const auto& s = *std::get_if<model::Spike>(t.shape);
        if (x == s.center) return 1.0;
        return fast_exp_nonpositive(-std::abs(10.0 / s.width * (x - s.center)));
    }
    default: break;
    }
    return shapes::evaluate(*t.shape, x, {}, {});
}

[[nodiscard]] double value(const Term& t, double x) noexcept { return std::min(t.clip, t.k * mu(t, x)); }

/// μ of a SigmoidProduct or SigmoidDifference as mu() computes it (the same operations), with its
/// derivative in dm: (s₁s₂)' = s₁s₂(r₁(1 − s₁) + r₂(1 − s₂)) and (s₁ − s₂)' = r₁s₁(1 − s₁) −
/// r₂s₂(1 − s₂), each s(1 − s) = E/(1 + E)² from the exponential E = e^{±a} that gives s or 1 − s.
[[nodiscard]] double sigmoid_pair(const Term& t, double x, double& dm) noexcept {
    if (t.kind == Kind::sigmoid_product) {
        const auto& s = *std::get_if<model::SigmoidProduct>(t.shape);
        const double e1 = exp_of(-s.rising * (x - s.left)), e2 = exp_of(-s.falling * (x - s.right));
        const double s1 = 1.0 / (1.0 + e1), s2 = 1.0 / (1.0 + e2);
        const double m = s1 * s2;
        dm = m * (s.rising * e1 * s1 + s.falling * e2 * s2);
        return m;
    }
    const auto& s = *std::get_if<model::SigmoidDifference>(t.shape);
    const double a1 = s.rising * (x - s.left), a2 = s.falling * (x - s.right);
    const bool mirrored = a1 > 0.0 && a2 > 0.0;
    const double e1 = exp_of(mirrored ? a1 : -a1), e2 = exp_of(mirrored ? a2 : -a2);
    const double t1 = 1.0 / (1.0 + e1), t2 = 1.0 / (1.0 + e2);
    const double d = mirrored ? t2 - t1 : t1 - t2;
    const double slope = s.rising * e1 * t1 * t1 - s.falling * e2 * t2 * t2;
    if (s.clamped && d < 0.0) { dm = 0.0; return 0.0; }
    dm = d < 0.0 ? -slope : slope;
    return std::abs(d);
}

/// A root of s on [a, b] given s(a)·s(b) < 0: Illinois steps (exact in one step when s is
/// linear) inside a bracket that shrinks to rounding, with a bisection whenever a step fails to
/// halve it. The tolerance is on x only: a crossing of two tails, where both values are tiny,
/// is located as precisely as one at the top.
template <class S>
double find_root(S&& s, double a, double b, double fa, double fb, double ftol = 0.0) noexcept {
    if (a > b) { std::swap(a, b); std::swap(fa, fb); }
    int side = 0;
    double last_width = b - a;
    for (int it = 0; it < 200; ++it) {
        const double width = b - a;
        if (width <= 2e-16 * std::max(std::abs(a), std::abs(b)) || width < 1e-300) break;
        double x = a - fa * width / (fb - fa);
        const bool slow = it % 4 == 3 && width > 0.5 * last_width;
        if (it % 4 == 3) last_width = width;
        if (slow || !(x > a && x < b)) x = 0.5 * (a + b);
        const double fx = s(x);
        if (std::abs(fx) <= ftol) return x;
        if ((fx > 0.0) == (fa > 0.0)) {
            a = x; fa = fx;
            if (side == +1) fb *= 0.5;
            side = +1;
        } else {
            b = x; fb = fx;
            if (side == -1) fa *= 0.5;
            side = -1;
        }
    }
    return 0.5 * (a + b);
}

/// A root of s on [a, b] given s(a)·s(b) < 0, where s(x, ds) also gives s'(x) in ds: Newton steps
/// from the secant point, inside a bracket that shrinks with every value, with a bisection whenever a
/// step leaves it; until |s| ≤ ftol, a step below rounding, or a bracket at rounding.
template <class S>
double find_root_newton(S&& s, double a, double b, double fa, double fb, double ftol) noexcept {
    if (a > b) { std::swap(a, b); std::swap(fa, fb); }
    double x = a - fa * (b - a) / (fb - fa);
    for (int it = 0; it < 100; ++it) {
        if (b - a <= 2e-16 * std::max(std::abs(a), std::abs(b)) || b - a < 1e-300) break;
        if (!(x > a && x < b)) x = 0.5 * (a + b);
        double ds = 0.0;
        const double fx = s(x, ds);
        if (std::abs(fx) <= ftol) return x;
        if ((fx > 0.0) == (fa > 0.0)) { a = x; fa = fx; } else { b = x; fb = fx; }
        const double step = fx / ds;
        if (std::abs(step) <= 2e-16 * std::abs(x)) return x; // the root within rounding of x
        const double next = x - step;
        x = next > a && next < b ? next : 0.5 * (a + b);
    }
    return 0.5 * (a + b);
}

/// Real roots of qa·t² + qb·t + qc in (lo, hi), appended to out (at most two).
void quadratic_roots(double qa, double qb, double qc, double lo, double hi, double* out, std::size_t& n) noexcept {
    const double scale = std::max({std::abs(qa), std::abs(qb), std::abs(qc)});
    if (!(scale > 0.0) || !std::isfinite(scale)) return;
    const auto put = [&](double t) { if (t > lo && t < hi) out[n++] = t; };
    if (std::abs(qa) <= 1e-14 * scale) {
        if (qb != 0.0) put(-qc / qb);
        return;
    }
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return;
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    if (q != 0.0) { put(q / qa); put(qc / q); }
    else put(0.0);
}

/// Real roots of c₃t³ + c₂t² + c₁t + c₀ in (lo, hi), appended to out (at most three): between the
/// zeros of its derivative the cubic is monotonic, so each part with a change of sign holds one
/// root, bracketed (the polynomial itself, no memberships).
void cubic_roots(double c3, double c2, double c1, double c0, double lo, double hi, double* out, std::size_t& n) noexcept {
    const double scale = std::max({std::abs(c3), std::abs(c2), std::abs(c1), std::abs(c0)});
    if (!(scale > 0.0) || !std::isfinite(scale)) return;
    if (std::abs(c3) <= 1e-14 * scale) {
        quadratic_roots(c2, c1, c0, lo, hi, out, n);
        return;
    }
    std::array<double, 4> ends{lo, hi, hi, hi};
    std::size_t ne = 1;
    quadratic_roots(3.0 * c3, 2.0 * c2, c1, lo, hi, ends.data(), ne); // into ends[1], ends[2]
    if (ne == 3 && ends[2] < ends[1]) std::swap(ends[1], ends[2]);
    ends[ne++] = hi;
    const auto f = [&](double t) { return ((c3 * t + c2) * t + c1) * t + c0; };
    double fp = f(lo);
    for (std::size_t i = 0; i + 1 < ne; ++i) {
        const double q = ends[i + 1], fq = f(q);
        if ((fp < 0.0 && fq > 0.0) || (fp > 0.0 && fq < 0.0)) out[n++] = find_root(f, ends[i], q, fp, fq);
        fp = fq;
    }
}

/// The Gaussian scale·e^{−(x−mean)²/2sd²} that gives μ on the piece around x (GaussianProduct
/// and Gauss2 are one-sided Gaussians, 1 between their means; where both factors of a
/// GaussianProduct apply, mean_a > mean_b, their product is one Gaussian); false where μ is not
/// a Gaussian there.
bool gaussian_at(const Term& t, double x, double& mean, double& sd, double& scale) noexcept {
    scale = 1.0;
    switch (t.kind) {
    case Kind::gaussian: {
        const auto& g = *std::get_if<model::Gaussian>(t.shape);
        mean = g.mean; sd = std::abs(g.sd);
        return true;
    }
    case Kind::gauss2: {
        const auto& g = *std::get_if<model::Gauss2>(t.shape);
        if (x < g.mean_a) { mean = g.mean_a; sd = std::abs(g.sd_a); return true; }
        if (x > g.mean_b) { mean = g.mean_b; sd = std::abs(g.sd_b); return true; }
        return false;
    }
    case Kind::gauss_product: {
        const auto& g = *std::get_if<model::GaussianProduct>(t.shape);
        const bool left = x < g.mean_a, right = x > g.mean_b;
        if (left && right) {
            const double va = g.sd_a * g.sd_a, vb = g.sd_b * g.sd_b, d = g.mean_a - g.mean_b;
            mean = (g.mean_a * vb + g.mean_b * va) / (va + vb);
            sd = std::sqrt(va * vb / (va + vb));
            scale = std::exp(-d * d / (2.0 * (va + vb)));
            return true;
        }
        if (left) { mean = g.mean_a; sd = std::abs(g.sd_a); return true; }
        if (right) { mean = g.mean_b; sd = std::abs(g.sd_b); return true; }
        return false;
    }
    default: return false;
    }
}

/// Location and scale of shapes that are φ(|x − c|/w) for one φ per kind (Bell of one slope,
/// Cosine, Spike), for the crossings of two of them with the same k.
bool symmetric_form(const Term& t, double& c, double& w, double& param) noexcept {
    switch (t.kind) {
    case Kind::bell: {
        const auto& b = *std::get_if<model::Bell>(t.shape);
        c = b.center; w = std::abs(b.width); param = b.slope;
        return true;
    }
    case Kind::cosine: {
        const auto& s = *std::get_if<model::Cosine>(t.shape);
        c = s.center; w = s.width; param = 0.0;
        return true;
    }
    case Kind::spike: {
        const auto& s = *std::get_if<model::Spike>(t.shape);
        c = s.center; w = std::abs(s.width); param = 0.0;
        return true;
    }
    default: return false;
    }
}

/// |x − c| where a Bell's μ is l ∈ (0, 1): w·(1/l − 1)^{1/2s}; for 2s = 2, 4, …, 64 by square
/// roots (each correctly rounded, so within about an ulp, like pow).
[[nodiscard]] double bell_radius(const Term& t, double l) noexcept {
    const auto& b = *std::get_if<model::Bell>(t.shape);
    double r = 1.0 / l - 1.0;
    if (t.bell_power >= 2 && (t.bell_power & (t.bell_power - 1)) == 0)
        for (unsigned q = t.bell_power; q > 1; q /= 2) r = std::sqrt(r);
    else
        r = fast_pow(r, 0.5 / b.slope);
    return std::abs(b.width) * r;
}

/// x in [p, q] where k·μ(x) = level, on an own interval where the term is monotonic and
/// (gp − level)·(gq − level) < 0 at the interior points p', q'. Closed form where μ inverts.
double level_crossing(const Term& t, double level, double p, double q, double pp, double qq, double gp,
                      double gq) noexcept {
    const double l = level / t.k, mid = 0.5 * (p + q);
    double x = nan;
    double mean = 0.0, sd = 0.0, scale = 1.0;
    if (gaussian_at(t, mid, mean, sd, scale)) {
        const double d = sd * std::sqrt(-2.0 * std::log(l / scale));
        x = mid < mean ? mean - d : mean + d;
        if (std::isfinite(x) && x >= p && x <= q) return x;
    }
    // the quadratic halves of S, Z and Pi shapes: 2t² = l or 1 − 2t² = l
    const auto s_part = [l](double a, double b) {
        return l <= 0.5 ? a + (b - a) * std::sqrt(0.5 * l) : b - (b - a) * std::sqrt(0.5 * (1.0 - l));
    };
    const auto z_part = [l](double c, double d) {
        return l >= 0.5 ? c + (d - c) * std::sqrt(0.5 * (1.0 - l)) : d - (d - c) * std::sqrt(0.5 * l);
    };
    switch (t.kind) {
    case Kind::polynomial:
        if (const auto* s = std::get_if<model::SShape>(t.shape)) x = s_part(s->start, s->end);
        else if (const auto* z = std::get_if<model::ZShape>(t.shape)) x = z_part(z->start, z->end);
        else if (const auto* pi = std::get_if<model::PiShape>(t.shape))
            x = mid < pi->top_left ? s_part(pi->bottom_left, pi->top_left) : z_part(pi->top_right, pi->bottom_right);
        break;
    case Kind::concave: {
        // rising: (e − i)/(2e − i − x) = l; falling: (i − e)/(i − 2e + x) = l
        const auto& c = *std::get_if<model::Concave>(t.shape);
        x = c.inflection <= c.end ? 2.0 * c.end - c.inflection - (c.end - c.inflection) / l
                                  : (c.inflection - c.end) / l - c.inflection + 2.0 * c.end;
        break;
    }
    case Kind::bell: {
        const auto& b = *std::get_if<model::Bell>(t.shape);
        const double d = bell_radius(t, l);
        x = mid < b.center ? b.center - d : b.center + d;
        break;
    }
    case Kind::sigmoid: {
        const auto& s = *std::get_if<model::Sigmoid>(t.shape);
        x = s.inflection - std::log(1.0 / l - 1.0) / s.slope;
        break;
    }
    case Kind::cosine: {
        const auto& c = *std::get_if<model::Cosine>(t.shape);
        const double d = std::acos(std::clamp(2.0 * l - 1.0, -1.0, 1.0)) * c.width / (2.0 * std::numbers::pi);
        x = mid < c.center ? c.center - d : c.center + d;
        break;
    }
    case Kind::spike: {
        const auto& s = *std::get_if<model::Spike>(t.shape);
        const double d = std::abs(s.width) / 10.0 * std::log(1.0 / l);
        x = mid < s.center ? s.center - d : s.center + d;
        break;
    }
    default: break;
    }
    if (std::isfinite(x) && x >= p && x <= q) return x;
    if (t.linear && gq != gp) { // a straight segment: interpolation is exact
        x = pp + (level - gp) * (qq - pp) / (gq - gp);
        if (x >= p && x <= q) return x;
    }
    // the level itself sets the scale: |k·μ − level| ≤ 4 ulp of it is as close as rounding allows
    if (t.kind == Kind::sigmoid_product || t.kind == Kind::sigmoid_difference) {
        return find_root_newton(
            [&](double y, double& dy) {
                double dm = 0.0;
                const double m = sigmoid_pair(t, y, dm);
                dy = t.k * dm;
                return t.k * m - level;
            },
            pp, qq, gp - level, gq - level, 4e-16 * level);
    }
    return find_root([&](double y) { return t.k * mu(t, y) - level; }, pp, qq, gp - level, gq - level, 4e-16 * level);
}

/// ln cosh z without overflow: |z| + ln(1 + e^{−2|z|}) − ln 2.
[[nodiscard]] double log_cosh(double z) noexcept {
    const double a = std::abs(z);
    return a + std::log1p(std::exp(-2.0 * a)) - std::numbers::ln2;
}

/// The points of [lo, hi] between which the SigmoidDifference |s₁ − s₂| (or max(0, s₁ − s₂)) is
/// monotonic: where s₁ = s₂, and the extrema of g = s₁ − s₂. With sᵢ' = rᵢ/(4 cosh² Aᵢ),
/// Aᵢ = rᵢ(x − cᵢ)/2, g' = 0 is Ψ(x) = 2(ln cosh A₂ − ln cosh A₁) − ln(r₂/r₁) = 0 (for slopes of
/// one sign; otherwise g is monotonic). Ψ' = r₂ tanh A₂ − r₁ tanh A₁ has at most one zero:
/// multiplied out it is a sum of four exponentials in x whose coefficients change sign once
/// (Laguerre's rule of signs). So Ψ has at most two zeros, one on each side of that point, and
/// each is bracketed.
std::size_t sigmoid_difference_kinks(const model::SigmoidDifference& s, double lo, double hi, double* out) noexcept {
    std::size_t n = 0;
    const double r1 = s.rising, r2 = s.falling;
    if (r1 != r2) out[n++] = (r1 * s.left - r2 * s.right) / (r1 - r2); // equal arguments: s₁ = s₂
    if (r1 == 0.0 || r2 == 0.0 || (r1 > 0.0) != (r2 > 0.0)) return n;
    const double shift = std::log(r2 / r1);
    const auto psi = [&](double x) {
        return 2.0 * (log_cosh(0.5 * r2 * (x - s.right)) - log_cosh(0.5 * r1 * (x - s.left))) - shift;
    };
    const auto dpsi = [&](double x) {
        return r2 * std::tanh(0.5 * r2 * (x - s.right)) - r1 * std::tanh(0.5 * r1 * (x - s.left));
    };
    std::array<double, 3> ends{lo, hi, hi};
    std::size_t ne = 2;
    const double dl = dpsi(lo), dh = dpsi(hi);
    if ((dl < 0.0 && dh > 0.0) || (dl > 0.0 && dh < 0.0)) {
        ends[1] = find_root(dpsi, lo, hi, dl, dh);
        ne = 3;
    }
    for (std::size_t i = 0; i + 1 < ne; ++i) {
        const double p = ends[i], q = ends[i + 1];
        const double fp = psi(p), fq = psi(q);
        if ((fp < 0.0 && fq > 0.0) || (fp > 0.0 && fq < 0.0)) out[n++] = find_root(psi, p, q, fp, fq);
    }
    return n;
}

/// The term's own kinks (any order, possibly outside [low, high]): it is monotonic between them.
std::size_t own_kinks(const Term& t, double low, double high, double* out) noexcept {
    std::size_t n = 0;
    const auto put = [&](double x) { if (std::isfinite(x) && n < max_own - 2) out[n++] = x; };
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle>) { put(s.a); put(s.b); put(s.c); }
            else if constexpr (std::is_same_v<T, model::Trapezoid>) { put(s.a); put(s.b); put(s.c); put(s.d); }
            else if constexpr (std::is_same_v<T, model::Rectangle> || std::is_same_v<T, model::Ramp>) {
                put(s.start); put(s.end);
            } else if constexpr (std::is_same_v<T, model::Points>) { for (double x : s.x) put(x); }
            else if constexpr (std::is_same_v<T, model::Binary>) { put(s.start); }
            else if constexpr (std::is_same_v<T, model::Gaussian>) { put(s.mean); }
            else if constexpr (std::is_same_v<T, model::Gauss2>) { put(s.mean_a); put(s.mean_b); }
            else if constexpr (std::is_same_v<T, model::GaussianProduct>) {
                put(s.mean_a); put(s.mean_b);
                if (s.mean_a > s.mean_b) { // both factors apply between the means: the product's mode
                    const double va = s.sd_a * s.sd_a, vb = s.sd_b * s.sd_b;
                    put((s.mean_a * vb + s.mean_b * va) / (va + vb));
                }
            } else if constexpr (std::is_same_v<T, model::Bell>) { put(s.center); }
            else if constexpr (std::is_same_v<T, model::Cosine>) {
                put(s.center - 0.5 * s.width); put(s.center); put(s.center + 0.5 * s.width);
            } else if constexpr (std::is_same_v<T, model::SigmoidProduct>) {
                // log s is concave, so a product of a rising and a falling sigmoid is unimodal,
                // its mode the root of the decreasing r(1 − s₁) + f(1 − s₂).
                if ((s.rising > 0.0) == (s.falling > 0.0)) return;
                const auto g = [&](double x) {
                    return s.rising * (1.0 - shapes::sigmoid(x, s.left, s.rising)) +
                           s.falling * (1.0 - shapes::sigmoid(x, s.right, s.falling));
                };
                const double span = 50.0 / std::min(std::abs(s.rising), std::abs(s.falling));
                const double lo = std::min(s.left, s.right) - span, hi = std::max(s.left, s.right) + span;
                const double glo = g(lo), ghi = g(hi);
                if (glo > 0.0 && ghi < 0.0) put(find_root(g, lo, hi, glo, ghi));
            } else if constexpr (std::is_same_v<T, model::SigmoidDifference>) {
                std::array<double, 3> xs{};
                const std::size_t m = sigmoid_difference_kinks(s, low, high, xs.data());
                for (std::size_t i = 0; i < m; ++i) put(xs[i]);
            } else if constexpr (std::is_same_v<T, model::PiShape>) {
                put(s.bottom_left); put(s.top_left); put(s.top_right); put(s.bottom_right);
                put(0.5 * (s.bottom_left + s.top_left)); put(0.5 * (s.top_right + s.bottom_right));
            } else if constexpr (std::is_same_v<T, model::SShape> || std::is_same_v<T, model::ZShape>) {
                put(s.start); put(s.end); put(0.5 * (s.start + s.end));
            } else if constexpr (std::is_same_v<T, model::Spike>) { put(s.center); }
            else if constexpr (std::is_same_v<T, model::Concave>) { put(s.end); }
        },
        *t.shape);
    return n;
}

/// The kind of a shape the fast path knows, with sane parameters; false otherwise.
bool classify(const model::Membership& m, Kind& kind, bool& curved) noexcept {
    const auto finite = [](auto... v) { return (std::isfinite(v) && ...); };
    curved = true;
    kind = Kind::polynomial;
    return std::visit(
        [&](const auto& s) -> bool {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, model::Triangle> || std::is_same_v<T, model::Trapezoid> ||
                          std::is_same_v<T, model::Rectangle> || std::is_same_v<T, model::Ramp> ||
                          std::is_same_v<T, model::Binary>) {
                curved = false;
                return true;
            } else if constexpr (std::is_same_v<T, model::Points>) {
                curved = false;
                if (s.x.empty() || s.y.size() < s.x.size() || s.x.size() > max_own - 2) return false;
                return std::is_sorted(s.x.begin(), s.x.end());
            } else if constexpr (std::is_same_v<T, model::Gaussian>) {
                kind = Kind::gaussian;
                return finite(s.mean, s.sd) && s.sd != 0.0;
            } else if constexpr (std::is_same_v<T, model::Gauss2> || std::is_same_v<T, model::GaussianProduct>) {
                kind = std::is_same_v<T, model::Gauss2> ? Kind::gauss2 : Kind::gauss_product;
                return finite(s.mean_a, s.sd_a, s.mean_b, s.sd_b) && s.sd_a != 0.0 && s.sd_b != 0.0;
            } else if constexpr (std::is_same_v<T, model::Bell>) {
                kind = Kind::bell;
                return finite(s.center, s.width, s.slope) && s.width != 0.0 && s.slope > 0.0;
            } else if constexpr (std::is_same_v<T, model::Cosine>) {
                kind = Kind::cosine;
                return finite(s.center, s.width) && s.width > 0.0;
            } else if constexpr (std::is_same_v<T, model::Sigmoid>) {
                kind = Kind::sigmoid;
                return finite(s.inflection, s.slope) && s.slope != 0.0;
            } else if constexpr (std::is_same_v<T, model::SigmoidProduct>) {
                kind = Kind::sigmoid_product;
                return finite(s.left, s.rising, s.falling, s.right) && s.rising != 0.0 && s.falling != 0.0;
            } else if constexpr (std::is_same_v<T, model::SigmoidDifference>) {
                kind = Kind::sigmoid_difference; // monotonic between sigmoid_difference_kinks
                return finite(s.left, s.rising, s.falling, s.right);
            } else if constexpr (std::is_same_v<T, model::PiShape>) {
                return finite(s.bottom_left, s.top_left, s.top_right, s.bottom_right) &&
                       s.bottom_left < s.top_left && s.top_left <= s.top_right && s.top_right < s.bottom_right;
            } else if constexpr (std::is_same_v<T, model::SShape> || std::is_same_v<T, model::ZShape>) {
                return finite(s.start, s.end) && s.start < s.end;
            } else if constexpr (std::is_same_v<T, model::Spike>) {
                kind = Kind::spike;
                return finite(s.center, s.width) && s.width != 0.0;
            } else if constexpr (std::is_same_v<T, model::Concave>) {
                kind = Kind::concave;
                return finite(s.inflection, s.end) && s.inflection != s.end;
            } else {
                return false; // Singleton(s), Constant, Linear, Function: the general method
            }
        },
        m);
}

/// Singletons and Linear terms have measure zero under the exact method, as in the general one.
[[nodiscard]] bool measure_zero(const Activated& a) noexcept {
    return std::holds_alternative<model::Singleton>(*a.shape) || std::holds_alternative<model::Singletons>(*a.shape) ||
           std::holds_alternative<model::Linear>(*a.shape);
}

/// The shape of a term: its kind and Bell power; false when classify() does not know it.
bool make_shape(Term& t, const model::Membership* shape, bool& curved) noexcept {
    if (!classify(*shape, t.kind, curved)) return false;
    t.linear = !curved;
    t.bell_power = 0;
    if (const auto* b = std::get_if<model::Bell>(shape)) {
        const double p = 2.0 * b->slope;
        if (p >= 1.0 && p <= 64.0 && p == std::floor(p)) t.bell_power = static_cast<unsigned>(p);
    }
    t.shape = shape;
    return true;
}

/// The term of an activated shape: under MIN clipped at the degree, under PROD scaled by it, and
/// under the other activations (EPROD, HPROD: smooth_sums() folds the degree itself) neither,
/// with its prepared own breakpoints when `cache` has them. False when classify() does not know
/// the shape.
bool make_term(Term& t, const Activated& a, TNorm act, const CurvedOutput* cache, bool& curved) noexcept {
    if (cache && a.term < cache->own.size() && cache->own[a.term].known) {
        // classified by prepare_curved() (the same shape: Activated::term)
        const CurvedOutput::Own& o = cache->own[a.term];
        t.kind = static_cast<Kind>(o.kind);
        t.linear = !o.curved;
        t.bell_power = o.bell_power;
        t.shape = a.shape;
        curved = o.curved;
    } else if (!make_shape(t, a.shape, curved)) {
        return false;
    }
    t.k = act == TNorm::product ? a.height * a.degree : a.height;
    t.clip = act == TNorm::minimum ? a.degree : inf;
    t.np = t.cursor = 0;
    t.vl = t.vr = 0.0;
    t.constant = false;
    t.own_x = t.own_mu_l = t.own_mu_r = nullptr;
    t.own_n = 0;
    t.bell_table = cache && t.bell_power >= 2 && cache->bell_power == t.bell_power ? cache : nullptr;
    if (cache && a.term < cache->own.size()) {
        const CurvedOutput::Own& o = cache->own[a.term];
        t.own_n = o.n;
        t.own_min = o.mu_min;
        t.own_max = o.mu_max;
        t.own_x = cache->own_x.data() + o.begin;
        t.own_mu_l = cache->own_mu_l.data() + o.begin;
        t.own_mu_r = cache->own_mu_r.data() + o.begin;
    }
    return true;
}

/// The length over which a term's shape changes (a leader shorter than it is not missed by
/// a grid of half that spacing); infinite for straight and quadratic pieces.
[[nodiscard]] double feature_scale(const Term& t) noexcept {
    switch (t.kind) {
    case Kind::gaussian: return std::abs(std::get_if<model::Gaussian>(t.shape)->sd);
    case Kind::gauss2: {
        const auto& g = *std::get_if<model::Gauss2>(t.shape);
        return std::min(std::abs(g.sd_a), std::abs(g.sd_b));
    }
    case Kind::gauss_product: {
        const auto& g = *std::get_if<model::GaussianProduct>(t.shape);
        return std::min(std::abs(g.sd_a), std::abs(g.sd_b));
    }
    case Kind::bell: {
        const auto& b = *std::get_if<model::Bell>(t.shape);
        return std::abs(b.width) / std::max(1.0, b.slope);
    }
    case Kind::cosine: return 0.25 * std::get_if<model::Cosine>(t.shape)->width;
    case Kind::sigmoid: return 1.0 / std::abs(std::get_if<model::Sigmoid>(t.shape)->slope);
    case Kind::sigmoid_product: {
        const auto& g = *std::get_if<model::SigmoidProduct>(t.shape);
        return 1.0 / std::max(std::abs(g.rising), std::abs(g.falling));
    }
    case Kind::sigmoid_difference: {
        const auto& g = *std::get_if<model::SigmoidDifference>(t.shape);
        return 1.0 / std::max(std::abs(g.rising), std::abs(g.falling));
    }
    case Kind::spike: return 0.1 * std::abs(std::get_if<model::Spike>(t.shape)->width);
    case Kind::concave: {
        const auto& c = *std::get_if<model::Concave>(t.shape);
        return std::abs(c.end - c.inflection);
    }
    default: return inf;
    }
}

/// Points graded away from where a curved shape changes fastest (its mode, centre or inflection
/// c): c ± f·8ʲ, j = 0, 1, …, f its feature_scale(), inside (low, high), up to the first where μ
/// is 0 or 1 (an exponential tail keeps its scale f: it must end flat), when the range is wider
/// than 256·f. A Gauss–Legendre pair on [u, v] has its outermost nodes 0.17 % of v − u inside
/// the ends, so a panel much wider than the features at its end can miss them with both rules,
/// and then their difference estimates nothing (a narrow body, or one just outside the range
/// whose steep tail is all that lies inside). Between these points every panel is at most 7
/// times its distance from c, so the rules see the shape where it lives and the adaptive
/// bisection takes over; on ranges of at most 256 feature lengths the end nodes see it anyway.
std::size_t graded_points(const Term& t, double low, double high, double* out, std::size_t room) noexcept {
    const double f = feature_scale(t);
    if (!(f > 0.0) || !(256.0 * f < high - low)) return 0;
    std::array<double, 2> centres{nan, nan};
    const auto pair = [&](double x, double y) { centres = {x, y}; };
    switch (t.kind) {
    case Kind::gaussian: centres[0] = std::get_if<model::Gaussian>(t.shape)->mean; break;
    case Kind::gauss2: { const auto* g = std::get_if<model::Gauss2>(t.shape); pair(g->mean_a, g->mean_b); break; }
    case Kind::gauss_product: { const auto* g = std::get_if<model::GaussianProduct>(t.shape); pair(g->mean_a, g->mean_b); break; }
    case Kind::bell: centres[0] = std::get_if<model::Bell>(t.shape)->center; break;
    case Kind::sigmoid: centres[0] = std::get_if<model::Sigmoid>(t.shape)->inflection; break;
    case Kind::sigmoid_product: { const auto* g = std::get_if<model::SigmoidProduct>(t.shape); pair(g->left, g->right); break; }
    case Kind::sigmoid_difference: { const auto* g = std::get_if<model::SigmoidDifference>(t.shape); pair(g->left, g->right); break; }
    case Kind::spike: centres[0] = std::get_if<model::Spike>(t.shape)->center; break;
    default: break;
    }
    std::size_t n = 0;
    for (const double c : centres) {
        if (!std::isfinite(c)) continue;
        for (const double side : {-1.0, 1.0}) {
            double d = f;
            for (int j = 0; j < 24; ++j, d *= 8.0) {
                const double x = c + side * d;
                if (side < 0.0 ? x <= low : x >= high) break; // past the range's far end
                if (x > low && x < high && n < room) out[n++] = x;
                const double m = mu(t, x);
                if (!(m > 0.0 && m < 1.0)) break; // a tail that underflows, or a saturated side: flat from here
            }
        }
    }
    return n;
}

/// A term's own breakpoints low = xs[0] < … < xs[n − 1] = high, between which it is monotonic
/// (own_kinks(), with the graded_points()), and μ just inside the ends of each own interval
/// (1e-12 of its length in); returns n.
std::size_t own_intervals(const Term& t, double low, double high, double* xs, double* mu_l, double* mu_r) noexcept {
    std::array<double, max_own> raw{};
    std::size_t nk = own_kinks(t, low, high, raw.data());
    // room for the clip crossings (Engine::prepare): one per monotonic run, nk + 1 of them
    const std::size_t room = 2 * nk + 6 < max_own ? max_own - 6 - 2 * nk : 0;
    nk += graded_points(t, low, high, raw.data() + nk, room);
    std::size_t m = 0;
    xs[m++] = low;
    for (std::size_t i = 0; i < nk; ++i)
        if (raw[i] > low && raw[i] < high) xs[m++] = raw[i];
    xs[m++] = high;
    std::sort(xs + 1, xs + m - 1);
    m = static_cast<std::size_t>(std::unique(xs, xs + m) - xs);
    for (std::size_t i = 0; i + 1 < m; ++i) {
        const double p = xs[i], q = xs[i + 1];
        const double d = 1e-12 * (q - p);
        mu_l[i] = mu(t, p + d);
        mu_r[i] = mu(t, q - d);
    }
    return m;
}

// ---------------------------------------------------------------------------------------------
// Integration of one piece.

/// ln(1 + eᵗ) without overflow or cancellation.
[[nodiscard]] double softplus(double t) noexcept { return std::max(t, 0.0) + std::log1p(std::exp(-std::abs(t))); }

/// Li₂(−eᵗ), the dilogarithm (d/dt Li₂(−eᵗ) = −ln(1 + eᵗ)). For t > 0 by the inversion
/// Li₂(−eᵗ) = −π²/6 − t²/2 − Li₂(−e⁻ᵗ); for t ≤ 0 by the Bernoulli series in w = −ln(1 + eᵗ) ∈
/// [−ln 2, 0), Li₂ = w − w²/4 + Σ B₂ₖ w²ᵏ⁺¹/(2k + 1)!, whose terms fall like (w/2π)²ᵏ.
[[nodiscard]] double dilog_neg_exp(double t) noexcept {
    static constexpr std::array<double, 10> c{
        0.027777777777777776,   -0.0002777777777777778, 4.72411186696901e-06,   -9.185773074661964e-08,
        1.8978869988971e-09,    -4.0647616451442256e-11, 8.921691020456452e-13, -1.9939295860721074e-14,
        4.518980029619918e-16, -1.0356517612181247e-17};
    const bool invert = t > 0.0;
    const double w = -std::log1p(std::exp(invert ? -t : t));
    const double w2 = w * w;
    double series = 0.0;
    for (std::size_t k = c.size(); k-- > 0;) series = series * w2 + c[k];
    const double li = w - 0.25 * w2 + w * w2 * series;
    return invert ? -std::numbers::pi * std::numbers::pi / 6.0 - 0.5 * t * t - li : li;
}

/// ∫ and ∫x of the sigmoid 1/(1 + e^{−k(x − c)}) over [u, v]: with t = k(x − c), ∫ = [ln(1 + eᵗ)]/k
/// and ∫(x − c) = [t ln(1 + eᵗ) + Li₂(−eᵗ)]/k².
void sigmoid_moments(double c, double k, double u, double v, double& area, double& moment) noexcept {
    const double tu = k * (u - c), tv = k * (v - c);
    const double su = softplus(tu), sv = softplus(tv);
    area = (sv - su) / k;
    const double first = ((tv * sv + dilog_neg_exp(tv)) - (tu * su + dilog_neg_exp(tu))) / (k * k);
    moment = c * area + first;
}

/// The Bell powers p = 2·slope with a closed form here: integers in [2, 64].
constexpr unsigned max_bell_power = 64;

/// cos θⱼ, sin θⱼ, cos 2θⱼ and sin 2θⱼ of the roots e^{iθⱼ}, θⱼ = π(2j + 1)/p, of 1 + sᵖ in the
/// upper half plane (j < ⌊p/2⌋), per p; computed once, on first use.
struct BellRoots {
    std::array<std::array<std::array<double, 4>, max_bell_power / 2>, max_bell_power + 1> r{};
};

const BellRoots& bell_roots() noexcept {
    static const BellRoots table = [] {
        BellRoots t;
        for (unsigned p = 2; p <= max_bell_power; ++p)
            for (unsigned j = 0; j < p / 2; ++j) {
                const double theta = std::numbers::pi * (2.0 * j + 1.0) / p;
                t.r[p][j] = {std::cos(theta), std::sin(theta), std::cos(2.0 * theta), std::sin(2.0 * theta)};
            }
        return t;
    }();
    return table;
}

/// ∫ₐᵇ ds/(1 + sᵖ) and ∫ₐᵇ s ds/(1 + sᵖ) for 0 ≤ a ≤ b, p an integer in [2, 64]: by partial
/// fractions over the roots ω = e^{iθ} of 1 + sᵖ, 1/(1 + sᵖ) = Σ −(ω/p)/(s − ω) and
/// s/(1 + sᵖ) = Σ −(ω²/p)/(s − ω). A conjugate pair gives 2·Re(c·Δlog(s − ω)): the change of
/// ln|s − ω| is ½·log1p((b − a)(a + b − 2cos θ)/|a − ω|²), that of arg(s − ω) the angle between
/// a − ω and b − ω, one atan2 (no cancellation on short intervals). The real root −1 of an odd p
/// gives ±log1p((b − a)/(1 + a))/p. Where aᵖ ≥ 16 (μ ≤ 1/17), the sums cancel to a small tail,
/// so there the series 1/(1 + sᵖ) = Σₖ (−1)ᵏ⁺¹ s^{−pk} is integrated term by term instead.
void bell_moments(unsigned p, double a, double b, double& f, double& g) noexcept {
    f = 0.0;
    g = 0.0;
    if (!(b > a)) return;
    const double pd = static_cast<double>(p), d = b - a;
    if (a > 0.0 && whole_power(a, p) >= 16.0) {
        // a^{1−pk} − b^{1−pk} = a^{1−pk}·((1 − qᵏ) − δqᵏ), q = (a/b)ᵖ, δ = (b − a)/a, with
        // 1 − qᵏ = (1 − q)(1 + q + … + q^{k−1}) and 1 − q = −expm1(−p·log1p(δ)): no cancellation
        // on short intervals (and likewise a^{2−pk} − b^{2−pk} with (b/a)² − 1 = δ(2 + δ))
        const double delta = d / a, q = whole_power(a / b, p);
        const double one_minus_q = -std::expm1(-pd * std::log1p(delta));
        const double ra = whole_power(1.0 / a, p);
        double ak = a, qk = 1.0, geometric = 0.0, sign = 1.0; // a^{1−pk}, qᵏ, Σ_{i<k} qⁱ
        for (unsigned k = 1; k <= 40; ++k) {
            ak *= ra;
            geometric = 1.0 + q * geometric;
            qk *= q;
            const double m = pd * k, one_minus_qk = one_minus_q * geometric;
            const double tf = ak * (one_minus_qk - delta * qk) / (m - 1.0);
            f += sign * tf;
            g += sign * (m == 2.0 ? std::log1p(delta) : a * ak * (one_minus_qk - delta * (2.0 + delta) * qk) / (m - 2.0));
            if (tf <= 1e-17 * f) break;
            sign = -sign;
        }
        return;
    }
    const auto& roots = bell_roots().r[p];
    for (unsigned j = 0; j < p / 2; ++j) {
        const double c = roots[j][0], s = roots[j][1];
        const double ac = a - c;
        const double na = ac * ac + s * s;                                   // |a − ω|²
        const double l = 0.5 * std::log1p(d * (a + b - 2.0 * c) / na);      // Δ ln|s − ω|
        const double phi = std::atan2(s * d, ac * (b - c) + s * s);          // Δ arg(s − ω)
        f += 2.0 / pd * (-c * l + s * phi);
        g += 2.0 / pd * (-roots[j][2] * l + roots[j][3] * phi);
    }
    if (p % 2 == 1) {
        const double l = std::log1p(d / (1.0 + a));
        f += l / pd;
        g -= l / pd;
    }
}


/// The Chebyshev points' count and the panel layout of CurvedOutput::bell_table for power p.
constexpr std::size_t bell_n = CurvedOutput::bell_coefficients;
constexpr std::size_t bell_stride = 2 * bell_n + 2; // F and G at the panel's start, then the pairs
constexpr std::size_t bell_header = CurvedOutput::bell_header;

/// The panels of F and G, and those of the tails, of a prepared table; where the tails' table ends.
[[nodiscard]] std::size_t bell_panels(const CurvedOutput& c) noexcept { return static_cast<std::size_t>(c.bell_table[0]); }
[[nodiscard]] std::size_t bell_tail_panels(const CurvedOutput& c) noexcept { return static_cast<std::size_t>(c.bell_table[1]); }
[[nodiscard]] double bell_tail_end(const CurvedOutput& c) noexcept { return c.bell_table[2]; }

/// The Chebyshev sums Σ cf_i T_i(z) and Σ cg_i T_i(z) of coefficients interleaved at coef (Clenshaw).
void bell_clenshaw(const double* coef, double z, double& f, double& g) noexcept {
    const double z2 = 2.0 * z;
    double bf1 = 0.0, bf2 = 0.0, bg1 = 0.0, bg2 = 0.0;
    for (std::size_t i = bell_n - 1; i > 0; --i) {
        const double nf = coef[2 * i] + z2 * bf1 - bf2, ng = coef[2 * i + 1] + z2 * bg1 - bg2;
        bf2 = bf1; bf1 = nf;
        bg2 = bg1; bg1 = ng;
    }
    f = coef[0] + z * bf1 - bf2;
    g = coef[1] + z * bg1 - bg2;
}

/// F − F(start) and G − G(start) on panel k of a prepared Bell table at t (Clenshaw), and the
/// panel's F(start), G(start).
void bell_panel_at(const CurvedOutput& c, std::size_t k, double t, double& f, double& g, double& f0,
                   double& g0) noexcept {
    const double* row = c.bell_table.data() + bell_header + k * bell_stride;
    f0 = row[0];
    g0 = row[1];
    bell_clenshaw(row + 2, 2.0 * (t - static_cast<double>(k) * c.bell_panel) / c.bell_panel - 1.0, f, g);
}

/// R(t) and Q(t) of a prepared table's tails, bell_end ≤ t ≤ bell_tail_end(c).
void bell_tail_at(const CurvedOutput& c, double t, double& r, double& q) noexcept {
    const std::size_t panels = bell_tail_panels(c);
    const double x = std::max(0.0, (t - c.bell_end) / c.bell_panel);
    const std::size_t k = std::min(panels - 1, static_cast<std::size_t>(x));
    const double* row = c.bell_table.data() + bell_header + bell_panels(c) * bell_stride + k * 2 * bell_n;
    bell_clenshaw(row, 2.0 * (x - static_cast<double>(k)) - 1.0, r, q);
}

/// bell_moments() from a prepared table: below bell_end F and G differenced within one panel where
/// a and b share it, so a short piece loses only ε·(panel's F) to rounding; above it the tails,
/// R(a) − R(b) losing ε·R(a) (R falls by at most e^{π/8} across a panel), on parts at least 1e-3·a
/// long, and the series above the tails' table or on shorter parts. The tables interpolate
/// bell_moments() and the tails' series.
void bell_table_moments(const CurvedOutput& c, double a, double b, double& f, double& g) noexcept {
    f = 0.0;
    g = 0.0;
    if (a < c.bell_end) {
        const double top = std::min(b, c.bell_end);
        const std::size_t panels = bell_panels(c);
        const auto panel = [&](double t) {
            return std::min(panels - 1, static_cast<std::size_t>(t / c.bell_panel));
        };
        const std::size_t ka = panel(a), kb = panel(top);
        double fa = 0.0, ga = 0.0, fa0 = 0.0, ga0 = 0.0, fb = 0.0, gb = 0.0, fb0 = 0.0, gb0 = 0.0;
        bell_panel_at(c, ka, a, fa, ga, fa0, ga0);
        bell_panel_at(c, kb, top, fb, gb, fb0, gb0);
        if (ka == kb) {
            f = fb - fa;
            g = gb - ga;
        } else {
            f = (fb0 - fa0) + (fb - fa);
            g = (gb0 - ga0) + (gb - ga);
        }
    }
    if (!(b > c.bell_end)) return;
    const double s = std::max(a, c.bell_end);
    double tf = 0.0, tg = 0.0;
    // R(s) − R(b) ≳ μ(s)(b − s) against R(s) ≈ s·μ(s)/(p − 1): at least 1e-3·s long, the tail
    // loses about 1000ε/(p − 1) of itself (BellTailTableMatchesLongDoubleSeries); the series,
    // exact to rounding, on shorter ones
    if (s < bell_tail_end(c) && b - s >= 1e-3 * s) {
        const double e = std::min(b, bell_tail_end(c));
        double rs = c.bell_table[3], qs = c.bell_table[4], re = 0.0, qe = 0.0; // R, Q at bell_end
        if (s > c.bell_end) bell_tail_at(c, s, rs, qs);
        bell_tail_at(c, e, re, qe);
        tf = rs - re;
        tg = qs - qe;
        if (b > e) {
            double sf = 0.0, sg = 0.0;
            bell_moments(c.bell_power, e, b, sf, sg);
            tf += sf;
            tg += sg;
        }
    } else {
        bell_moments(c.bell_power, s, b, tf, tg);
    }
    f += tf;
    g += tg;
}

/// The Chebyshev coefficients of two functions from their values at the bell_n Chebyshev points
/// cos(π(j + ½)/bell_n), interleaved at out (bell_clenshaw()'s layout).
void bell_chebyshev(const std::array<double, bell_n>& vf, const std::array<double, bell_n>& vg, double* out) noexcept {
    for (std::size_t i = 0; i < bell_n; ++i) {
        double cf = 0.0, cg = 0.0;
        for (std::size_t j = 0; j < bell_n; ++j) {
            const double w = std::cos(std::numbers::pi * static_cast<double>(i) * (static_cast<double>(j) + 0.5) / bell_n);
            cf += vf[j] * w;
            cg += vg[j] * w;
        }
        const double scale = (i == 0 ? 1.0 : 2.0) / bell_n;
        out[2 * i] = scale * cf;
        out[2 * i + 1] = scale * cg;
    }
}

/// The table of CurvedOutput::bell_table for power p (2 ≤ p ≤ 64): panels of width sin(π/p)/8, a
/// sixteenth of the distance from the real axis of the roots of 1 + sᵖ nearest to it, so that the
/// Bernstein ellipse through them has ρ ≈ 32 and the interpolant of degree 16 is within rounding of
/// bell_moments() (DefuzzifyCurved.BellTableMatchesPartialFractions).
void prepare_bell_table(unsigned p, CurvedOutput& c) {
    double end = std::pow(16.0, 1.0 / static_cast<double>(p));
    while (whole_power(end, p) < 16.0) end = std::nextafter(end, inf);
    const double width = std::sin(std::numbers::pi / static_cast<double>(p)) / 8.0;
    const auto panels = static_cast<std::size_t>(std::ceil(end / width));
    c.bell_power = p;
    c.bell_panel = width;
    c.bell_end = end;
    // The tails above `end` (p ≥ 3; for p = 2, Q diverges), up to where tᵖ ≥ 2²⁴ (about three terms
    // of the series left) or 96 panels.
    const double far = std::pow(2.0, 24.0 / static_cast<double>(p));
    const std::size_t tail_panels =
        p < 3 ? 0 : std::min<std::size_t>(96, static_cast<std::size_t>(std::ceil((far - end) / width)));
    c.bell_table.assign(bell_header + panels * bell_stride + tail_panels * 2 * bell_n, 0.0);
    c.bell_table[0] = static_cast<double>(panels);
    c.bell_table[1] = static_cast<double>(tail_panels);
    c.bell_table[2] = end + static_cast<double>(tail_panels) * width;
    std::array<double, bell_n> vf{}, vg{};
    for (std::size_t k = 0; k < panels; ++k) {
        double* row = c.bell_table.data() + bell_header + k * bell_stride;
        const double s = static_cast<double>(k) * width;
        bell_moments(p, 0.0, s, row[0], row[1]);
        for (std::size_t j = 0; j < bell_n; ++j) {
            const double x = std::cos(std::numbers::pi * (static_cast<double>(j) + 0.5) / bell_n);
            bell_moments(p, s, s + 0.5 * width * (x + 1.0), vf[j], vg[j]);
        }
        bell_chebyshev(vf, vg, row + 2);
    }

    // The tails' R and Q by their series in long double, Σₖ (−1)ᵏ⁺¹ t^{1−pk}/(pk − 1) and
    // Σₖ (−1)ᵏ⁺¹ t^{2−pk}/(pk − 2) (tᵖ ≥ 16: terms fall by 1/16 at least). R falls by at most
    // e^{(p−1)·width/end} < e^{π/8} across a panel, so its interpolant's rounding is ε·R.
    if (tail_panels == 0) return;
    const auto tails = [p](double t, double& r, double& q) {
        long double tp = 1.0L;
        for (unsigned i = 0; i < p; ++i) tp *= t;
        long double x = t, y = static_cast<long double>(t) * t, sr = 0.0L, sq = 0.0L, sign = 1.0L;
        for (unsigned k = 1; k <= 40; ++k) {
            x /= tp;
            y /= tp;
            sr += sign * x / (static_cast<long double>(p) * k - 1.0L);
            sq += sign * y / (static_cast<long double>(p) * k - 2.0L);
            sign = -sign;
        }
        r = static_cast<double>(sr);
        q = static_cast<double>(sq);
    };
    tails(end, c.bell_table[3], c.bell_table[4]);
    for (std::size_t k = 0; k < tail_panels; ++k) {
        double* row = c.bell_table.data() + bell_header + panels * bell_stride + k * 2 * bell_n;
        const double s = end + static_cast<double>(k) * width;
        for (std::size_t j = 0; j < bell_n; ++j) {
            const double x = std::cos(std::numbers::pi * (static_cast<double>(j) + 0.5) / bell_n);
            tails(s + 0.5 * width * (x + 1.0), vf[j], vg[j]);
        }
        bell_chebyshev(vf, vg, row);
    }
}

/// A Cosine's side as 1 − cos φ, φ = π − ω|x − c| ∈ [0, π] the angle from the support's end: its
/// integrals G(φ) = ∫₀^φ (1 − cos ψ) = φ − sin φ and H(φ) = ∫₀^φ ψ(1 − cos ψ) = φ²/2 − φ sin φ −
/// cos φ + 1, given sin φ and cos φ, by their series below φ = ½ (the closed forms cancel there: a
/// clip of 1e-13 leaves φ ≈ 6e-7 at the tails).
struct CosineAngle {
    double g, h;
};

/// The series' coefficients: G = φ³·Σₖ gₖ·φ^{2(k−1)}, gₖ = (−1)ᵏ⁺¹/(2k + 1)!, and
/// H = φ⁴·Σₖ hₖ·φ^{2(k−1)}, hₖ = (−1)ᵏ⁺¹/((2k)!(2k + 2)), k = 1 … 8 (φ < ½: the ninth terms are
/// below 1e-23 of the first).
struct CosineSeries {
    std::array<double, 8> g, h;
};

constexpr CosineSeries cosine_series = [] {
    CosineSeries c{};
    double fact = 1.0;
    for (int k = 1; k <= 8; ++k) {
        fact *= (2.0 * k) * (2.0 * k + 1.0); // (2k + 1)!
        const double sign = k % 2 == 1 ? 1.0 : -1.0;
        c.g[static_cast<std::size_t>(k - 1)] = sign / fact;
        c.h[static_cast<std::size_t>(k - 1)] = sign * (2.0 * k + 1.0) / (fact * (2.0 * k + 2.0));
    }
    return c;
}();

[[nodiscard]] CosineAngle cosine_angle(double phi, double sn, double cs) noexcept {
    if (phi >= 0.5) return CosineAngle{phi - sn, 0.5 * phi * phi - phi * sn - cs + 1.0};
    // φ³/3! − φ⁵/5! + …, and φ⁴/8 − φ⁶/144 + …, by Horner in φ²
    const double p2 = phi * phi;
    double g = cosine_series.g[7], h = cosine_series.h[7];
    for (std::size_t k = 7; k-- > 0;) {
        g = g * p2 + cosine_series.g[k];
        h = h * p2 + cosine_series.h[k];
    }
    return CosineAngle{g * p2 * phi, h * p2 * p2};
}

struct Moments {
    double area = 0.0;
    double moment = 0.0;
    double error = 0.0;
    bool exact = true;
};

struct Quadrature {
    double tol_density; // absolute tolerance per unit length for ∫μ
    double moment_scale;

    template <class F>
    Moments gk15(const F& f, double a, double b) const noexcept {
        Moments r = quadrature::gk15<Moments>(f, a, b, moment_scale);
        r.exact = false;
        return r;
    }

    /// The 20/14 Gauss–Legendre pair on [a, b].
    template <class F>
    Moments pair(const F& f, double a, double b) const noexcept {
        Moments r = quadrature::gauss_pair<Moments>(f, a, b, moment_scale);
        r.exact = false;
        return r;
    }

    /// Globally adaptive Gauss–Legendre 20/14 on [a, b], for analytic integrands, from its first
    /// panel pair(f, a, b).
    template <class F>
    Moments adaptive_pair(const F& f, double a, double b, const Moments& first) const noexcept {
        Moments total = quadrature::adaptive<Moments>([&](double u, double v) { return pair(f, u, v); }, a, b,
                                                      tol_density * (b - a), first);
        total.exact = false;
        return total;
    }

    template <class F>
    Moments adaptive_pair(const F& f, double a, double b) const noexcept {
        return adaptive_pair(f, a, b, pair(f, a, b));
    }

    /// Globally adaptive Gauss–Kronrod (QUADPACK's QAG) on [a, b], bounded work.
    template <class F>
    Moments adaptive(const F& f, double a, double b) const noexcept {
        Moments total = quadrature::adaptive<Moments>([&](double u, double v) { return gk15(f, u, v); }, a, b,
                                                      tol_density * (b - a));
        total.exact = false;
        return total;
    }

    /// ∫ k·μ and ∫ x·k·μ of one unclipped monotonic term on [u, v].
    Moments single(const Term& t, double u, double v) const noexcept {
        Moments r;
        const double mid = 0.5 * (u + v);
        double mean = 0.0, sd = 0.0, scale = 1.0;
        if (gaussian_at(t, mid, mean, sd, scale)) {
            // ∫ e^{−(x−m)²/2σ²} = σ√(π/2)·(erf(zᵥ) − erf(zᵤ)), taken as a difference of erfc on the
            // piece's side of the mean (no cancellation in the tails);
            // ∫ (x − m)·e^{…} = σ²·(μ(u) − μ(v)).
            const double s2 = std::numbers::sqrt2 * sd;
            const double zu = (u - mean) / s2, zv = (v - mean) / s2;
            const double d = mid >= mean ? std::erfc(zu) - std::erfc(zv) : std::erfc(-zv) - std::erfc(-zu);
            const double area = sd * std::sqrt(0.5 * std::numbers::pi) * d;
            const double first = sd * sd * (std::exp(-zu * zu) - std::exp(-zv * zv));
            r.area = t.k * scale * area;
            r.moment = t.k * scale * (mean * area + first);
            return r;
        }
        switch (t.kind) {
        case Kind::polynomial: {
            // at most quadratic: the 2-point Gauss rule is exact for ∫μ and ∫xμ
            const double c = 0.5 * (u + v), h = 0.5 * (v - u), e = h / std::numbers::sqrt3;
            const double x1 = c - e, x2 = c + e;
            const double f1 = value(t, x1), f2 = value(t, x2);
            r.area = h * (f1 + f2);
            r.moment = h * (f1 * x1 + f2 * x2);
            return r;
        }
        case Kind::cosine: {
            // ½(1 − cos φ) on one side of the centre with x = e ∓ φ/ω, e the support's end on that
            // side, φ = π − ω|x − c|: ∫ = ½ΔG/ω, ∫x = ½(e·ΔG ∓ ΔH/ω)/ω, Δ from the end nearer e
            // to the other (cosine_angle(); ½(Δx + Δ sin θ/ω) cancels in the tails, and the bisector's
            // Newton steps integrate from a piece's start)
            const auto& s = *std::get_if<model::Cosine>(t.shape);
            const double omega = 2.0 * std::numbers::pi / s.width, half = 0.5 * s.width;
            const auto at = [&](double x) {
                const double phi = std::clamp(std::numbers::pi - omega * std::abs(x - s.center), 0.0, std::numbers::pi);
                return cosine_angle(phi, std::sin(phi), std::cos(phi));
            };
            const CosineAngle au = at(u), av = at(v);
            const bool right = mid >= s.center;
            const double e = right ? s.center + half : s.center - half;
            const double dg = right ? au.g - av.g : av.g - au.g, dh = right ? au.h - av.h : av.h - au.h;
            r.area = 0.5 * t.k * dg / omega;
            r.moment = 0.5 * t.k * (e * dg + (right ? -dh : dh) / omega) / omega;
            return r;
        }
        case Kind::spike: {
            // e^{−a·s}, s = |x − c| (one side of c): ∫ = Δ(−e^{−as}/a); ∫ s e^{−as} = Δ(−(s/a + 1/a²)e^{−as})
            const auto& s = *std::get_if<model::Spike>(t.shape);
            const double a = 10.0 / std::abs(s.width);
            const bool right = mid >= s.center;
            const double s_near = right ? u - s.center : s.center - v; // the end nearer the centre
            const double s_far = right ? v - s.center : s.center - u;
            const double e_near = std::exp(-a * s_near), e_far = std::exp(-a * s_far);
            const double area = (e_near - e_far) / a;
            const double first = (s_near / a + 1.0 / (a * a)) * e_near - (s_far / a + 1.0 / (a * a)) * e_far;
            r.area = t.k * area;
            r.moment = t.k * (s.center * area + (right ? first : -first));
            return r;
        }
        case Kind::sigmoid: {
            const auto& s = *std::get_if<model::Sigmoid>(t.shape);
            double area = 0.0, moment = 0.0;
            if (s.slope * (mid - s.inflection) > 0.0) {
                // near 1: ∫(1 − s̄), s̄ = 1 − s being the sigmoid of slope −k, without cancellation
                sigmoid_moments(s.inflection, -s.slope, u, v, area, moment);
                area = (v - u) - area;
                moment = 0.5 * (v - u) * (v + u) - moment;
            } else {
                sigmoid_moments(s.inflection, s.slope, u, v, area, moment);
            }
            r.area = t.k * area;
            r.moment = t.k * moment;
            return r;
        }
        case Kind::sigmoid_difference: {
            // s₁ − s₂ keeps its sign on the piece (where they are equal is a kink); with both
            // near 1, s₁ − s₂ = s̄₂ − s̄₁ avoids the cancellation
            // (the sign of s₁ − s₂ is that of the difference of the logistic's arguments, which
            // does not round to 0 where both sigmoids round to 1)
            const auto& s = *std::get_if<model::SigmoidDifference>(t.shape);
            if ((v - u) * std::max(std::abs(s.rising), std::abs(s.falling)) <= 1e-2) {
                // A piece much shorter than the sigmoids' scale, as next to where s₁ = s₂ under a
                // tiny clip: the antiderivatives below lose ε·s̄/r each to rounding, far more than
                // such a piece holds (1.8e-28 for the 3e-34 of a piece 7e-14 long at degree 1e-20).
                // The 3-point Gauss rule on μ itself: the sigmoids are analytic within π/r of the
                // real axis, so its relative error is below (r(v − u)/4π)⁶ ≤ 1e-18.
                const double h = 0.5 * (v - u), e = h * std::sqrt(0.6);
                const double f0 = mu(t, mid - e), f1 = mu(t, mid), f2 = mu(t, mid + e);
                r.area = t.k * h * (5.0 * (f0 + f2) + 8.0 * f1) / 9.0;
                r.moment = t.k * h * (5.0 * (f0 * (mid - e) + f2 * (mid + e)) + 8.0 * f1 * mid) / 9.0;
                return r;
            }
            const double g = s.rising * (mid - s.left) - s.falling * (mid - s.right);
            const bool upper = s.rising * (mid - s.left) > 0.0 && s.falling * (mid - s.right) > 0.0;
            const double sign = (g >= 0.0 ? 1.0 : -1.0) * (upper ? -1.0 : 1.0);
            double a1 = 0.0, m1 = 0.0, a2 = 0.0, m2 = 0.0;
            if (s.rising == 0.0) { a1 = 0.5 * (v - u); m1 = 0.25 * (v - u) * (v + u); }
            else sigmoid_moments(s.left, upper ? -s.rising : s.rising, u, v, a1, m1);
            if (s.falling == 0.0) { a2 = 0.5 * (v - u); m2 = 0.25 * (v - u) * (v + u); }
            else sigmoid_moments(s.right, upper ? -s.falling : s.falling, u, v, a2, m2);
            r.area = t.k * sign * (a1 - a2);
            r.moment = t.k * sign * (m1 - m2);
            return r;
        }
        case Kind::concave: {
            // C/(a − x) rising (x < end), C/(x − a) falling (x > end), a = 2·end − inflection:
            // ∫ = C·ln, and ∫(x − a)μ = ∓C·(v − u)
            const auto& s = *std::get_if<model::Concave>(t.shape);
            const double a = 2.0 * s.end - s.inflection;
            const bool rising = s.inflection <= s.end;
            const double c = std::abs(s.end - s.inflection);
            const double area = rising ? c * std::log1p((v - u) / (a - v)) : c * std::log1p((v - u) / (u - a));
            r.area = t.k * area;
            r.moment = t.k * (a * area + (rising ? -c : c) * (v - u));
            return r;
        }
        case Kind::bell: {
            if (t.bell_power < 2) break;
            // 1/(1 + tᵖ), t = |x − c|/w on one side of c: the partial-fraction moments
            const auto& s = *std::get_if<model::Bell>(t.shape);
            const double w = std::abs(s.width);
            const bool right = mid >= s.center;
            const double near = std::max(0.0, (right ? u - s.center : s.center - v) / w);
            const double far = std::max(near, (right ? v - s.center : s.center - u) / w);
            double f = 0.0, g = 0.0;
            // the prepared tables where the piece starts below their end and is not so short that
            // differencing its antiderivatives would lose more than the closed form's rounding
            if (t.bell_table && near < bell_tail_end(*t.bell_table) && far - near >= 1e-4)
                bell_table_moments(*t.bell_table, near, far, f, g);
            else
                bell_moments(t.bell_power, near, far, f, g);
            const double area = w * f, first = w * w * g;
            r.area = t.k * area;
            r.moment = t.k * (s.center * area + (right ? first : -first));
            return r;
        }
        default: break;
        }
        // Bell (2·slope not an integer in [2, 64]), SigmoidProduct: adaptive, started on the term's transition points (where a Bell
        // or a factor sigmoid is 0.99, 0.5 and 0.01) so that the steep parts get their own panels.
        std::array<double, 8> cuts{};
        std::size_t nc = 0;
        const auto cut = [&](double x) { if (x > u && x < v && nc < cuts.size()) cuts[nc++] = x; };
        if (t.kind == Kind::bell) {
            const auto& b = *std::get_if<model::Bell>(t.shape);
            for (double level : {0.99, 0.5, 0.01}) {
                const double d = std::abs(b.width) * std::pow(1.0 / level - 1.0, 0.5 / b.slope);
                cut(b.center - d);
                cut(b.center + d);
            }
        } else if (t.kind == Kind::sigmoid_product) {
            const auto& s = *std::get_if<model::SigmoidProduct>(t.shape);
            const double dl = std::log(99.0) / std::abs(s.rising), dr = std::log(99.0) / std::abs(s.falling);
            cut(s.left - dl); cut(s.left); cut(s.left + dl);
            cut(s.right - dr); cut(s.right); cut(s.right + dr);
        }
        std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(nc));
        const auto f = [&t](double x) { return value(t, x); };
        double a = u;
        r.exact = false;
        for (std::size_t i = 0; i <= nc; ++i) {
            const double b = i < nc ? cuts[i] : v;
            if (b > a) {
                const Moments m = adaptive(f, a, b);
                r.area += m.area;
                r.moment += m.moment;
                r.error += m.error;
            }
            a = b;
        }
        return r;
    }
};

// ---------------------------------------------------------------------------------------------
// The envelope sweep.

struct Piece {
    double u, v;
    std::size_t term;    // the one term that forms the envelope on the piece
    bool constant;       // the term is constant on the piece, at value c
    double c;
    double area;
};

struct Engine {
    std::array<Term, max_terms> terms;
    std::size_t n = 0;
    double low = 0.0, high = 1.0;
    Quadrature quad{};
    std::array<Piece, max_pieces> pieces;
    std::size_t n_pieces = 0;
    bool overflow = false;
    Moments total{};

    /// Moments of a piece on [u, v] ⊆ [piece.u, piece.v].
    Moments integrate(const Piece& p, double u, double v) const noexcept {
        const Term& t = terms[p.term];
        if (p.constant) {
            Moments m;
            m.area = p.c * (v - u);
            m.moment = p.c * (v - u) * 0.5 * (u + v);
            return m;
        }
        return quad.single(t, u, v);
    }

    /// Whether μ on a piece can reach the general method's tail cut: it counts a Gaussian,
    /// GaussianProduct, Spike or Sigmoid below 1e-17 as 0, so an output whose every piece lies
    /// below it is empty there, and is here too (NaN, then DEFAULT).
    [[nodiscard]] bool reaches_cut(const Term& t, bool constant) const noexcept {
        if (constant) return true; // clipped or on a plateau
        const double m = std::max(t.vl, t.vr) / t.k;
        const bool cut = t.kind == Kind::gaussian || t.kind == Kind::gauss_product || t.kind == Kind::spike ||
                         t.kind == Kind::sigmoid;
        return cut ? m >= 1e-17 : m > 0.0;
    }
    bool visible = false;

    [[gnu::always_inline]] void add_piece(double u, double v, std::size_t term, bool constant) noexcept {
        if (!(v > u)) return;
        const Piece p{u, v, term, constant, terms[term].vl, 0.0};
        add_piece(p, integrate(p, u, v));
    }

    /// A piece whose moments m are known.
    [[gnu::always_inline]] void add_piece(const Piece& piece, const Moments& m) noexcept {
        visible = visible || reaches_cut(terms[piece.term], piece.constant);
        record(piece, m);
    }

    // The sweep's last piece, not integrated yet (term max_terms: none). The next piece extends it
    // when it continues the same term on the same own interval (px[cursor], px[cursor + 1]), where
    // the term is one formula, or continues the same constant: one integration where the term leads
    // over several base intervals (on AllTerms a Concave's tail, between the breakpoints of terms
    // below it), instead of one per base interval.
    Piece pending{0.0, 0.0, max_terms, false, 0.0, 0.0};
    std::size_t pending_own = 0;

    /// add_piece() for the sweep, on the current base interval (where terms[term] is as the sweep
    /// set it: its cursor, and its values vl, vr).
    void sweep_piece(double u, double v, std::size_t term, bool constant) noexcept {
        if (!(v > u)) return;
        const Term& t = terms[term];
        visible = visible || reaches_cut(t, constant);
        if (pending.term == term && pending.v == u && pending.constant == constant &&
            (constant ? pending.c == t.vl : pending_own == t.cursor)) {
            pending.v = v;
            return;
        }
        flush_pending();
        pending = Piece{u, v, term, constant, t.vl, 0.0};
        pending_own = t.cursor;
    }

    void flush_pending() noexcept {
        if (pending.term == max_terms) return;
        record(pending, integrate(pending, pending.u, pending.v));
        pending.term = max_terms;
    }

    void record(const Piece& piece, const Moments& m) noexcept {
        if (n_pieces == max_pieces) { overflow = true; return; }
        Piece& p = pieces[n_pieces++];
        p = piece;
        p.area = m.area;
        total.area += m.area;
        total.moment += m.moment;
        total.error += m.error;
        total.exact = total.exact && m.exact;
    }

    /// Integrates every piece again to `tol_density` per unit length (when lower than quad's).
    void reintegrate(double tol_density) noexcept {
        quad.tol_density = std::min(quad.tol_density, tol_density);
        total = {};
        for (std::size_t i = 0; i < n_pieces; ++i) {
            Piece& p = pieces[i];
            const Moments m = integrate(p, p.u, p.v);
            p.area = m.area;
            total.area += m.area;
            total.moment += m.moment;
            total.error += m.error;
            total.exact = total.exact && m.exact;
        }
    }

    /// Cosines of one width, or Bells of one width and slope, all with one k (MIN with equal heights,
    /// or PROD with equal products): as φ decreases in |x − c|, min(clipᵢ, k·φ(|x − cᵢ|)) =
    /// k·φ(max(|x − cᵢ|, rᵢ)) with rᵢ the distance where k·φ = clipᵢ (0 when the clip is not
    /// reached), so the envelope is k·φ(D(x)) with D = minᵢ max(|x − cᵢ|, rᵢ), piecewise linear with
    /// slopes −1, 0 and 1. The leaders follow the order of the centres, each from where it passes
    /// the one before (a closed form in the centres and radii), and each leader's stretch is at most
    /// three pieces: its sides and its top, a Cosine's sides ending at cᵢ ± w/2. No membership is
    /// evaluated, and each maximal piece is integrated once. False when the terms are not of that
    /// form (then the sweep runs).
    bool symmetric_envelope() noexcept {
        constexpr std::size_t max_symmetric = 8;
        if (n == 0 || n > max_symmetric) return false;
        const Term& first = terms[0];
        if (first.kind != Kind::cosine && first.kind != Kind::bell) return false;
        double c0 = 0.0, w0 = 0.0, param0 = 0.0;
        symmetric_form(first, c0, w0, param0);
        std::array<double, max_symmetric> centre, radius, phi_clip;
        for (std::size_t i = 0; i < n; ++i) {
            const Term& t = terms[i];
            double w = 0.0, param = 0.0;
            if (t.kind != first.kind || t.k != first.k || !symmetric_form(t, centre[i], w, param) || w != w0 ||
                param != param0)
                return false;
            const double l = t.clip / t.k;
            if (!(l < 1.0)) radius[i] = 0.0;
            else if (t.kind == Kind::cosine) {
                // ½(1 + cos θ) = l at θ = 2 asin √(1 − l) from the centre, φ = π − θ = 2 asin √l from
                // the support's end: each the smaller of the two where it is accurate
                const double near = 2.0 * std::asin(std::sqrt(l <= 0.5 ? l : 1.0 - l));
                phi_clip[i] = l <= 0.5 ? near : std::numbers::pi - near;
                radius[i] = (std::numbers::pi - phi_clip[i]) * w / (2.0 * std::numbers::pi);
            } else
                radius[i] = bell_radius(t, l);
            if (!(radius[i] >= 0.0) || !std::isfinite(radius[i])) return false;
        }
        const bool cosine = first.kind == Kind::cosine;
        const double support = 0.5 * w0; // a Cosine's half-width: 0 beyond it
        // With gᵢ(x) = max(|x − cᵢ|, rᵢ) and cᵢ < cⱼ, the set where gⱼ ≤ gᵢ is a ray [t, ∞):
        // |x − cⱼ| ≤ max(|x − cᵢ|, rᵢ) from a = min((cᵢ + cⱼ)/2, cⱼ − rᵢ) on, and rⱼ ≤ gᵢ(x) there
        // everywhere when rⱼ ≤ rᵢ, else from cᵢ + rⱼ on (docs/numerics.md, "One symmetric shape"). So
        // the leaders follow the centres' order, and the envelope is a stack of them, each leading
        // from the point where it passes the one before (popped when that is not after its own
        // start). Of terms with one centre, the one of smallest radius lies below the others.
        constexpr std::uint8_t centre_at = max_symmetric, support_at = max_symmetric + 1, unknown_at = max_symmetric + 2;
        std::array<std::uint8_t, max_symmetric> order;
        for (std::size_t i = 0; i < n; ++i) { // insertion sort by centre
            std::size_t j = i;
            for (; j > 0 && centre[order[j - 1]] > centre[i]; --j) order[j] = order[j - 1];
            order[j] = static_cast<std::uint8_t>(i);
        }
        // A leader from `from` on, where D = r_at when `at` is a radius index (a Cosine's angle there
        // is then known, φ_at), else unknown_at.
        struct Lead {
            double from;
            std::uint8_t term, at;
        };
        std::array<Lead, max_symmetric> stack;
        std::size_t top = 0;
        for (std::size_t q = 0; q < n; ++q) {
            const std::size_t j = order[q];
            Lead lead{-inf, static_cast<std::uint8_t>(j), unknown_at};
            bool below = true;
            while (top > 0) {
                const std::size_t i = stack[top - 1].term;
                if (centre[i] == centre[j]) {
                    if (radius[j] >= radius[i]) { below = false; break; }
                    --top;
                    continue;
                }
                double t = 0.5 * (centre[i] + centre[j]);
                std::uint8_t at = unknown_at;
                if (centre[j] - radius[i] < t) { t = centre[j] - radius[i]; at = static_cast<std::uint8_t>(i); }
                if (radius[j] > radius[i] && centre[i] + radius[j] > t) { t = centre[i] + radius[j]; at = static_cast<std::uint8_t>(j); }
                if (t <= stack[top - 1].from) { --top; continue; }
                lead.from = t;
                lead.at = at;
                break;
            }
            if (below) stack[top++] = lead;
        }
        // A Cosine's side by cosine_angle(), with φ, sin φ and cos φ known at the clip points
        // (sin²(φ/2) = l), the centre and the support's ends.
        const double omega = 2.0 * std::numbers::pi / w0;
        const auto angle = [&](double x, std::size_t i, std::size_t at) {
            if (at < max_symmetric) {
                const double l = terms[at].clip / terms[at].k;
                return cosine_angle(phi_clip[at], 2.0 * std::sqrt(l * (1.0 - l)), 1.0 - 2.0 * l);
            }
            if (at == centre_at) return cosine_angle(std::numbers::pi, 0.0, -1.0);
            if (at == support_at) return CosineAngle{0.0, 0.0};
            const double phi = std::max(0.0, std::numbers::pi - omega * std::abs(x - centre[i]));
            return cosine_angle(phi, std::sin(phi), std::cos(phi));
        };
        const auto side = [&](std::size_t i, double u, std::size_t at_u, double v, std::size_t at_v, bool right) {
            if (!(v > u)) return;
            Term& t = terms[i];
            t.vl = t.vr = t.k; // only whether it is visible reads them on such a piece
            if (!cosine) { add_piece(u, v, i, false); return; }
            // ½k(1 − cos φ) with x = e ∓ φ/ω, e the support's end on the piece's side: ∫ = ½k·ΔG/ω,
            // ∫x = ½k(e·ΔG ∓ ΔH/ω)/ω, Δ from the end nearer e to the other
            const CosineAngle au = angle(u, i, at_u), av = angle(v, i, at_v);
            const double e = right ? centre[i] + support : centre[i] - support;
            const double dg = right ? au.g - av.g : av.g - au.g, dh = right ? au.h - av.h : av.h - au.h;
            Moments m;
            m.area = 0.5 * t.k * dg / omega;
            m.moment = 0.5 * t.k * (e * dg + (right ? -dh : dh) / omega) / omega;
            add_piece(Piece{u, v, i, false, t.vl, 0.0}, m);
        };
        // Each leader's stretch in [low, high]: its left side (on a Cosine's support), its top
        // [cᵢ − rᵢ, cᵢ + rᵢ] at the clip, its right side.
        for (std::size_t s = 0; s < top; ++s) {
            const std::size_t i = stack[s].term;
            double u = stack[s].from, v = s + 1 < top ? stack[s + 1].from : inf;
            std::size_t at_u = stack[s].at, at_v = s + 1 < top ? stack[s + 1].at : unknown_at;
            if (!(u > low)) { u = low; at_u = unknown_at; }
            if (!(v < high)) { v = high; at_v = unknown_at; }
            if (!(v > u)) continue;
            const double c = centre[i], r = radius[i], lo = c - r, hi = c + r;
            const std::size_t at_top = r > 0.0 ? i : centre_at;
            if (u < lo) {
                double a = u;
                std::size_t at_a = at_u;
                if (cosine && a < c - support) { a = c - support; at_a = support_at; }
                if (v <= lo) side(i, a, at_a, v, at_v, false);
                else side(i, a, at_a, lo, at_top, false);
            }
            if (r > 0.0 && v > lo && u < hi) {
                Term& t = terms[i];
                t.vl = t.vr = t.clip;
                add_piece(std::max(u, lo), std::min(v, hi), i, true);
            }
            if (v > hi) {
                double b = v;
                std::size_t at_b = at_v;
                if (cosine && b > c + support) { b = c + support; at_b = support_at; }
                if (u >= hi) side(i, u, at_u, b, at_b, true);
                else side(i, hi, at_top, b, at_b, true);
            }
        }
        return true;
    }

    /// The terms' own breakpoints, with the clip crossings, and their values (the own breakpoints
    /// and μ there from prepare_curved() when it has them: the same numbers).
    [[gnu::always_inline]] bool prepare(TNorm act) noexcept {
        std::array<double, max_own> own_x, own_l, own_r; // uninitialised: filled by own_intervals
        for (std::size_t j = 0; j < n; ++j) {
            Term& t = terms[j];
            const double* xs = t.own_x;
            const double* mu_l = t.own_mu_l;
            const double* mu_r = t.own_mu_r;
            std::size_t m = t.own_n;
            if (m == 0) {
                m = own_intervals(t, low, high, own_x.data(), own_l.data(), own_r.data());
                xs = own_x.data();
                mu_l = own_l.data();
                mu_r = own_r.data();
            }
            t.np = 0;
            for (std::size_t i = 0; i + 1 < m; ++i) {
                const double p = xs[i], q = xs[i + 1];
                const double d = 1e-12 * (q - p);
                const double pp = p + d, qq = q - d;
                const double gp = t.k * mu_l[i], gq = t.k * mu_r[i];
                if (std::isnan(gp) || std::isnan(gq)) return false;
                if (t.np + 2 >= max_own) return false;
                t.px[t.np] = p;
                const bool crosses = act == TNorm::minimum &&
                                     ((gp < t.clip && gq > t.clip) || (gp > t.clip && gq < t.clip));
                if (crosses) {
                    const double x = level_crossing(t, t.clip, p, q, pp, qq, gp, gq);
                    if (x > p && x < q) {
                        t.in_l[t.np] = std::min(t.clip, gp);
                        t.in_r[t.np] = t.clip;
                        ++t.np;
                        t.px[t.np] = x;
                        t.in_l[t.np] = t.clip;
                        t.in_r[t.np] = std::min(t.clip, gq);
                        ++t.np;
                        continue;
                    }
                }
                t.in_l[t.np] = std::min(t.clip, gp);
                t.in_r[t.np] = std::min(t.clip, gq);
                ++t.np;
            }
            t.px[t.np++] = high;
            t.cursor = 0;
        }
        return true;
    }

    /// Under MAX, leaves out the terms that the sweep would never take as candidates: every term is at least
    /// min(l, r) on each own interval (monotonic there, l and r its values just inside the ends), so
    /// the sweep's floor on every base interval is at least G = maxⱼ min over its own intervals, and
    /// a term whose max(l, r) stays below G·(1 − 1e-12) fails the sweep's coarse test everywhere.
    /// Without them the sweep has fewer terms and base intervals (on AllTerms the Concaves' tails
    /// keep G near 0.09, and most terms with small degrees stay below it). `own`: before prepare(),
    /// from the prepared own intervals, min(clip, k·μ) at their ends as prepare() computes them (its
    /// clip crossings add only values between those), so that the terms left out need no clip
    /// crossings; false when a term has none prepared or a value is NaN (then prepare() decides).
    /// Otherwise after prepare(), from in_l and in_r.
    bool drop_below_floor(bool own) noexcept {
        double global_floor = 0.0;
        std::array<double, max_terms> top; // uninitialised: the first n are set
        for (std::size_t j = 0; j < n; ++j) {
            const Term& t = terms[j];
            double lowest = inf, highest = 0.0;
            if (own) {
                // k·μ is monotonic in μ (k > 0), so min(clip, k·min μ) is the smallest of the
                // min(clip, k·μ) at the prepared points, bit for bit, and likewise the largest
                if (t.own_n == 0 || std::isnan(t.own_min) || std::isnan(t.own_max)) return false;
                lowest = std::min(t.clip, t.k * t.own_min);
                highest = std::min(t.clip, t.k * t.own_max);
            }
            for (std::size_t i = 0; !own && i + 1 < t.np; ++i) {
                const double l = t.in_l[i], r = t.in_r[i];
                lowest = std::min(lowest, std::min(l, r));
                highest = std::max(highest, std::max(l, r));
            }
            global_floor = std::max(global_floor, lowest);
            top[j] = highest;
        }
        const double cut = global_floor - 1e-12 * global_floor;
        std::size_t kept = 0;
        for (std::size_t j = 0; j < n; ++j) {
            if (!(top[j] > 0.0 && top[j] >= cut)) continue;
            if (kept != j) terms[kept] = terms[j];
            ++kept;
        }
        n = kept;
        return true;
    }

    /// The value of a candidate at x in the current base interval: a constant one's (it is
    /// monotonic there, with equal values just inside both ends) without evaluating it.
    [[nodiscard]] static double on_interval(const Term& t, double x) noexcept { return t.constant ? t.vl : value(t, x); }

    /// Candidate cut points of the envelope between terms i and j on (a, b); false when they
    /// may cross more than once and no closed form finds the crossings.
    bool crossings(const Term& ti, const Term& tj, double a, double b, double aa, double bb, double* out,
                   std::size_t& nc) const noexcept {
        const double dl = ti.vl - tj.vl, dr = ti.vr - tj.vr;
        const int si = ti.constant ? 0 : (ti.vr > ti.vl ? 1 : -1);
        const int sj = tj.constant ? 0 : (tj.vr > tj.vl ? 1 : -1);
        if (si == 0 && sj == 0) return true;
        if (nc + 2 > max_cuts) return false;
        // Two Gaussians: ln kᵢ − (x − mᵢ)²/2σᵢ² = ln kⱼ − (x − mⱼ)²/2σⱼ², a quadratic in
        // t = x − mᵢ (any directions).
        const double mid = 0.5 * (a + b);
        double mi = 0.0, sdi = 0.0, mj = 0.0, sdj = 0.0, gi = 1.0, gj = 1.0;
        if (si != 0 && sj != 0 && gaussian_at(ti, mid, mi, sdi, gi) && gaussian_at(tj, mid, mj, sdj, gj)) {
            const double ai = 0.5 / (sdi * sdi), aj = 0.5 / (sdj * sdj), dm = mj - mi;
            const std::size_t before = nc;
            quadratic_roots(aj - ai, -2.0 * aj * dm, aj * dm * dm + std::log(ti.k * gi / (tj.k * gj)), a - mi, b - mi,
                            out, nc);
            for (std::size_t i = before; i < nc; ++i) out[i] += mi;
            return true;
        }
        // A Gaussian (or a Gaussian side) and a Spike, e^{−α|x − c|}: ln kᵢ − (x − m)²/2σ² = ln kⱼ −
        // α·side·(x − c) on the piece's side of c, a quadratic in t = x − m.
        if (si != 0 && sj != 0 && (ti.kind == Kind::spike || tj.kind == Kind::spike)) {
            const Term& g = ti.kind == Kind::spike ? tj : ti;
            const Term& sp = ti.kind == Kind::spike ? ti : tj;
            if (gaussian_at(g, mid, mi, sdi, gi)) {
                const auto& spike = *std::get_if<model::Spike>(sp.shape);
                const double alpha = 10.0 / std::abs(spike.width), side = mid >= spike.center ? 1.0 : -1.0;
                const double ratio = std::log(g.k * gi / sp.k);
                const std::size_t before = nc;
                quadratic_roots(0.5 / (sdi * sdi), -alpha * side, -alpha * side * (mi - spike.center) - ratio, a - mi,
                                b - mi, out, nc);
                for (std::size_t i = before; i < nc; ++i) out[i] += mi;
                return true;
            }
        }
        // A straight segment and a Concave (a hyperbola K/(σ(x − p)), σ = 1 falling, −1 rising):
        // with t = x − p and the segment L = αt + β through its values just inside the ends,
        // L = K/(σt) is the quadratic σαt² + σβt − K = 0 (any directions). A quadratic piece (Pi,
        // S, Z) q(s) = q₂s² + q₁s + q₀, s = (x − mid)/h, interpolated at the ends and the middle as
        // for two polynomials below: q·σ(m + hs) = K, m = mid − p, is a cubic in s.
        if (si != 0 && sj != 0 &&
            ((ti.kind == Kind::polynomial && tj.kind == Kind::concave) ||
             (tj.kind == Kind::polynomial && ti.kind == Kind::concave))) {
            const Term& poly = ti.kind == Kind::polynomial ? ti : tj;
            const Term& hyper = ti.kind == Kind::polynomial ? tj : ti;
            const auto& c = *std::get_if<model::Concave>(hyper.shape);
            const double p = 2.0 * c.end - c.inflection, sigma = c.inflection > c.end ? 1.0 : -1.0;
            const double big_k = hyper.k * std::abs(c.end - c.inflection);
            const std::size_t before = nc;
            if (poly.linear) {
                const double alpha = (poly.vr - poly.vl) / (bb - aa), beta = poly.vl + alpha * (p - aa);
                quadratic_roots(sigma * alpha, sigma * beta, -big_k, a - p, b - p, out, nc);
                for (std::size_t i = before; i < nc; ++i) out[i] += p;
                return true;
            }
            const double half = 0.5 * (bb - aa), fm = value(poly, mid);
            const double q2 = 0.5 * (poly.vl + poly.vr) - fm, q1 = 0.5 * (poly.vr - poly.vl), q0 = fm;
            const double m = mid - p;
            cubic_roots(sigma * q2 * half, sigma * (q2 * m + q1 * half), sigma * (q1 * m + q0 * half), sigma * q0 * m - big_k,
                        (a - mid) / half, (b - mid) / half, out, nc);
            for (std::size_t i = before; i < nc; ++i) out[i] = mid + half * out[i];
            return true;
        }
        if (si == 0 || sj == 0 || si != sj) {
            // a constant and a monotonic term, or two of opposite directions: at most one crossing
            if ((dl < 0.0 && dr > 0.0) || (dl > 0.0 && dr < 0.0)) {
                double x;
                if (si == 0) x = level_crossing(tj, ti.vl, a, b, aa, bb, tj.vl, tj.vr);
                else if (sj == 0) x = level_crossing(ti, tj.vl, a, b, aa, bb, ti.vl, ti.vr);
                else x = find_root([&](double y) { return value(ti, y) - value(tj, y); }, aa, bb, dl, dr);
                if (x > a && x < b) out[nc++] = x;
            }
            return true;
        }
        // Two polynomials of degree ≤ 2: their difference interpolated at three points.
        if (ti.kind == Kind::polynomial && tj.kind == Kind::polynomial) {
            const double fm = value(ti, mid) - value(tj, mid);
            // q(t) on t ∈ [−1, 1] through (−1, dl), (0, fm), (1, dr), t = (x − mid)/half
            const double half = 0.5 * (bb - aa);
            const double qa = 0.5 * (dl + dr) - fm, qb = 0.5 * (dr - dl), qc = fm;
            const std::size_t before = nc;
            quadratic_roots(qa, qb, qc, -1.0, 1.0, out, nc);
            for (std::size_t i = before; i < nc; ++i) out[i] = mid + half * out[i];
            return true;
        }
        // φ(|x − c|/w) shapes of one kind and one k: the crossings are where the scaled distances
        // agree, (x − cᵢ)/wᵢ = ±(x − cⱼ)/wⱼ.
        double ci = 0.0, wi = 0.0, pi = 0.0, cj = 0.0, wj = 0.0, pj = 0.0;
        if (ti.kind == tj.kind && ti.k == tj.k && symmetric_form(ti, ci, wi, pi) && symmetric_form(tj, cj, wj, pj) &&
            pi == pj) {
            for (double sign : {1.0, -1.0}) {
                const double den = wj - sign * wi;
                if (den == 0.0) continue;
                const double x = (ci * wj - sign * cj * wi) / den;
                if (x > a && x < b) out[nc++] = x;
            }
            return true;
        }
        if (ti.kind == Kind::sigmoid && tj.kind == Kind::sigmoid && ti.k == tj.k) {
            const auto& s = *std::get_if<model::Sigmoid>(ti.shape);
            const auto& r = *std::get_if<model::Sigmoid>(tj.shape);
            if (s.slope != r.slope) {
                const double x = (s.slope * s.inflection - r.slope * r.inflection) / (s.slope - r.slope);
                if (x > a && x < b) out[nc++] = x;
            }
            return true;
        }
        if (ti.kind == Kind::concave && tj.kind == Kind::concave) {
            // kᵢCᵢ/|aᵢ − x| = kⱼCⱼ/|aⱼ − x| on one side of both poles: a linear equation
            const auto& s = *std::get_if<model::Concave>(ti.shape);
            const auto& r = *std::get_if<model::Concave>(tj.shape);
            const double ci = ti.k * std::abs(s.end - s.inflection), cj = tj.k * std::abs(r.end - r.inflection);
            const double ai = 2.0 * s.end - s.inflection, aj = 2.0 * r.end - r.inflection;
            if (ci != cj) {
                const double x = (ci * aj - cj * ai) / (ci - cj);
                if (x > a && x < b) out[nc++] = x;
            }
            return true;
        }
        // A log-concave term and a log-convex one (a Concave, a hyperbola; or a Spike, log-linear on
        // each side): ln fᵢ − ln fⱼ is concave, so they cross at most twice, once on each side of
        // the maximum of fᵢ/fⱼ.
        const auto log_convex = [](Kind k) { return k == Kind::concave || k == Kind::spike; };
        const bool concave_j = log_convex(tj.kind) && log_concave(ti.kind);
        const bool concave_i = !concave_j && log_convex(ti.kind) && log_concave(tj.kind);
        if (concave_i || concave_j) {
            const Term& f = concave_j ? ti : tj;
            const Term& g = concave_j ? tj : ti;
            const auto diff = [&](double y) { return value(f, y) - value(g, y); };
            const double el = concave_j ? dl : -dl, er = concave_j ? dr : -dr; // f − g at aa, bb
            if ((el < 0.0 && er > 0.0) || (el > 0.0 && er < 0.0)) {
                const double x = find_root(diff, aa, bb, el, er);
                if (x > a && x < b) out[nc++] = x;
                return true;
            }
            if (el >= 0.0 && er >= 0.0) return true; // a concave function above 0 at both ends
            // f/g is unimodal: golden-section search for a point where f > g, stopped once
            // below_on() shows that ψ = ln(f/g) < 0 on [lo, hi] (where the maximum lies)
            const double r = 0.5 * (std::sqrt(5.0) - 1.0);
            double lo = aa, hi = bb;
            double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
            const auto ratio = [&](double y) { return value(f, y) / value(g, y); };
            double y1 = ratio(x1), y2 = ratio(x2);
            const double fa = concave_j ? ti.vl : tj.vl, ga = concave_j ? tj.vl : ti.vl;
            const double fb = concave_j ? ti.vr : tj.vr, gb = concave_j ? tj.vr : ti.vr;
            double y_lo = fa / ga, y_hi = fb / gb;
            for (int it = 0; it < 80 && y1 <= 1.0 && y2 <= 1.0 && (hi - lo) > 1e-13 * (bb - aa); ++it) {
                if (it % 2 == 1 && below_on(lo, x1, x2, hi, y_lo, y1, y2, y_hi)) break;
                if (y1 < y2) { lo = x1; y_lo = y1; x1 = x2; y1 = y2; x2 = lo + r * (hi - lo); y2 = ratio(x2); }
                else { hi = x2; y_hi = y2; x2 = x1; y2 = y1; x1 = hi - r * (hi - lo); y1 = ratio(x1); }
            }
            if (!(std::isfinite(y1) && std::isfinite(y2))) return false;
            if (y1 <= 1.0 && y2 <= 1.0) return true; // f stays below g
            const double top = y1 > 1.0 ? x1 : x2;
            const double ft = diff(top);
            for (const auto& [p, fp] : {std::pair{aa, el}, std::pair{bb, er}}) {
                const double x = find_root(diff, p, top, fp, ft);
                if (x > a && x < b) out[nc++] = x;
            }
            return true;
        }
        return false;
    }

    /// Whether a concave ψ with ψ(pₖ) = ln yₖ at p₀ < p₁ < p₂ < p₃ is below 0 on [p₀, p₃]: a concave
    /// function lies below the extension of any chord outside the chord's interval, so ψ is below
    /// the line through p₁, p₂ on [p₀, p₁] and [p₂, p₃], and below both the line through p₀, p₁ and
    /// the one through p₂, p₃ on [p₁, p₂] (their minimum is largest where they meet or at an end).
    [[nodiscard]] static bool below_on(double p0, double p1, double p2, double p3, double y0, double y1, double y2,
                                       double y3) noexcept {
        const double q0 = std::log(y0), q1 = std::log(y1), q2 = std::log(y2), q3 = std::log(y3);
        if (!(std::isfinite(q0) && std::isfinite(q1) && std::isfinite(q2) && std::isfinite(q3))) return false;
        if (!(p0 < p1 && p1 < p2 && p2 < p3)) return false;
        const auto line = [](double u, double qu, double v, double qv, double x) {
            return qu + (qv - qu) * (x - u) / (v - u);
        };
        double bound = std::max(line(p1, q1, p2, q2, p0), line(p1, q1, p2, q2, p3));
        const double l01_1 = q1, l01_2 = line(p0, q0, p1, q1, p2);
        const double l23_1 = line(p2, q2, p3, q3, p1), l23_2 = q2;
        bound = std::max({bound, std::min(l01_1, l23_1), std::min(l01_2, l23_2)});
        const double d1 = l01_1 - l23_1, d2 = l01_2 - l23_2;
        if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
            bound = std::max(bound, l01_1 + (l01_2 - l01_1) * d1 / (d1 - d2)); // where they meet
        return bound < 0.0;
    }

    /// Term i leads at xl and term j at xr (the ends of one cell of uncertain_interval()): their
    /// crossing r is a cut. When a third candidate
    /// beats both at r, it leads around r, and each side is resolved in turn.
    void leader_change(std::size_t i, std::size_t j, double xl, double xr, const std::size_t* cand, std::size_t nc,
                       double* cut, std::size_t& n_cut, std::size_t cap, int depth) const noexcept {
        if (n_cut >= cap) return;
        const Term& ti = terms[i];
        const Term& tj = terms[j];
        const auto diff = [&](double y) { return value(ti, y) - value(tj, y); };
        const double fl = diff(xl), fr = diff(xr);
        if (!(fl > 0.0 && fr < 0.0)) return;
        const double r = find_root(diff, xl, xr, fl, fr);
        const double at = std::max(value(ti, r), value(tj, r));
        std::size_t m = max_terms;
        double best = at;
        for (std::size_t c = 0; c < nc; ++c) {
            const double y = on_interval(terms[cand[c]], r);
            if (y > best) { best = y; m = cand[c]; }
        }
        if (m == max_terms || depth > 8) {
            cut[n_cut++] = r;
            return;
        }
        leader_change(i, m, xl, r, cand, nc, cut, n_cut, cap, depth + 1);
        leader_change(m, j, r, xr, cand, nc, cut, n_cut, cap, depth + 1);
    }

    /// An upper bound on |d/dx value(t, x)| on [x0, x1] inside the current base interval, where t
    /// is monotonic and unclipped or constant, given its values y0, y1 at the ends; inf when none
    /// is known. (Clipping only lowers the slope.)
    [[nodiscard]] static double slope_bound(const Term& t, double x0, double x1, double y0, double y1) noexcept {
        // the largest μ(1 − μ) on an interval where μ runs monotonically from m0 to m1 (a hair
        // above, for rounding)
        const auto hump = [](double m0, double m1) {
            if ((m0 - 0.5) * (m1 - 0.5) <= 0.0) return 0.25;
            return std::max(m0 * (1.0 - m0), m1 * (1.0 - m1)) * (1.0 + 1e-12);
        };
        if (t.constant) return 0.0;
        const double e = std::sqrt(std::numbers::e);
        switch (t.kind) {
        case Kind::polynomial:
            // straight: the secant; a monotonic quadratic: at most twice it (its derivative is linear)
            return (t.linear ? 1.0 : 2.0) * std::abs(y1 - y0) / (x1 - x0);
        case Kind::gaussian:
        case Kind::gauss2:
        case Kind::gauss_product: {
            // (k·scale/σ)·τe^{−τ²/2}, τ = |x − m|/σ on one side of m: largest at τ = 1 or at the
            // end nearer it (Gauss2 and GaussianProduct are one Gaussian on each of their pieces)
            double mean = 0.0, sd = 1.0, scale = 1.0;
            if (!gaussian_at(t, 0.5 * (x0 + x1), mean, sd, scale)) return inf;
            const double t0 = std::abs(x0 - mean) / sd, t1 = std::abs(x1 - mean) / sd;
            const auto h = [](double tau) { return tau * std::exp(-0.5 * tau * tau); };
            const bool peak = (t0 - 1.0) * (t1 - 1.0) <= 0.0;
            return t.k * scale / sd * (peak ? 1.0 / e : std::max(h(t0), h(t1)) * (1.0 + 1e-12));
        }
        case Kind::bell: {
            // p·sᵖ⁻¹/(1 + sᵖ)² ≤ (p + 1)²/(4p) for p = 2·slope ≥ 1 (a cusp at the centre below)
            const auto& b = *std::get_if<model::Bell>(t.shape);
            const double p = 2.0 * b.slope;
            return p >= 1.0 ? t.k * (p + 1.0) * (p + 1.0) / (4.0 * p * std::abs(b.width)) : inf;
        }
        case Kind::cosine: {
            // (2π/w)·√(μ(1 − μ)): largest where μ = ½, or at the end nearer it
            const double w = std::get_if<model::Cosine>(t.shape)->width;
            return t.k * 2.0 * std::numbers::pi / w * std::sqrt(std::min(0.25, hump(y0 / t.k, y1 / t.k)));
        }
        case Kind::sigmoid: // |s|·μ(1 − μ), likewise
            return t.k * std::abs(std::get_if<model::Sigmoid>(t.shape)->slope) * std::min(0.25, hump(y0 / t.k, y1 / t.k));
        case Kind::sigmoid_product: {
            const auto& g = *std::get_if<model::SigmoidProduct>(t.shape);
            return t.k * 0.25 * (std::abs(g.rising) + std::abs(g.falling));
        }
        case Kind::sigmoid_difference: {
            // |s₁' − s₂'| ≤ |r₁|·s₁(1 − s₁) + |r₂|·s₂(1 − s₂), each sigmoid monotonic
            const auto& g = *std::get_if<model::SigmoidDifference>(t.shape);
            const auto part = [&](double c, double r) {
                return std::abs(r) * std::min(0.25, hump(shapes::sigmoid(x0, c, r), shapes::sigmoid(x1, c, r)));
            };
            return t.k * (part(g.left, g.rising) + part(g.right, g.falling));
        }
        case Kind::spike: // (10/|w|)·value: largest at the end nearer the centre
            return 10.0 / std::abs(std::get_if<model::Spike>(t.shape)->width) * std::max(y0, y1) * (1.0 + 1e-12);
        case Kind::concave: {
            // k·C/|a − x| has slope k·C/(a − x)² = value²/(k·C), largest at the end nearer the pole
            const auto& c = *std::get_if<model::Concave>(t.shape);
            const double y = std::max(y0, y1);
            return y * y / (t.k * std::abs(c.end - c.inflection));
        }
        }
        return inf;
    }

    /// Samples of the candidates at one point, with the leader (the first largest value).
    struct Sample {
        double x;
        std::size_t lead;
        std::array<double, max_terms> y;
    };

    [[nodiscard]] Sample sample(double x, const std::size_t* cand, std::size_t nc) const noexcept {
        Sample s;
        s.x = x;
        s.lead = cand[0];
        double best = -inf;
        for (std::size_t c = 0; c < nc; ++c) {
            s.y[c] = on_interval(terms[cand[c]], x);
            if (s.y[c] > best) { best = s.y[c]; s.lead = cand[c]; }
        }
        return s;
    }

    /// [l.x, r.x] with the same leader ℓ at both ends has no other leader inside when, for every
    /// other candidate c, one of these holds (every candidate is monotonic on the base interval):
    /// ℓ and c do not move the same way (one constant, or opposite directions), so ℓ − c is
    /// monotonic and above 0 at both ends; both rise and ℓ(l) > c(r), or both fall and ℓ(r) > c(l),
    /// so min ℓ > max c on the cell; or the margins at the ends outlast bounds on the slopes (below).
    [[nodiscard]] bool certified(const Sample& l, const Sample& r, const std::size_t* cand, std::size_t nc) const noexcept {
        std::size_t li = 0;
        while (cand[li] != l.lead) ++li;
        const Term& tl = terms[l.lead];
        const double width = r.x - l.x;
        const double sl = slope_bound(tl, l.x, r.x, l.y[li], r.y[li]);
        const int dl = tl.constant ? 0 : (tl.vr > tl.vl ? 1 : -1);
        for (std::size_t c = 0; c < nc; ++c) {
            if (c == li) continue;
            const Term& tc = terms[cand[c]];
            const int dc = tc.constant ? 0 : (tc.vr > tc.vl ? 1 : -1);
            if (dl != dc || dl == 0) {
                if (l.y[li] > l.y[c] && r.y[li] > r.y[c]) continue;
            } else if (dl > 0 ? l.y[li] > r.y[c] : r.y[li] > l.y[c]) {
                continue;
            }
            // Both move the same way. Falling: (ℓ − c)' ≥ ℓ' ≥ −sₗ, so the margin falls by at most sₗ
            // per unit length going right from l, and by at most s_c going left from r (rising:
            // s_c going right, sₗ going left). It stays above the larger of the two lines, whose
            // lowest point is above 0 when Mₗ·s_back + Mᵣ·s_fwd > s_fwd·s_back·width.
            const double sc = slope_bound(tc, l.x, r.x, l.y[c], r.y[c]);
            const double s_fwd = dl > 0 ? sc : sl, s_back = dl > 0 ? sl : sc;
            const double ml = l.y[li] - l.y[c], mr = r.y[li] - r.y[c];
            if (!(ml * s_back + mr * s_fwd > s_fwd * s_back * width)) return false;
        }
        return true;
    }

    /// Resolves the leader on [l.x, r.x]: certified, or bisected down to cells of at most `cell`,
    /// where a change of leader between the ends is located as by the grid before.
    void resolve_leader(const Sample& l, const Sample& r, const std::size_t* cand, std::size_t nc, double cell,
                        double* cut, std::size_t& n_cut, std::size_t cap) const noexcept {
        if (n_cut >= cap) return;
        if (l.lead == r.lead && certified(l, r, cand, nc)) return;
        if (r.x - l.x <= cell) {
            if (l.lead != r.lead) leader_change(l.lead, r.lead, l.x, r.x, cand, nc, cut, n_cut, cap, 0);
            return;
        }
        const Sample m = sample(0.5 * (l.x + r.x), cand, nc);
        resolve_leader(l, m, cand, nc, cell, cut, n_cut, cap);
        resolve_leader(m, r, cand, nc, cell, cut, n_cut, cap);
    }

    /// A base interval where two candidates may cross more than once and no closed form finds the
    /// crossings. The leader is resolved on cells of at most half the smallest feature length of
    /// the candidates (at least 32 and at most 512 cells): by bisection, stopped early wherever a
    /// Lipschitz bound shows that the leader cannot change (certified()); every change of leader
    /// between the ends of a cell is located by a bracketed root (leader_change). Between those
    /// points one term leads, and each such piece is integrated as that term alone.
    void uncertain_interval(double a, double b, const std::size_t* cand, std::size_t nc) noexcept {
        double scale = inf;
        for (std::size_t c = 0; c < nc; ++c) scale = std::min(scale, feature_scale(terms[cand[c]]));
        const double cells = std::ceil(2.0 * (b - a) / scale);
        const std::size_t grid = cells < 32.0 ? 32 : (cells > 512.0 ? 512 : static_cast<std::size_t>(cells));
        std::array<double, 2 * max_cuts + 2> cut{};
        std::size_t n_cut = 0;
        const double x0 = a + 1e-12 * (b - a), x1 = b - 1e-12 * (b - a);
        resolve_leader(sample(x0, cand, nc), sample(x1, cand, nc), cand, nc, (x1 - x0) / static_cast<double>(grid),
                       cut.data(), n_cut, cut.size() - 2);
        if (n_cut >= cut.size() - 2) { overflow = true; return; } // changes may be lost: the general method
        cut[n_cut++] = a;
        cut[n_cut++] = b;
        std::sort(cut.begin(), cut.begin() + static_cast<std::ptrdiff_t>(n_cut));
        for (std::size_t i = 0; i + 1 < n_cut; ++i)
            if (cut[i] >= a && cut[i + 1] <= b) add_leader_piece(cut[i], cut[i + 1], cand, nc);
    }

    /// [u, v] where no two candidates cross: the one piece of the term that leads at the middle.
    /// On a tie there (a term saturated at another's constant, or values that underflow) the
    /// values just inside the ends decide.
    void add_leader_piece(double u, double v, const std::size_t* cand, std::size_t nc) noexcept {
        if (!(v > u)) return;
        const double m = 0.5 * (u + v);
        const double du = 1e-12 * (v - u), uu = u + du, vv = v - du;
        std::size_t best = cand[0];
        double best_v = -inf, best_ends = -inf;
        bool have_ends = false; // best_ends is known only once a tie needs it
        for (std::size_t c = 0; c < nc; ++c) {
            const Term& t = terms[cand[c]];
            const double y = on_interval(t, m);
            if (y < best_v) continue;
            if (y > best_v) {
                best_v = y;
                best = cand[c];
                have_ends = false;
                continue;
            }
            if (!have_ends) {
                best_ends = on_interval(terms[best], uu) + on_interval(terms[best], vv);
                have_ends = true;
            }
            const double ends = on_interval(t, uu) + on_interval(t, vv);
            if (ends > best_ends) { best_v = y; best_ends = ends; best = cand[c]; }
        }
        sweep_piece(u, v, best, terms[best].constant);
    }

    /// The own breakpoints of every term, sorted and without repeats, into out (max_breaks).
    [[gnu::always_inline]] std::size_t merged_breaks(double* out) const noexcept {
        std::size_t m = 0;
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = 0; i < terms[j].np; ++i) out[m++] = terms[j].px[i];
        std::sort(out, out + m);
        return static_cast<std::size_t>(std::unique(out, out + m) - out);
    }

    /// Sweeps the base intervals in increasing x and records the envelope's pieces. The base
    /// intervals lie between consecutive own breakpoints of all terms (merged_breaks()), taken
    /// here from the terms' own lists as the sweep goes: b is the nearest own breakpoint above a
    /// (every list ends at high), so the lists are not merged and sorted first.
    [[gnu::noinline]] void sweep() noexcept {
        std::array<std::size_t, max_terms> cand{};
        std::array<double, max_cuts + 2> cuts{};
        std::array<double, max_terms> upper; // uninitialised: the first n are set per interval
        for (double a = low, b = high; a < high && !overflow; a = b) {
            // coarse bounds from each term's own interval around [a, b], and b
            b = high;
            double floor = 0.0;
            for (std::size_t j = 0; j < n; ++j) {
                Term& t = terms[j];
                while (t.cursor + 2 < t.np && t.px[t.cursor + 1] <= a) ++t.cursor;
                b = std::min(b, t.px[t.cursor + 1]);
                const double l = t.in_l[t.cursor], r = t.in_r[t.cursor];
                floor = std::max(floor, std::min(l, r));
                upper[j] = std::max(l, r);
            }
            if (!(b > a)) break; // not reached: every list holds low < … < high
            const double margin = 1e-12 * floor;
            std::size_t nk = 0;
            for (std::size_t j = 0; j < n; ++j)
                if (upper[j] > 0.0 && upper[j] >= floor - margin) cand[nk++] = j;
            if (nk == 0) continue;
            if (nk == 1) {
                Term& t = terms[cand[0]];
                t.constant = t.in_l[t.cursor] == t.in_r[t.cursor];
                t.vl = t.in_l[t.cursor];
                t.vr = t.in_r[t.cursor];
                sweep_piece(a, b, cand[0], t.constant);
                continue;
            }
            // exact end values of the candidates; drop those that stay below another's minimum
            const double d = 1e-12 * (b - a), aa = a + d, bb = b - d;
            floor = 0.0;
            for (std::size_t c = 0; c < nk; ++c) {
                Term& t = terms[cand[c]];
                if (t.in_l[t.cursor] == t.clip && t.in_r[t.cursor] == t.clip) {
                    // clipped over its whole own interval (monotonic there, at the clip at both
                    // inner points): the clip is its value
                    t.vl = t.vr = t.clip;
                } else {
                    t.vl = value(t, aa);
                    t.vr = value(t, bb);
                }
                t.constant = t.vl == t.vr;
                floor = std::max(floor, std::min(t.vl, t.vr));
            }
            std::size_t nkept = 0;
            for (std::size_t c = 0; c < nk; ++c) {
                const Term& t = terms[cand[c]];
                const double ub = std::max(t.vl, t.vr);
                if (ub > 0.0 && ub >= floor - 1e-12 * floor) cand[nkept++] = cand[c];
            }
            if (nkept == 0) continue;
            if (nkept == 1) {
                const Term& t = terms[cand[0]];
                sweep_piece(a, b, cand[0], t.constant);
                continue;
            }
            std::size_t nc = 0;
            bool uncertain = false;
            cuts[nc++] = a;
            for (std::size_t i = 0; i < nkept && !uncertain; ++i)
                for (std::size_t j = i + 1; j < nkept && !uncertain; ++j)
                    uncertain = !crossings(terms[cand[i]], terms[cand[j]], a, b, aa, bb, cuts.data(), nc);
            if (uncertain) {
                uncertain_interval(a, b, cand.data(), nkept);
                continue;
            }
            cuts[nc++] = b;
            std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(nc));
            for (std::size_t i = 0; i + 1 < nc; ++i) add_leader_piece(cuts[i], cuts[i + 1], cand.data(), nkept);
        }
        flush_pending();
    }
};

// ---------------------------------------------------------------------------------------------
// Sums of Gaussians: ASUM and SUM in closed form.

constexpr std::size_t max_sum_terms = 8; // ASUM expands into 2ⁿ − 1 products

/// Gaussians exp(λᵢ − αᵢ(x − mᵢ)²) or constants cᵢ (α = 0, a clipped term) on one interval.
/// The products of unclipped Gaussians (one per subset under ASUM, one per term under SUM) do not
/// depend on the interval: each is computed once per defuzzification, keyed by its subset (or
/// term). Consecutive intervals share an end, where erfc(|z|) and e^{−z²} of each product are
/// kept from the interval before.
struct GaussSum {
    std::array<double, max_terms> lambda, alpha, mean, constant; // uninitialised: the first n are set
    // a copy's first and next copy of the same Gaussian (same λ, α and mean; next n: none): a
    // subset's product depends only on how many copies of each Gaussian it holds, so it is keyed
    // by the first ones (two rules concluding one term give one product, not two)
    std::array<std::size_t, max_terms> first_twin, next_twin;
    bool twins = false; // any copies of one Gaussian
    // the prepared products (CurvedOutput::gauss_products; null: none) and each copy's term's bit
    // there (0: its term is not prepared)
    const CurvedOutput::GaussProduct* table = nullptr;
    std::array<std::uint32_t, max_terms> term_bit;
    double low = 0.0, high = 0.0;
    std::size_t n = 0;
    bool asum = true;

    static constexpr std::size_t max_keys = std::size_t{1} << max_sum_terms;
    struct Product {
        double e, c, a, m, r; // Λ − Σαᵢ(mᵢ − M)², c = eᵉ, A = Σαᵢ, M, √A
        double area, first; // c·√π/(2√A) and c/(2A): ∫ = area·Δerf(z), ∫(x − M) = first·Δe^{−z²}
        double x;          // the last end seen (NaN: none), with erfc(|z|) and e^{−z²} there
        double erfc_z, exp_z;
        double u, last_area, last_moment; // the moments over [u, x] (u NaN: none)
        const CurvedOutput::GaussProduct* ends;    // its values at low and high (null: none)
    };
    mutable std::array<Product, max_keys> products; // uninitialised: read only where known
    mutable std::array<bool, max_keys> known{};

    /// The product exp(e − a(x − m)²), computed once under `key`; `ends` its prepared values at
    /// low and high (or null), and the whole product when `whole` (its exponent has no λ).
    const Product& product(std::size_t key, double e, double a, double m, const CurvedOutput::GaussProduct* ends = nullptr,
                           bool whole = false) const noexcept {
        Product& p = products[key];
        if (!known[key]) {
            known[key] = true;
            if (whole) {
                const CurvedOutput::GaussProduct& t = *ends;
                p = {t.e, t.c, t.a, t.m, t.r, t.area, t.first, nan, 0.0, 0.0, nan, 0.0, 0.0, ends};
            } else {
                const double c = fast_exp(e), r = std::sqrt(a);
                p = {e, c, a, m, r, c * 0.5 * std::sqrt(std::numbers::pi) / r, c * 0.5 / a, nan, 0.0, 0.0, nan, 0.0, 0.0, ends};
            }
        }
        return p;
    }

    /// ∫ and ∫x of the product p over [u, v], reusing its values at u when u was its last end (and
    /// its moments when [u, v] was its last interval: another subset with the same product).
    void product_moments(Product& p, double u, double v, double& area, double& moment) const noexcept {
        if (twins && p.x == v && p.u == u) {
            area = p.last_area;
            moment = p.last_moment;
            return;
        }
        const double zu = p.r * (u - p.m), zv = p.r * (v - p.m);
        // erfc from e^{−z²}, which the moment needs too (eval/fast_erfc.hpp)
        // at low and high from the prepared products
        double gu = 0.0, eu = 0.0, gv = 0.0, ev = 0.0;
        if (p.x == u) {
            gu = p.exp_z;
            eu = p.erfc_z;
        } else if (p.ends && u == low) {
            gu = p.ends->exp_low;
            eu = p.ends->erfc_low;
        } else {
            gu = fast_exp_nonpositive(-zu * zu);
            eu = erfc_from_gaussian(std::abs(zu), gu);
        }
        if (p.ends && v == high) {
            gv = p.ends->exp_high;
            ev = p.ends->erfc_high;
        } else {
            gv = fast_exp_nonpositive(-zv * zv);
            ev = erfc_from_gaussian(std::abs(zv), gv);
        }
        // on the piece's side of the mode a difference of erfc (no cancellation in the tails);
        // across it erf(|z_u|) + erf(|z_v|), each 1 − erfc (exact where erfc ≥ ½)
        const double d = zu < 0.0 && zv > 0.0 ? (1.0 - eu) + (1.0 - ev) : (zu >= 0.0 ? eu - ev : ev - eu);
        p.x = v;
        p.erfc_z = ev;
        p.exp_z = gv;
        area = p.area * d;
        moment = p.m * area + p.first * (gu - gv);
        p.u = u;
        p.last_area = area;
        p.last_moment = moment;
    }

    /// ∫ and ∫x of a constant c over [u, v].
    static void constant_moments(double c, double u, double v, double& area, double& moment) noexcept {
        area = c * (v - u);
        moment = c * (v - u) * 0.5 * (u + v);
    }

    /// ∫ and ∫x of the aggregate over [u, v]: Σ fᵢ, or 1 − Π(1 − fᵢ) = Σ_{S≠∅} (−1)^{|S|+1} Π_S fᵢ,
    /// each product of Gaussians being one Gaussian.
    void moments(double u, double v, double& area, double& moment) const noexcept {
        area = 0.0;
        moment = 0.0;
        if (!asum) {
            for (std::size_t i = 0; i < n; ++i) {
                double ai = 0.0, mi = 0.0;
                if (alpha[i] == 0.0) constant_moments(constant[i], u, v, ai, mi);
                else {
                    const std::size_t key = first_twin[i];
                    const CurvedOutput::GaussProduct* ends = table && term_bit[i] ? table + term_bit[i] : nullptr;
                    product(key, lambda[i], alpha[i], mean[i], ends, ends && lambda[i] == 0.0);
                    product_moments(products[key], u, v, ai, mi);
                }
                area += ai;
                moment += mi;
            }
            return;
        }
        // The clipped terms are constants cᵢ: with C = Π(1 − cᵢ) over them,
        // 1 − Π(1 − fᵢ) = (1 − C) + C·(1 − Π(1 − fⱼ)) over the Gaussians only, so only those are
        // expanded. 1 − C is their ASUM folded, r + c(1 − r), accurate for tiny cᵢ too (as
        // −expm1(Σ ln(1 − cᵢ)) was); C the product, accurate near cᵢ = 1.
        std::array<std::size_t, max_terms> gauss; // uninitialised: the first ng are set
        std::size_t ng = 0;
        double c = 1.0, rest = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (alpha[i] == 0.0) {
                c *= 1.0 - constant[i];
                rest += constant[i] * (1.0 - rest);
            } else {
                gauss[ng++] = i;
            }
        }
        area = rest * (v - u);
        moment = rest * (v - u) * 0.5 * (u + v);
        const std::uint32_t subsets = 1u << ng;
        // a subset's key and the parity of its size from those of the subset without its lowest
        // member: the key has, for each Gaussian, as many bits as the subset has copies of it, those
        // of its first copies (so equal products share a key, and are integrated once per interval)
        std::array<std::uint32_t, max_keys> keys; // uninitialised: entries below s are set
        std::array<bool, max_keys> odd;
        keys[0] = 0;
        odd[0] = false;
        for (std::uint32_t s = 1; s < subsets; ++s) {
            const std::uint32_t smaller = s & (s - 1); // s without its lowest member
            const std::size_t i = gauss[static_cast<std::size_t>(std::countr_zero(s))];
            std::size_t slot = i;
            if (twins) {
                slot = first_twin[i];
                while (keys[smaller] >> slot & 1u) slot = next_twin[slot];
            }
            keys[s] = keys[smaller] | std::uint32_t{1} << slot;
            odd[s] = !odd[smaller];
            const std::size_t key = keys[s];
            if (!known[key]) {
                // the product of the subset without its lowest member (made before: smaller < s)
                // and that member's Gaussian: A = A' + α, M = (A'M' + αm)/A, and
                // e = e' + λ − (A'α/A)(M' − m)², from e^{−A'(x−M')²}·e^{−α(x−m)²}
                // prepared under its terms' bits, unless it holds a term twice or one not prepared;
                // whole when no member has a λ
                const CurvedOutput::GaussProduct* ends = nullptr;
                bool whole = true;
                if (table) {
                    std::uint32_t terms_key = 0;
                    for (std::uint32_t b = s; b != 0; b &= b - 1) {
                        const std::size_t j = gauss[static_cast<std::size_t>(std::countr_zero(b))];
                        if (term_bit[j] == 0 || (terms_key & term_bit[j]) != 0) {
                            terms_key = 0;
                            break;
                        }
                        terms_key |= term_bit[j];
                        whole = whole && lambda[j] == 0.0;
                    }
                    if (terms_key != 0) ends = table + terms_key;
                }
                if (ends && whole) {
                    product(key, 0.0, 0.0, 0.0, ends, true);
                } else if (smaller == 0) {
                    product(key, lambda[i], alpha[i], mean[i], ends);
                } else {
                    const Product& q = products[keys[smaller]];
                    const double a = q.a + alpha[i], dm = q.m - mean[i];
                    product(key, q.e + lambda[i] - q.a * alpha[i] / a * dm * dm, a, (q.a * q.m + alpha[i] * mean[i]) / a, ends);
                }
            }
            double pa = 0.0, pm = 0.0;
            product_moments(products[key], u, v, pa, pm);
            const double sign = odd[s] ? c : -c;
            area += sign * pa;
            moment += sign * pm;
        }
    }

    [[nodiscard]] double value(double x) const noexcept {
        double g = asum ? 1.0 : 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double f = alpha[i] == 0.0 ? constant[i] : fast_exp(lambda[i] - alpha[i] * (x - mean[i]) * (x - mean[i]));
            if (asum) g *= 1.0 - f;
            else g += f;
        }
        return asum ? 1.0 - g : g;
    }
};

/// ASUM or SUM (and IEC's global NSUM, which scales SUM by a constant) of MIN- or PROD-activated
/// Gaussians: every base interval between the clip points is a sum of Gaussians in closed form.
bool gaussian_sums(Defuzzifier defuzzifier, std::span<const Activated> terms, const Aggregation& agg,
                   DefuzzifyReport* report, double& result) noexcept {
    const bool asum = agg.accumulation == SNorm::algebraic_sum;
    const bool sum = agg.accumulation == SNorm::unbounded_sum ||
                     (agg.accumulation == SNorm::normalized_sum && agg.nsum == model::NormalizedSumMode::global);
    if (!asum && !sum) return false;
    const double low = agg.low, high = agg.high;
    struct G { double k, clip, mean, alpha, r, log_k; };
    std::array<G, max_terms> g; // uninitialised: the first n are set
    std::size_t n = 0;
    for (const Activated& a : terms) {
        if (!(a.degree > 0.0) || measure_zero(a)) continue;
        const auto* gs = std::get_if<model::Gaussian>(a.shape);
        if (!gs || !std::isfinite(gs->mean) || !std::isfinite(gs->sd) || gs->sd == 0.0) return false;
        if (!(a.height > 0.0) || !std::isfinite(a.height) || !std::isfinite(a.degree)) return false;
        if (n == (asum ? max_sum_terms : max_terms)) return false;
        G& t = g[n++];
        t.mean = gs->mean;
        t.alpha = 0.5 / (gs->sd * gs->sd);
        if (agg.activation == TNorm::minimum) {
            t.k = a.height;
            t.clip = a.degree;
        } else {
            t.k = a.height * a.degree;
            t.clip = inf;
        }
        // clipped on |x − m| < r, where k·e^{−α(x−m)²} > clip (a height of 1: one logarithm)
        t.log_k = t.k == 1.0 ? 0.0 : fast_log(t.k);
        t.r = t.clip < t.k ? std::sqrt((t.k == 1.0 ? -fast_log(t.clip) : fast_log(t.k / t.clip)) / t.alpha) : 0.0;
    }
    if (n == 0) return false;
    // the general method's tail cut: Gaussians below 1e-17 over the whole range count as 0
    bool visible = false;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = g[i].mean < low ? low - g[i].mean : (g[i].mean > high ? g[i].mean - high : 0.0);
        visible = visible || d == 0.0 || fast_exp_nonpositive(-g[i].alpha * d * d) >= 1e-17;
    }
    std::array<double, 2 * max_terms + 2> breaks; // uninitialised: the first nb are set
    std::size_t nb = 0;
    breaks[nb++] = low;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(g[i].r > 0.0)) continue;
        for (double x : {g[i].mean - g[i].r, g[i].mean + g[i].r})
            if (x > low && x < high) breaks[nb++] = x;
    }
    breaks[nb++] = high;
    // at most 2n + 2 points, mostly in order already: insertion, then duplicates dropped
    std::size_t kept = 1;
    for (std::size_t i = 1; i < nb; ++i) {
        const double x = breaks[i];
        std::size_t j = kept;
        while (j > 0 && breaks[j - 1] > x) {
            breaks[j] = breaks[j - 1];
            --j;
        }
        if (j > 0 && breaks[j - 1] == x) { // a duplicate: undo the shift
            for (std::size_t k = j; k < kept; ++k) breaks[k] = breaks[k + 1];
            continue;
        }
        breaks[j] = x;
        ++kept;
    }
    nb = kept;

    GaussSum gs;
    gs.n = n;
    gs.asum = asum;
    gs.low = low;
    gs.high = high;
    if (const CurvedOutput* c = agg.curved; c && !c->gauss_products.empty() && c->low == low && c->high == high) {
        gs.table = c->gauss_products.data();
        std::size_t i = 0;
        for (const Activated& a : terms) {
            if (!(a.degree > 0.0) || measure_zero(a)) continue;
            // the copy's term as prepared (a shape bound at run time may differ)
            const std::size_t bit = a.term < max_sum_terms ? std::size_t{1} << a.term : 0;
            const bool same = bit != 0 && bit < c->gauss_products.size() && c->gauss_products[bit].a == g[i].alpha &&
                              c->gauss_products[bit].m == g[i].mean;
            gs.term_bit[i++] = same ? std::uint32_t{1} << a.term : 0;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        gs.lambda[i] = g[i].log_k;
        gs.mean[i] = g[i].mean;
        gs.first_twin[i] = i;
        gs.next_twin[i] = n;
        for (std::size_t j = i; j-- > 0;)
            if (g[j].mean == g[i].mean && g[j].alpha == g[i].alpha && g[j].log_k == g[i].log_k) {
                gs.first_twin[i] = gs.first_twin[j];
                gs.next_twin[j] = i;
                gs.twins = true;
                break;
            }
    }
    // which terms are clipped on [u, v]
    const auto state = [&](double u, double v, GaussSum& out) {
        const double mid = 0.5 * (u + v);
        for (std::size_t i = 0; i < n; ++i) {
            const bool clipped = std::abs(mid - g[i].mean) < g[i].r;
            out.alpha[i] = clipped ? 0.0 : g[i].alpha;
            out.constant[i] = clipped ? g[i].clip : 0.0;
        }
    };
    std::array<double, 2 * max_terms + 2> piece_area; // uninitialised: the first nb − 1 are set
    double area = 0.0, moment = 0.0;
    for (std::size_t i = 0; i + 1 < nb; ++i) {
        state(breaks[i], breaks[i + 1], gs);
        double pa = 0.0, pm = 0.0;
        gs.moments(breaks[i], breaks[i + 1], pa, pm);
        piece_area[i] = pa;
        area += pa;
        moment += pm;
    }
    if (report) *report = {.area_error = 0.0, .area = area, .pieces = static_cast<std::uint32_t>(nb - 1), .exact = true};
    if (!(area > 0.0) || !std::isfinite(area) || !visible) {
        result = nan;
        return true;
    }
    if (defuzzifier == Defuzzifier::centroid) {
        result = moment / area;
        return true;
    }
    const double half = 0.5 * area;
    double cumulative = 0.0;
    for (std::size_t i = 0; i + 1 < nb; ++i) {
        if (cumulative + piece_area[i] < half && i + 2 < nb) { cumulative += piece_area[i]; continue; }
        const double u = breaks[i], v = breaks[i + 1], target = std::max(0.0, half - cumulative);
        state(u, v, gs);
        const double x0 = u + (v - u) * (piece_area[i] > 0.0 ? std::min(1.0, target / piece_area[i]) : 0.5);
        const auto area_to = [&](double x) {
            double pa = 0.0, pm = 0.0;
            gs.moments(u, x, pa, pm);
            return pa;
        };
        result = solve_area(area_to, [&](double x) { return gs.value(x); }, u, v, x0, target, 1e-14 * area);
        return true;
    }
    result = nan;
    return true;
}

// ---------------------------------------------------------------------------------------------
// Smooth sums: ESUM, or ASUM/SUM of other shapes than Gaussians, under MIN, PROD, EPROD or HPROD.

/// The activated terms of a smooth sum: the distinct shapes, and per copy its shape, degree and clip.
struct SumTerms {
    struct Shape { // no default member initialisers: shape() makes them, max_terms are held
        const Term* term;
        bool gaussian;
        double mean, alpha; // k·e^{−α(x − mean)²}
    };
    std::array<Shape, max_terms> shapes;
    std::array<std::size_t, max_terms> shape_of{};
    std::array<double, max_terms> degree{}, clip{};
    std::size_t n = 0, n_shapes = 0;
    /// Two copies of one shape (and height) under PROD or EPROD, where ACT(d, kμ) = αμ/(β − γμ) is
    /// linear in μ above and below: their step of the fold is one fraction of quadratics in μ,
    /// p = μ(P₁ + P₂μ), q = Q₀ + μ(Q₁ + Q₂μ) (no cancellation: see numerics.md, "Smooth sums"). The
    /// fold takes the pairs first, then the other copies (`single`), in their order.
    struct Pair { // no default member initialisers: set_pairs() makes them, max_terms are held
        std::size_t copy;
        double p1, p2, q0, q1, q2;
    };
    std::array<Pair, max_terms> pairs;           // uninitialised: the first n_pairs are set
    std::array<std::size_t, max_terms> single; // uninitialised: the first n_single are set
    std::size_t n_pairs = 0, n_single = 0;

    /// Pairs the copies of each shape (only under PROD and EPROD; the others stay single).
    void set_pairs(TNorm act, SNorm acc) noexcept {
        n_pairs = 0;
        n_single = 0;
        std::array<bool, max_terms> taken{};
        for (std::size_t j = 0; j < n; ++j) {
            if (taken[j]) continue;
            std::size_t mate = n;
            // (k ≤ 1: PROD admits heights and degrees above 1, where the quadratics could cancel;
            // likewise EPROD's degrees in (1, 2), where ASUM's b − a = 2 − d − kμ can turn negative)
            const bool einstein = act == TNorm::einstein_product;
            if ((act == TNorm::product || einstein) && shapes[shape_of[j]].term->k <= 1.0 && (!einstein || degree[j] <= 1.0))
                for (std::size_t i = j + 1; i < n && mate == n; ++i)
                    if (!taken[i] && shape_of[i] == shape_of[j] && (!einstein || degree[i] <= 1.0)) mate = i;
            if (mate == n) {
                single[n_single++] = j;
                continue;
            }
            taken[mate] = true;
            // a = αμ, b = β − γμ for each copy: PROD kμ/1 (k holds the degree), EPROD (dk)μ/((2 − d) − ((1 − d)k)μ)
            double al[2], be[2], ga[2];
            for (int c = 0; c < 2; ++c) {
                const std::size_t i = c == 0 ? j : mate;
                const double k = shapes[shape_of[i]].term->k, d = degree[i];
                al[c] = einstein ? d * k : k;
                be[c] = einstein ? 2.0 - d : 1.0;
                ga[c] = einstein ? (1.0 - d) * k : 0.0;
            }
            Pair& pr = pairs[n_pairs++];
            pr.copy = j;
            // ESUM p = a₁b₂ + a₂b₁, q = b₁b₂ + a₁a₂; ASUM p = a₁b₂ + a₂(b₁ − a₁), q = b₁b₂; SUM p = a₁b₂ + a₂b₁, q = b₁b₂
            pr.p1 = al[0] * be[1] + al[1] * be[0];
            pr.p2 = -(al[0] * ga[1] + al[1] * ga[0]);
            if (acc == SNorm::algebraic_sum) pr.p2 -= al[0] * al[1];
            pr.q0 = be[0] * be[1];
            pr.q1 = -(be[0] * ga[1] + be[1] * ga[0]);
            pr.q2 = ga[0] * ga[1];
            if (acc == SNorm::einstein_sum) pr.q2 += al[0] * al[1];
        }
    }

    /// Whether ACT pairs copies (set_pairs()).
    template <TNorm Act>
    static constexpr bool pairing = Act == TNorm::product || Act == TNorm::einstein_product;

    /// A pair's step at μ: p/q.
    static void pair_step(const Pair& pr, double mu, double& p, double& q) noexcept {
        p = mu * (pr.p1 + pr.p2 * mu);
        q = pr.q0 + mu * (pr.q1 + pr.q2 * mu);
    }

    /// The shape of a term (a Gaussian's parameters for shape_mu()).
    [[nodiscard]] static Shape shape(const Term& t) noexcept {
        Shape sh{&t, false, 0.0, 0.0};
        if (const auto* g = t.kind == Kind::gaussian ? std::get_if<model::Gaussian>(t.shape) : nullptr) {
            sh.gaussian = true;
            sh.mean = g->mean;
            sh.alpha = 0.5 / (g->sd * g->sd);
        }
        return sh;
    }

    /// μ of a shape at x (Gaussians inline).
    [[nodiscard]] static double shape_mu(const Shape& s, double x) noexcept {
        if (s.gaussian) {
            const double d = x - s.mean;
            return std::exp(-s.alpha * d * d);
        }
        return mu(*s.term, x);
    }

    /// ACT(d, v) = a/b for v = k·μ: EPROD dv/(1 + (1 − d)(1 − v)) = (dk)μ/((2 − d) − ((1 − d)k)μ),
    /// b ∈ [1, 2] (the products with k are the same for every node of a copy).
    template <TNorm Act>
    static void activate(double mu, double k, double degree, double clip, double& a, double& b) noexcept {
        b = 1.0;
        if constexpr (Act == TNorm::einstein_product) {
            a = (degree * k) * mu;
            b = (2.0 - degree) - ((1.0 - degree) * k) * mu;
        } else {
            a = k * mu;
            if constexpr (Act == TNorm::minimum) a = std::min(clip, a);
            else if constexpr (Act == TNorm::hamacher_product) a = t_norm(Act, degree, a);
        }
    }

    /// One step of the fold, g = p/q accumulating ACT(dⱼ, v) = a/b, with one division at the end
    /// instead of two per term: ESUM (g + f)/(1 + gf) = (pb + aq)/(qb + pa), ASUM g + f − gf =
    /// (pb + a(q − p))/qb, SUM (pb + aq)/qb; EPROD has b ∈ [1, 2], so q ≥ 1 and grows by at most
    /// 3 per term: no overflow or underflow for 32 terms. From p/q = 0/1 the first step gives a/b
    /// exactly, so the fold starts there.
    template <SNorm Acc>
    static void accumulate(double& p, double& q, double a, double b) noexcept {
        if constexpr (Acc == SNorm::einstein_sum) {
            const double np = p * b + a * q;
            q = q * b + p * a;
            p = np;
        } else if constexpr (Acc == SNorm::algebraic_sum) {
            p = p * b + a * (q - p);
            q *= b;
        } else {
            p = p * b + a * q;
            q *= b;
        }
    }

    /// ACCU_j ACT(dⱼ, kⱼ·μⱼ(x)) folded from 0 (kⱼ includes the degree under PROD, the clip is the
    /// degree under MIN).
    template <TNorm Act, SNorm Acc>
    [[nodiscard]] double value(double x) const noexcept {
        std::array<double, max_terms> m{};
        for (std::size_t i = 0; i < n_shapes; ++i) m[i] = shape_mu(shapes[i], x);
        if (n == 0) return 0.0;
        double p = 0.0, q = 1.0;
        if constexpr (pairing<Act>)
            for (std::size_t t = 0; t < n_pairs; ++t) {
                double a = 0.0, b = 1.0;
                pair_step(pairs[t], m[shape_of[pairs[t].copy]], t == 0 ? p : a, t == 0 ? q : b);
                if (t > 0) accumulate<Acc>(p, q, a, b);
            }
        for (std::size_t t = 0; t < n_single; ++t) {
            const std::size_t j = single[t];
            double a = 0.0, b = 1.0;
            activate<Act>(m[shape_of[j]], shapes[shape_of[j]].term->k, degree[j], clip[j], a, b);
            if (t == 0 && n_pairs == 0) {
                p = a;
                q = b;
            } else {
                accumulate<Acc>(p, q, a, b);
            }
        }
        return p / q;
    }

    /// value() at the gauss_pair_size points where copy j's shape has μ = mu[j][i], into y.
    template <TNorm Act, SNorm Acc>
    void values(const double* const* mu, double* y) const noexcept {
        constexpr std::size_t points = quadrature::gauss_pair_size;
        std::array<double, points> p, q; // uninitialised: copy 0 sets them
        if (n == 0) {
            std::fill_n(y, points, 0.0);
            return;
        }
        if constexpr (pairing<Act>)
            for (std::size_t t = 0; t < n_pairs; ++t) {
                const Pair& pr = pairs[t];
                const double* m = mu[pr.copy];
                if (t == 0) {
                    for (std::size_t i = 0; i < points; ++i) pair_step(pr, m[i], p[i], q[i]);
                    continue;
                }
                for (std::size_t i = 0; i < points; ++i) {
                    double a = 0.0, b = 1.0;
                    pair_step(pr, m[i], a, b);
                    accumulate<Acc>(p[i], q[i], a, b);
                }
            }
        for (std::size_t t = 0; t < n_single; ++t) {
            const std::size_t j = single[t];
            const double k = shapes[shape_of[j]].term->k, d = degree[j], c = clip[j];
            const double* m = mu[j];
            if (t == 0 && n_pairs == 0) {
                for (std::size_t i = 0; i < points; ++i) activate<Act>(m[i], k, d, c, p[i], q[i]);
                continue;
            }
            for (std::size_t i = 0; i < points; ++i) {
                double a = 0.0, b = 1.0;
                activate<Act>(m[i], k, d, c, a, b);
                accumulate<Acc>(p[i], q[i], a, b);
            }
        }
        for (std::size_t i = 0; i < points; ++i) y[i] = p[i] / q[i];
    }
};

/// μ of every term at the nodes of every interval between CurvedOutput's sums breakpoints, and which term
/// each copy of a smooth sum is.
struct SumNodes {
    const double* mu = nullptr;  // CurvedOutput::sums_mu after the breakpoints; null: not prepared
    std::size_t n_terms = 0;
    std::array<std::uint32_t, max_terms> term{}; // by copy
};

/// A first Gauss–Legendre pair: its moments and estimate as quadrature::gauss_pair_values gives
/// them, with the signed 20 − 14 point differences of ∫μ and ∫xμ and the rounding floor, so that
/// the estimate can be weighed again about another origin.
struct PanelMoments { // no default member initialisers: max_breaks of them are held
    double area, moment, error;
    double d_area, d_moment, rounding;

    /// From the integrand's values y at quadrature::gauss_pair_nodes(a, b).
    static PanelMoments of(const double* y, double a, double b, double moment_scale) noexcept {
        const quadrature::PairSums s = quadrature::gauss_pair_sums(y, a, b);
        const double rounding = quadrature::pair_rounding(s);
        return {s.ah * s.h, s.mh * s.h,
                std::max((std::abs(s.ah - s.al) + std::abs(s.mh - s.ml) / moment_scale) * s.h, rounding),
                (s.ah - s.al) * s.h, (s.mh - s.ml) * s.h, rounding};
    }

    /// The same from the integrand f.
    template <class F>
    static PanelMoments of_integrand(const F& f, double a, double b, double moment_scale) noexcept {
        std::array<double, quadrature::gauss_pair_size> x, y; // uninitialised: all filled
        quadrature::gauss_pair_nodes(a, b, x.data());
        for (std::size_t i = 0; i < quadrature::gauss_pair_size; ++i) y[i] = f(x[i]);
        return of(y.data(), a, b, moment_scale);
    }

    /// The moments of a further integration (the first pair's differences stay).
    void take(const Moments& m) noexcept {
        area = m.area;
        moment = m.moment;
        error = m.error;
    }

    void add_to(Moments& total) const noexcept {
        total.area += area;
        total.moment += moment;
        total.error += error;
    }
};

/// The smallest tolerance on ∫μ per unit length worth asking for: the integrand's absolute
/// resolution (subnormal values are multiples of 2⁻¹⁰⁷⁴), times the 34 rounded terms of a pair.
/// Below it the estimates are rounding noise and bisection only fills the 200 panels.
constexpr double resolution_density = 64.0 * std::numeric_limits<double>::denorm_min();

/// The bisector's (and the area's) test of round 5: an error E (in units of ∫μ, the moment's
/// divided by S = moment_scale) moves a centroid by up to S·E/A, so the pieces whose estimate is
/// above 1e-9·A/S per unit length are integrated again to that tolerance.
template <class Aggregate>
void refine_area(const Aggregate& aggregate, const double* breaks, std::size_t n_breaks, double span, Quadrature& quad,
                 PanelMoments* piece, Moments& total) noexcept {
    if (!(total.area > 0.0) || !std::isfinite(total.area)) return; // no centroid or bisector: NaN
    const double tol = std::max(1e-9 * total.area / quad.moment_scale, resolution_density);
    if (!(total.error > tol * span)) return;
    quad.tol_density = std::min(quad.tol_density, tol);
    total = {};
    for (std::size_t i = 0; i + 1 < n_breaks; ++i) {
        PanelMoments& p = piece[i];
        if (p.error > quad.tol_density * (breaks[i + 1] - breaks[i]))
            p.take(quad.adaptive_pair(aggregate, breaks[i], breaks[i + 1]));
        p.add_to(total);
    }
}

/// The centroid's test. For the computed centroid ĉ = M̂/Â, c − ĉ = (M − ĉA)/A exactly, and
/// M̂ − ĉÂ = 0, so c − ĉ is the error of ∫(x − ĉ)μ divided by A: the estimate that bounds the
/// centroid is that of the moment about ĉ, Σ|Δ∫(x − ĉ)μ| ≤ 1e-9·(high − low)·A, not the area's
/// and the moment's about 0 added up. Each first pair's differences are weighed again about ĉ
/// of the first pass (a piece already bisected by the absolute test keeps its estimate, converted:
/// |Δ∫(x − ĉ)μ| ≤ |ĉ|·|Δ∫μ| + |Δ∫xμ|). ĉ moves between the first pass and the result by at most
/// twice the first pass's bound ρ = S·E/A on its error, which moves the moment about it by ρ·|Δ∫μ|
/// per piece: the area's differences keep the weight 2ρ/(high − low). Only the pieces above that
/// tolerance are bisected, to it.
template <class Aggregate>
void refine_centroid(const Aggregate& aggregate, const double* breaks, std::size_t n_breaks, double low, double high,
                     const Quadrature& quad, const bool* first_only, PanelMoments* piece, Moments& total) noexcept {
    if (!(total.area > 0.0) || !std::isfinite(total.area)) return; // no centroid: NaN
    const double span = high - low;
    const double c = std::clamp(total.moment / total.area, low, high);
    const double rho = std::min(span, quad.moment_scale * total.error / total.area);
    const double tol = std::max(1e-9 * total.area / span, resolution_density), w = std::min(1.0, 2.0 * rho / span);
    // the estimate of a pair about ĉ, w·|Δ∫μ| + |Δ∫(x − ĉ)μ|/(high − low), in units of ∫μ like
    // quad's, at least its rounding at the scale of |ĉ| + max(|u|, |v|)
    const auto estimate = [&](const PanelMoments& f, double u, double v) {
        const double x = std::max(std::abs(u), std::abs(v));
        return std::max(w * std::abs(f.d_area) + std::abs(f.d_moment - c * f.d_area) / span,
                        f.rounding * std::max(w, (std::abs(c) + x) / span));
    };
    const auto about = [&](double u, double v) {
        const PanelMoments f = PanelMoments::of_integrand(aggregate, u, v, span);
        return Moments{f.area, f.moment, estimate(f, u, v), false};
    };
    // one of quad's estimates E in these units: w·|Δa| + |Δm − ĉΔa|/span ≤ max(w + |ĉ|/span, S/span)·E
    const double convert = std::max(w + std::abs(c) / span, quad.moment_scale / span);
    std::array<double, max_breaks> error; // uninitialised: the first n_breaks − 1 are set
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < n_breaks; ++i) {
        const PanelMoments& f = piece[i];
        error[i] = first_only[i] ? estimate(f, breaks[i], breaks[i + 1]) : convert * f.error;
        sum += error[i];
    }
    if (!(sum > tol * span)) return;
    total = {};
    for (std::size_t i = 0; i + 1 < n_breaks; ++i) {
        PanelMoments& p = piece[i];
        if (const double u = breaks[i], v = breaks[i + 1]; error[i] > tol * (v - u)) {
            // the reported estimate (in quad's units, of ∫μ) stays that of the coarser integration
            const double area_error = p.error;
            p.take(quadrature::adaptive<Moments>(about, u, v, tol * (v - u)));
            p.error = area_error;
        }
        p.add_to(total);
    }
}

/// Integrates a smooth sum over the terms' own pieces and finishes the centroid or bisector. With
/// prepared nodes, each interval's first Gauss–Legendre pair folds the prepared μ (the same
/// numbers as `aggregate` at those nodes), and only an interval whose estimate is too large
/// integrates `aggregate` adaptively.
template <class Aggregate, class Values>
bool integrate_sums(const Aggregate& evaluate, const Values& values, const SumNodes& nodes, const CurvedOutput* cache,
                    const Engine& e, double peak, bool visible, const Aggregation& agg, Defuzzifier defuzzifier,
                    DefuzzifyReport* report, double& result) noexcept {
    std::uint32_t evaluations = 0;
    const auto aggregate = [&](double x) {
        ++evaluations;
        return evaluate(x);
    };
    std::array<double, max_breaks> own_breaks; // uninitialised: only the first n_breaks are read
    const double* breaks = own_breaks.data();
    std::size_t n_breaks = 0;
    if (nodes.mu) {
        breaks = cache->sums_mu.data();
        n_breaks = cache->sums_n_breaks;
    } else {
        n_breaks = e.merged_breaks(own_breaks.data());
    }
    Quadrature quad{1e-10 * peak, std::max({std::abs(agg.low), std::abs(agg.high), 1.0})};
    // uninitialised: only the first n_breaks − 1 are read; a piece keeps its first pair's
    // differences (valid where first_only) when it is integrated further
    std::array<PanelMoments, max_breaks> piece;
    std::array<bool, max_breaks> first_only;
    constexpr std::size_t points = quadrature::gauss_pair_size;
    Moments total;
    for (std::size_t i = 0; i + 1 < n_breaks; ++i) {
        PanelMoments& f = piece[i];
        if (nodes.mu) {
            std::array<const double*, max_terms> mu; // uninitialised: the first e.n are set
            for (std::size_t j = 0; j < e.n; ++j) mu[j] = nodes.mu + (i * nodes.n_terms + nodes.term[j]) * points;
            std::array<double, points> y; // uninitialised: values() fills it
            values(mu.data(), y.data());
            f = PanelMoments::of(y.data(), breaks[i], breaks[i + 1], quad.moment_scale);
        } else {
            f = PanelMoments::of_integrand(aggregate, breaks[i], breaks[i + 1], quad.moment_scale);
        }
        first_only[i] = !(f.error > quad.tol_density * (breaks[i + 1] - breaks[i])); // adaptive_pair's test
        if (!first_only[i]) f.take(quad.adaptive_pair(aggregate, breaks[i], breaks[i + 1], {f.area, f.moment, f.error, false}));
        f.add_to(total);
    }
    if (defuzzifier == Defuzzifier::centroid)
        refine_centroid(aggregate, breaks, n_breaks, e.low, e.high, quad, first_only.data(), piece.data(), total);
    else
        refine_area(aggregate, breaks, n_breaks, e.high - e.low, quad, piece.data(), total);
    if (report)
        *report = {.area_error = total.error, .area = total.area, .pieces = static_cast<std::uint32_t>(n_breaks - 1),
                   .exact = false, .evaluations = evaluations};
    if (!(total.area > 0.0) || !std::isfinite(total.area) || !visible) {
        result = nan;
        return true;
    }
    if (defuzzifier == Defuzzifier::centroid) {
        result = total.moment / total.area;
        return true;
    }
    const double half = 0.5 * total.area;
    double cumulative = 0.0;
    for (std::size_t i = 0; i + 1 < n_breaks; ++i) {
        const double piece_area = piece[i].area;
        if (cumulative + piece_area < half && i + 2 < n_breaks) { cumulative += piece_area; continue; }
        const double u = breaks[i], v = breaks[i + 1], target = std::max(0.0, half - cumulative);
        const double x0 = u + (v - u) * (piece_area > 0.0 ? std::min(1.0, target / piece_area) : 0.5);
        result = solve_area([&](double x) { return quad.adaptive_pair(aggregate, u, x).area; }, aggregate, u, v, x0, target,
                            1e-14 * total.area);
        return true;
    }
    result = nan;
    return true;
}

/// ASUM, SUM, global NSUM or ESUM of MIN-, PROD-, EPROD- or HPROD-activated terms of the shapes
/// classify() knows. Between the terms' own breakpoints (with the clip crossings under MIN) every
/// term is smooth, and so are these norms, so the aggregate is too: each base interval is one
/// adaptive Gauss–Legendre 20/14 integration of the whole aggregate, evaluated without the
/// general method's per-point dispatch, and each shape once however many rules activate it.
bool smooth_sums(Defuzzifier defuzzifier, std::span<const Activated> terms, const Aggregation& agg,
                 DefuzzifyReport* report, double& result) noexcept {
    const TNorm act = agg.activation;
    SNorm acc = agg.accumulation;
    if (acc == SNorm::normalized_sum && agg.nsum == model::NormalizedSumMode::global) acc = SNorm::unbounded_sum;
    if (acc != SNorm::algebraic_sum && acc != SNorm::unbounded_sum && acc != SNorm::einstein_sum) return false;
    if (act != TNorm::minimum && act != TNorm::product && act != TNorm::einstein_product &&
        act != TNorm::hamacher_product)
        return false;
    const bool min_prod = act == TNorm::minimum || act == TNorm::product;
    Engine e;
    e.low = agg.low;
    e.high = agg.high;
    std::array<double, max_terms> degree{};
    std::array<std::size_t, max_terms> same{}; // the first term with this shape and height
    bool any_curved = false;
    double peak = 0.0;
    // The prepared nodes need no clip (its crossings would be breakpoints) and every copy prepared.
    const CurvedOutput* cache = agg.curved;
    SumNodes nodes;
    bool prepared = cache && !cache->sums_mu.empty() && act != TNorm::minimum;
    for (const Activated& a : terms) {
        if (!(a.degree > 0.0) || measure_zero(a)) continue;
        if (!(a.height > 0.0) || !std::isfinite(a.height) || !std::isfinite(a.degree)) return false;
        // EPROD's and HPROD's poles lie outside [0, 1]²: a degree or a height above 1 (terms of
        // height 2, weights above 1) could put one inside the range, where no quadrature is exact
        if (!min_prod && (a.degree > 1.0 || a.height > 1.0)) return false;
        if (e.n == max_terms) return false;
        Term& t = e.terms[e.n];
        bool curved = false;
        if (!make_term(t, a, act, cache, curved)) return false;
        any_curved = any_curved || curved;
        prepared = prepared && t.own_n > 0;
        nodes.term[e.n] = a.term;
        degree[e.n] = a.degree;
        same[e.n] = e.n;
        for (std::size_t j = 0; j < e.n; ++j)
            if (e.terms[j].shape == a.shape && e.terms[j].k == t.k && same[j] == j) { same[e.n] = j; break; }
        peak = std::max(peak, a.height * std::max(1.0, a.degree));
        ++e.n;
    }
    // piecewise-polynomial sums under MIN or PROD are the general method's (exact Gauss rules)
    if (e.n == 0 || (!any_curved && min_prod && acc != SNorm::einstein_sum)) return false;
    if (!e.prepare(act)) return false;

    // the general method's tail cut: an output whose every term stays below 1e-17 is empty
    bool visible = false;
    for (std::size_t j = 0; j < e.n && !visible; ++j) {
        const Term& t = e.terms[j];
        const bool cut = t.kind == Kind::gaussian || t.kind == Kind::gauss_product || t.kind == Kind::spike ||
                         t.kind == Kind::sigmoid;
        for (std::size_t i = 0; i + 1 < t.np && !visible; ++i) {
            const double m = std::max(t.in_l[i], t.in_r[i]) / t.k;
            visible = cut ? m >= 1e-17 : m > 0.0;
        }
    }

    // Each shape is evaluated once per point however many rules activate it (Gaussians inline),
    // then the copies are folded with ACT and ACCU fixed at compile time.
    SumTerms sums;
    for (std::size_t j = 0; j < e.n; ++j) {
        const Term& t = e.terms[j];
        if (same[j] == j) {
            sums.shapes[sums.n_shapes] = SumTerms::shape(t);
            sums.shape_of[j] = sums.n_shapes++;
        } else {
            sums.shape_of[j] = sums.shape_of[same[j]];
        }
        sums.degree[j] = degree[j];
        sums.clip[j] = t.clip;
    }
    sums.n = e.n;
    sums.set_pairs(act, acc);
    if (prepared) {
        nodes.mu = cache->sums_mu.data() + cache->sums_n_breaks;
        nodes.n_terms = cache->own.size();
    }
    const auto run = [&](auto act_c, auto acc_c) {
        constexpr TNorm Act = decltype(act_c)::value;
        constexpr SNorm Acc = decltype(acc_c)::value;
        return integrate_sums([&](double x) { return sums.value<Act, Acc>(x); },
                              [&](const double* const* mu, double* y) { sums.values<Act, Acc>(mu, y); }, nodes, cache,
                              e, peak, visible, agg, defuzzifier, report, result);
    };
    using AC = std::integral_constant<SNorm, SNorm::algebraic_sum>;
    using UC = std::integral_constant<SNorm, SNorm::unbounded_sum>;
    using EC = std::integral_constant<SNorm, SNorm::einstein_sum>;
    const auto by_acc = [&](auto act_c) {
        return acc == SNorm::algebraic_sum ? run(act_c, AC{}) : acc == SNorm::unbounded_sum ? run(act_c, UC{}) : run(act_c, EC{});
    };
    switch (act) {
    case TNorm::minimum: return by_acc(std::integral_constant<TNorm, TNorm::minimum>{});
    case TNorm::product: return by_acc(std::integral_constant<TNorm, TNorm::product>{});
    case TNorm::einstein_product: return by_acc(std::integral_constant<TNorm, TNorm::einstein_product>{});
    default: return by_acc(std::integral_constant<TNorm, TNorm::hamacher_product>{});
    }
}

/// The largest value ACT(degree, height·μ(x)) can take (μ ≤ 1, but Points may go higher).
[[nodiscard]] double activated_bound(const Activated& a, TNorm act) noexcept {
    double top = 1.0;
    if (const auto* p = std::get_if<model::Points>(a.shape))
        for (double y : p->y) top = std::max(top, y);
    return act == TNorm::minimum ? std::min(a.degree, a.height * top) : a.degree * a.height * top;
}

/// The envelope method (MAX accumulation, MIN or PROD activation), leaving out the terms whose
/// activated_bound() is at most `drop_below`; `dropped` is the largest bound left out.
bool envelope_method(Defuzzifier defuzzifier, std::span<const Activated> terms, const Aggregation& agg,
                     double drop_below, DefuzzifyReport* report, double& result, double& dropped) noexcept {
    const double low = agg.low, high = agg.high;
    Engine e;
    e.low = low;
    e.high = high;
    bool any_curved = false;
    double peak = 0.0;
    for (std::size_t i = 0; i < terms.size(); ++i) {
        const Activated& a = terms[i];
        if (!(a.degree > 0.0) || measure_zero(a)) continue;
        if (!(a.height > 0.0) || !std::isfinite(a.height) || !std::isfinite(a.degree)) return false;
        // Under MAX a term activated twice counts once, with its larger degree.
        bool dominated = false;
        for (std::size_t j = 0; j < terms.size() && !dominated; ++j) {
            const Activated& o = terms[j];
            if (j == i || o.shape != a.shape || o.height != a.height) continue;
            dominated = o.degree > a.degree || (o.degree == a.degree && j < i);
        }
        if (dominated) continue;
        if (const double bound = activated_bound(a, agg.activation); bound <= drop_below) {
            dropped = std::max(dropped, bound);
            continue;
        }
        if (e.n == max_terms) return false;
        Term& t = e.terms[e.n];
        bool curved = false;
        if (!make_term(t, a, agg.activation, agg.curved, curved)) return false;
        any_curved = any_curved || curved;
        peak = std::max(peak, a.height * std::max(1.0, a.degree));
        ++e.n;
    }
    if (!any_curved || e.n == 0) return false;
    e.quad = {1e-10 * peak, std::max({std::abs(low), std::abs(high), 1.0})};
    if (!e.symmetric_envelope()) {
        const bool dropped_before = e.drop_below_floor(true);
        if (!e.prepare(agg.activation)) return false;
        if (!dropped_before) e.drop_below_floor(false);
        e.sweep();
    }
    if (e.overflow) return false;
    // As in integrate_sums(): an error E moves the centroid by at most S·E/A, so where the area is
    // far below peak·(high − low), the pieces are integrated again to E ≤ 1e-9·(high − low)·A/S.
    if (const double tol = 1e-9 * e.total.area / e.quad.moment_scale; e.total.error > tol * (high - low))
        e.reintegrate(tol);

    if (report)
        *report = {.area_error = e.total.error, .area = e.total.area, .pieces = static_cast<std::uint32_t>(e.n_pieces),
                   .exact = e.total.exact};
    if (!(e.total.area > 0.0) || !std::isfinite(e.total.area) || !e.visible) {
        result = nan;
        return true;
    }
    if (defuzzifier == Defuzzifier::centroid) {
        result = e.total.moment / e.total.area;
        return true;
    }
    // Bisector: the piece where the running area passes half, then Φ(x) = ∫ᵤˣ μ − target = 0
    // by Newton's method, safeguarded by the piece.
    const double half = 0.5 * e.total.area;
    double cumulative = 0.0;
    for (std::size_t i = 0; i < e.n_pieces; ++i) {
        const Piece& p = e.pieces[i];
        if (cumulative + p.area < half && i + 1 < e.n_pieces) { cumulative += p.area; continue; }
        const double target = std::max(0.0, half - cumulative);
        if (p.constant) {
            result = std::clamp(p.u + target / p.c, p.u, p.v);
            return true;
        }
        const double x0 = p.u + (p.v - p.u) * (p.area > 0.0 ? std::min(1.0, target / p.area) : 0.5);
        const auto density = [&](double x) { return value(e.terms[p.term], x); };
        result = solve_area([&](double x) { return e.integrate(p, p.u, x).area; }, density, p.u, p.v, x0, target,
                            1e-14 * e.total.area);
        return true;
    }
    result = nan;
    return true;
}

} // namespace

bool defuzzify_curved(Defuzzifier defuzzifier, std::span<const Activated> terms, const Aggregation& agg,
                      DefuzzifyReport* report, double& result) noexcept {
    if (!agg.fast_paths || !agg.curved_fast_path || agg.resolution != 0) return false;
    if (defuzzifier != Defuzzifier::centroid && defuzzifier != Defuzzifier::bisector) return false;
    const double low = agg.low, high = agg.high;
    if (!std::isfinite(low) || !std::isfinite(high) || !(high > low)) return false;
    if (agg.curved && (agg.curved->low != low || agg.curved->high != high)) {
        Aggregation own = agg;
        own.curved = nullptr;
        return defuzzify_curved(defuzzifier, terms, own, report, result);
    }
    const bool min_prod = agg.activation == TNorm::minimum || agg.activation == TNorm::product;
    if (agg.accumulation != SNorm::maximum) {
        if (min_prod && gaussian_sums(defuzzifier, terms, agg, report, result)) return true;
        return smooth_sums(defuzzifier, terms, agg, report, result);
    }
    if (!min_prod) return false;

    // A term whose activated value never exceeds B raises μ by at most B anywhere, so leaving
    // out every term below B moves the centroid by at most B·L²/A (L the range, A the area
    // without them). Terms below 1e-15 of the largest bound are left out when, afterwards,
    // B·L ≤ 1e-11·A: the centroid then moves by at most 1e-11·L. Otherwise they are put back.
    if (defuzzifier == Defuzzifier::centroid) {
        double largest = 0.0;
        for (const Activated& a : terms)
            if (a.degree > 0.0 && a.height > 0.0) largest = std::max(largest, activated_bound(a, agg.activation));
        double dropped = 0.0;
        DefuzzifyReport partial;
        const bool applies = envelope_method(defuzzifier, terms, agg, 1e-15 * largest, &partial, result, dropped);
        if (dropped == 0.0 && !applies) return false;
        if (applies && (dropped == 0.0 || (std::isfinite(result) && dropped * (high - low) <= 1e-11 * partial.area))) {
            if (report) *report = partial;
            return true;
        }
    }
    double dropped = 0.0;
    return envelope_method(defuzzifier, terms, agg, 0.0, report, result, dropped);
}


} // namespace fuzzy::eval::detail

namespace fuzzy::eval {

CurvedOutput prepare_curved(model::Defuzzifier defuzzifier, std::span<const model::Membership* const> shapes,
                            const Aggregation& agg) {
    using detail::max_own;
    CurvedOutput c;
    const double low = agg.low, high = agg.high;
    if (agg.resolution != 0 || (defuzzifier != model::Defuzzifier::centroid && defuzzifier != model::Defuzzifier::bisector) ||
        !std::isfinite(low) || !std::isfinite(high) || !(high > low))
        return c;
    c.low = low;
    c.high = high;
    c.own.resize(shapes.size());
    std::vector<detail::Term> terms(shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        detail::Term& t = terms[i];
        bool curved = false;
        if (!shapes[i] || !detail::make_shape(t, shapes[i], curved)) continue;
        std::array<double, max_own> xs{}, mu_l{}, mu_r{};
        const std::size_t m = detail::own_intervals(t, low, high, xs.data(), mu_l.data(), mu_r.data());
        c.own[i] = {static_cast<std::uint32_t>(c.own_x.size()), static_cast<std::uint32_t>(m), true, curved,
                    static_cast<std::uint8_t>(t.kind), static_cast<std::uint8_t>(t.bell_power), detail::inf, 0.0};
        for (std::size_t k = 0; k + 1 < m; ++k) {
            // NaN stays (std::min/max keep their first argument when a comparison fails)
            for (const double v : {mu_l[k], mu_r[k]}) {
                c.own[i].mu_min = std::isnan(v) ? v : std::min(c.own[i].mu_min, v);
                c.own[i].mu_max = std::isnan(v) ? v : std::max(c.own[i].mu_max, v);
            }
        }
        c.own_x.insert(c.own_x.end(), xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(m));
        c.own_mu_l.insert(c.own_mu_l.end(), mu_l.begin(), mu_l.begin() + static_cast<std::ptrdiff_t>(m));
        c.own_mu_r.insert(c.own_mu_r.end(), mu_r.begin(), mu_r.begin() + static_cast<std::ptrdiff_t>(m));
        if (c.bell_power == 0 && t.kind == detail::Kind::bell && t.bell_power >= 2) detail::prepare_bell_table(t.bell_power, c);
    }

    // Sums of Gaussians: the products of every subset of the terms, and their erfc and e^{−z²} at
    // the range's ends, as GaussSum makes them from heights of 1
    model::SNorm acc = agg.accumulation;
    if (acc == model::SNorm::normalized_sum && agg.nsum == model::NormalizedSumMode::global) acc = model::SNorm::unbounded_sum;
    const bool gauss_acc = acc == model::SNorm::algebraic_sum || acc == model::SNorm::unbounded_sum;
    const bool min_prod = agg.activation == model::TNorm::minimum || agg.activation == model::TNorm::product;
    bool all_gaussian = gauss_acc && min_prod && !shapes.empty() && shapes.size() <= detail::max_sum_terms;
    for (std::size_t i = 0; i < shapes.size() && all_gaussian; ++i) {
        const auto* g = shapes[i] ? std::get_if<model::Gaussian>(shapes[i]) : nullptr;
        all_gaussian = g && std::isfinite(g->mean) && std::isfinite(g->sd) && g->sd != 0.0;
    }
    if (all_gaussian) {
        c.gauss_products.resize(std::size_t{1} << shapes.size());
        for (std::size_t s = 1; s < c.gauss_products.size(); ++s) {
            const std::size_t i = static_cast<std::size_t>(std::countr_zero(s)), smaller = s & (s - 1);
            const auto& g = std::get<model::Gaussian>(*shapes[i]);
            const double alpha = 0.5 / (g.sd * g.sd), mean = g.mean;
            double e = 0.0, a = alpha, m = mean;
            if (smaller != 0) { // as GaussSum::moments: from the product without the lowest member
                const CurvedOutput::GaussProduct& q = c.gauss_products[smaller];
                a = q.a + alpha;
                const double dm = q.m - mean;
                e = q.e - q.a * alpha / a * dm * dm;
                m = (q.a * q.m + alpha * mean) / a;
            }
            // std::exp and std::erfc (once per compiled output; the call's fast_exp and fast_erfc
            // are within a few ulp of them)
            const double k = std::exp(e), r = std::sqrt(a);
            const double zl = r * (low - m), zh = r * (high - m);
            c.gauss_products[s] = {e, k, a, m, r, k * 0.5 * std::sqrt(std::numbers::pi) / r, k * 0.5 / a,
                                   std::erfc(std::abs(zl)), std::exp(-zl * zl), std::erfc(std::abs(zh)), std::exp(-zh * zh)};
        }
    }

    // Smooth sums without a clip: the breakpoints of all prepared terms (a superset of those of the
    // activated ones, so each interval is still smooth) and μ at their nodes, as SumTerms has it.
    const bool smooth_acc = acc == model::SNorm::algebraic_sum || acc == model::SNorm::unbounded_sum ||
                            acc == model::SNorm::einstein_sum;
    const bool no_clip = agg.activation == model::TNorm::product || agg.activation == model::TNorm::einstein_product ||
                         agg.activation == model::TNorm::hamacher_product;
    if (!smooth_acc || !no_clip || shapes.size() > detail::max_terms) return c;
    std::vector<double> breaks;
    for (const CurvedOutput::Own& o : c.own)
        breaks.insert(breaks.end(), c.own_x.begin() + o.begin, c.own_x.begin() + o.begin + o.n);
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    constexpr std::size_t points = quadrature::gauss_pair_size;
    if (breaks.size() < 2 || breaks.size() > detail::max_breaks ||
        (breaks.size() - 1) * shapes.size() * points > std::size_t{1} << 16)
        return c;
    c.sums_n_breaks = static_cast<std::uint32_t>(breaks.size());
    c.sums_mu.assign(breaks.size() + (breaks.size() - 1) * shapes.size() * points, 0.0);
    std::copy(breaks.begin(), breaks.end(), c.sums_mu.begin());
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
        std::array<double, points> x{};
        quadrature::gauss_pair_nodes(breaks[i], breaks[i + 1], x.data());
        for (std::size_t j = 0; j < shapes.size(); ++j) {
            if (c.own[j].n == 0) continue;
            const detail::SumTerms::Shape s = detail::SumTerms::shape(terms[j]);
            double* out = c.sums_mu.data() + breaks.size() + (i * shapes.size() + j) * points;
            for (std::size_t k = 0; k < points; ++k) out[k] = detail::SumTerms::shape_mu(s, x[k]);
        }
    }
    return c;
}

} // namespace fuzzy::eval
