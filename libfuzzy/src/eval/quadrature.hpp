// SPDX-License-Identifier: MIT
#pragma once

// Quadrature rules on [a, b]: the Gauss–Kronrod 7/15 pair and Gauss–Legendre rules up to 32
// points (nodes computed once, on first use, by Newton's method on Pₙ).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

namespace fuzzy::eval::quadrature {

/// Kronrod nodes on [−1, 1] (the positive half; xk[7] = 0) with their weights; the 7-point
/// Gauss rule uses xk[1], xk[3], xk[5], xk[7] with weights wg.
inline constexpr std::array<double, 8> kronrod_x{
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
inline constexpr std::array<double, 8> kronrod_w{
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr std::array<double, 4> gauss7_w{
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

inline constexpr std::size_t max_legendre = 32;

struct LegendreTable {
    // nodes[n][i], weights[n][i] for the n-point rule on [−1, 1], i < n.
    std::array<std::array<double, max_legendre>, max_legendre + 1> nodes{};
    std::array<std::array<double, max_legendre>, max_legendre + 1> weights{};
};

inline const LegendreTable& legendre() noexcept {
    static const LegendreTable table = [] {
        LegendreTable t;
        for (std::size_t n = 1; n <= max_legendre; ++n) {
            for (std::size_t i = 0; i < n; ++i) {
                double x = std::cos(std::numbers::pi * (static_cast<double>(i) + 0.75) /
                                    (static_cast<double>(n) + 0.5));
                double dp = 1.0;
                for (int it = 0; it < 30; ++it) {
                    double p0 = 1.0, p1 = x;
                    for (std::size_t k = 2; k <= n; ++k) {
                        const double kk = static_cast<double>(k);
                        const double p2 = ((2.0 * kk - 1.0) * x * p1 - (kk - 1.0) * p0) / kk;
                        p0 = p1;
                        p1 = p2;
                    }
                    if (n == 1) { p1 = x; p0 = 1.0; }
                    // P'ₙ(x) = n (x Pₙ − Pₙ₋₁) / (x² − 1)
                    dp = static_cast<double>(n) * (x * p1 - p0) / (x * x - 1.0);
                    const double dx = p1 / dp;
                    x -= dx;
                    if (std::abs(dx) <= 1e-16) break; // Newton from Tricomi's guess: a few steps
                }
                // recompute the derivative at the converged node
                double p0 = 1.0, p1 = x;
                for (std::size_t k = 2; k <= n; ++k) {
                    const double kk = static_cast<double>(k);
                    const double p2 = ((2.0 * kk - 1.0) * x * p1 - (kk - 1.0) * p0) / kk;
                    p0 = p1;
                    p1 = p2;
                }
                dp = static_cast<double>(n) * (x * p1 - p0) / (x * x - 1.0);
                t.nodes[n][i] = x;
                t.weights[n][i] = 2.0 / ((1.0 - x * x) * dp * dp);
            }
        }
        return t;
    }();
    return table;
}

/// The 15-point Gauss–Kronrod rule for ∫f and ∫x·f on [a, b], with QUADPACK's error estimate:
/// |K15 − G7| scaled by the integrand's variation (resasc), which tracks the true error of K15
/// on smooth pieces far better than |K15 − G7| itself; the moment's estimate is divided by
/// `moment_scale` so that the two add up in units of ∫f. Fills a default-constructible M with
/// `area`, `moment` and `error`.
template <class M, class F>
M gk15(const F& f, double a, double b, double moment_scale) noexcept {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    std::array<double, 15> fs{}, xs{};
    xs[7] = c;
    for (std::size_t i = 0; i < 7; ++i) {
        const double dx = h * kronrod_x[i];
        xs[i] = c - dx;
        xs[14 - i] = c + dx;
    }
    for (std::size_t i = 0; i < 15; ++i) fs[i] = f(xs[i]);
    const auto weight_k = [](std::size_t i) { return kronrod_w[i < 8 ? i : 14 - i]; };
    double kf = 0.0, km = 0.0, gf = 0.0, gm = 0.0;
    for (std::size_t i = 0; i < 15; ++i) {
        kf += weight_k(i) * fs[i];
        km += weight_k(i) * fs[i] * xs[i];
        const std::size_t k = i < 8 ? i : 14 - i;
        if (k % 2 == 1 || k == 7) {
            const double wg = gauss7_w[k / 2];
            gf += wg * fs[i];
            gm += wg * fs[i] * xs[i];
        }
    }
    double asc_f = 0.0, asc_m = 0.0, abs_f = 0.0, abs_m = 0.0;
    const double mf = 0.5 * kf, mm = 0.5 * km;
    for (std::size_t i = 0; i < 15; ++i) {
        asc_f += weight_k(i) * std::abs(fs[i] - mf);
        asc_m += weight_k(i) * std::abs(fs[i] * xs[i] - mm);
        abs_f += weight_k(i) * std::abs(fs[i]);
        abs_m += weight_k(i) * std::abs(fs[i] * xs[i]);
    }
    const auto estimate = [h](double k, double g, double asc, double abs_sum) {
        double err = std::abs(k - g) * h;
        const double resasc = asc * h;
        if (resasc != 0.0 && err != 0.0) {
            const double r = 200.0 * err / resasc;
            err = resasc * std::min(1.0, r * std::sqrt(r)); // r^1.5
        }
        return std::max(err, 50.0 * std::numeric_limits<double>::epsilon() * abs_sum * h);
    };
    M result{};
    result.area = kf * h;
    result.moment = km * h;
    result.error = estimate(kf, gf, asc_f, abs_f) + estimate(km, gm, asc_m, abs_m) / moment_scale;
    return result;
}

/// The nodes of gauss_pair() on [a, b]: gauss_pair_size of them, the 20-point rule's first.
inline constexpr std::size_t gauss_pair_size = 34;

inline void gauss_pair_nodes(double a, double b, double* x) noexcept {
    const auto& t = legendre();
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    for (std::size_t i = 0; i < 20; ++i) x[i] = c + h * t.nodes[20][i];
    for (std::size_t i = 0; i < 14; ++i) x[20 + i] = c + h * t.nodes[14][i];
}

/// The sums behind gauss_pair_values(): the 20- and 14-point rules' ∫f (ah, al) and ∫x·f (mh, ml)
/// on [−1, 1]'s scale (times h = (b − a)/2 they are the integrals), and the 20-point rule's Σw|f|.
struct PairSums {
    double ah, mh, al, ml, abs_sum, h;
};

[[gnu::always_inline]] inline PairSums gauss_pair_sums(const double* y, double a, double b) noexcept {
    constexpr std::size_t hi = 20, lo = 14;
    const auto& t = legendre();
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    PairSums s{0.0, 0.0, 0.0, 0.0, 0.0, h};
    for (std::size_t i = 0; i < hi; ++i) {
        const double x = c + h * t.nodes[hi][i];
        s.ah += t.weights[hi][i] * y[i];
        s.mh += t.weights[hi][i] * y[i] * x;
        s.abs_sum += t.weights[hi][i] * std::abs(y[i]);
    }
    for (std::size_t i = 0; i < lo; ++i) {
        const double x = c + h * t.nodes[lo][i];
        s.al += t.weights[lo][i] * y[hi + i];
        s.ml += t.weights[lo][i] * y[hi + i] * x;
    }
    return s;
}

/// The rounding floor of a pair's estimate, in units of ∫f.
inline double pair_rounding(const PairSums& s) noexcept {
    return 50.0 * std::numeric_limits<double>::epsilon() * s.abs_sum * s.h;
}

/// gauss_pair() from the integrand's values y at gauss_pair_nodes(a, b).
template <class M>
M gauss_pair_values(const double* y, double a, double b, double moment_scale) noexcept {
    const PairSums s = gauss_pair_sums(y, a, b);
    M result{};
    result.area = s.ah * s.h;
    result.moment = s.mh * s.h;
    result.error = std::max((std::abs(s.ah - s.al) + std::abs(s.mh - s.ml) / moment_scale) * s.h, pair_rounding(s));
    return result;
}

/// The 20-point Gauss–Legendre rule for ∫f and ∫x·f on [a, b], with the difference from the
/// 14-point rule as its error estimate (34 evaluations). For analytic integrands it reaches in one
/// panel what gk15() needs several bisections for: the estimate bounds the 14-point rule's error,
/// and the 20-point rule's is smaller still. Fills M like gk15().
template <class M, class F>
M gauss_pair(const F& f, double a, double b, double moment_scale) noexcept {
    std::array<double, gauss_pair_size> x, y; // uninitialised: all filled
    gauss_pair_nodes(a, b, x.data());
    for (std::size_t i = 0; i < gauss_pair_size; ++i) y[i] = f(x[i]);
    return gauss_pair_values<M>(y.data(), a, b, moment_scale);
}

/// Globally adaptive Gauss–Kronrod (QUADPACK's QAG strategy): the segment with the largest
/// error estimate is bisected until the estimates sum to at most `tol`. `rule(a, b)` returns the
/// segment's moments (a default-constructible M with `area`, `moment` and `error`). At most
/// 200 segments (2·200 − 1 rules), so no integrand (a jump the breakpoints missed, a tolerance
/// below rounding noise) makes evaluation take unbounded time; when the bound is reached the
/// work has gone where the error was, and the remaining estimate is in the result's `error`.
/// Segments shorter than 1e-13 relative are not split. `first` is rule(a, b), when the caller has
/// it already. noexcept and allocation-free.
template <class M, class Rule>
M adaptive(const Rule& rule, double a, double b, double tol, const M& first) noexcept {
    struct Seg { double a, b; M m; };
    constexpr std::size_t max_segments = 200;
    std::array<Seg, max_segments> segs; // uninitialised: only the first n are read
    std::size_t n = 0;
    segs[n++] = {a, b, first};
    double error = segs[0].m.error;
    while (error > tol && n < max_segments) {
        std::size_t worst = max_segments;
        for (std::size_t i = 0; i < n; ++i) {
            const Seg& s = segs[i];
            if ((s.b - s.a) <= 1e-13 * std::max(std::abs(s.a), std::abs(s.b))) continue;
            if (worst == max_segments || s.m.error > segs[worst].m.error) worst = i;
        }
        if (worst == max_segments || !(segs[worst].m.error > 0.0)) break;
        const Seg s = segs[worst];
        const double mid = 0.5 * (s.a + s.b);
        segs[worst] = {s.a, mid, rule(s.a, mid)};
        segs[n++] = {mid, s.b, rule(mid, s.b)};
        error = 0.0;
        for (std::size_t i = 0; i < n; ++i) error += segs[i].m.error;
    }
    M total{};
    for (std::size_t i = 0; i < n; ++i) {
        total.area += segs[i].m.area;
        total.moment += segs[i].m.moment;
        total.error += segs[i].m.error;
    }
    return total;
}

template <class M, class Rule>
M adaptive(const Rule& rule, double a, double b, double tol) noexcept {
    return adaptive<M>(rule, a, b, tol, rule(a, b));
}

} // namespace fuzzy::eval::quadrature
