// SPDX-License-Identifier: MIT
#include <auv/metrics.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace auv {

Metrics compute_metrics(const SimulationResult& r, const SimulationOptions& o, const VehicleParams& p,
                        const MetricsOptions& mo) {
    constexpr double to_deg = 180.0 / std::numbers::pi;
    Metrics m;
    m.collided = r.collision.has_value();
    if (r.collision) {
        m.collision_time_s = r.collision->t_s;
        m.collision_x_m = r.collision->x_m;
        m.collision_point = r.collision->hull_point;
    }
    m.sim_time_s = r.sim_time_s;
    m.wall_time_s = r.wall_time_s;
    m.real_time_factor = r.wall_time_s > 0.0 ? r.sim_time_s / r.wall_time_s : 0.0;
    if (r.log.empty()) return m;

    m.min_altitude_m = m.collided ? 0.0 : std::numeric_limits<double>::infinity();
    m.min_cb_altitude_m = std::numeric_limits<double>::infinity();
    double sum_sq = 0.0;
    long n_clear = 0;
    long n_saturated = 0;
    int direction = 0;
    double extreme = r.log.front().delta_s_rad;
    double lo = extreme, hi = extreme;
    long reversals = 0;
    const double fin_limit = p.fins.max_angle_rad;
    for (const LogRow& row : r.log) {
        m.min_altitude_m = std::min(m.min_altitude_m, row.clearance_m);
        m.min_cb_altitude_m = std::min(m.min_cb_altitude_m, row.altitude_true_m);
        const double error = row.depth_m - o.commanded_depth_m;
        if (!m.time_to_depth_s && std::abs(error) <= mo.reach_tolerance_m) m.time_to_depth_s = row.t_s;
        if (m.time_to_depth_s && row.bottom_depth_m >= o.commanded_depth_m + mo.clear_water_margin_m) {
            sum_sq += error * error;
            ++n_clear;
        }
        const double fin = row.delta_s_rad;
        m.max_fin_deg = std::max(m.max_fin_deg, std::abs(fin) * to_deg);
        if (std::abs(fin) >= fin_limit - mo.saturation_tolerance_rad) ++n_saturated;
        m.max_abs_pitch_deg = std::max(m.max_abs_pitch_deg, std::abs(row.theta_rad) * to_deg);
        // A reversal: the fin moves back by more than the hysteresis from its last extreme.
        const double h = mo.reversal_hysteresis_rad;
        if (direction == 0) {
            lo = std::min(lo, fin);
            hi = std::max(hi, fin);
            if (fin - lo > h) direction = 1, extreme = fin;
            else if (hi - fin > h) direction = -1, extreme = fin;
        } else if (direction > 0) {
            if (fin > extreme) extreme = fin;
            else if (extreme - fin > h) ++reversals, direction = -1, extreme = fin;
        } else {
            if (fin < extreme) extreme = fin;
            else if (fin - extreme > h) ++reversals, direction = 1, extreme = fin;
        }
    }
    if (n_clear > 0) m.depth_rmse_clear_m = std::sqrt(sum_sq / static_cast<double>(n_clear));
    const double period = r.log.size() > 1 ? r.log[1].t_s - r.log[0].t_s : o.control_period_s;
    m.clear_time_s = static_cast<double>(n_clear) * period;
    m.fin_saturated_fraction = static_cast<double>(n_saturated) / static_cast<double>(r.log.size());
    const double minutes = r.sim_time_s / 60.0;
    m.fin_reversals_per_min = minutes > 0.0 ? static_cast<double>(reversals) / minutes : 0.0;
    m.distance_m = r.final_state.eta_n(0) - o.initial.eta_n(0);
    return m;
}

} // namespace auv
