// SPDX-License-Identifier: MIT
#pragma once

// Quadrature rules on [a, b]: the Gauss–Kronrod 7/15 pair and Gauss–Legendre rules up to 32
// points (nodes computed once, on first use, by Newton's method on Pₙ).

#include <array>
#include <cmath>
#include <cstddef>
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

} // namespace fuzzy::eval::quadrature
