// SPDX-License-Identifier: MIT
#include <auv/pid_controller.hpp>
#include <auv/vehicle.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace auv {

void PidController::reset() {
    integral_ = 0.0;
    previous_error_ = 0.0;
    started_ = false;
    last_altitude_t_ = -1e9;
    avoiding_ = false;
}

ControllerOutput PidController::update(const ControllerInput& in) {
    const PidOptions& o = options_;
    ControllerOutput out;

    // First-order low-pass on the measured depth; it keeps sensor noise off the fins.
    const double a_depth = o.depth_filter_s > 0.0 ? std::exp(-in.dt_s / o.depth_filter_s) : 0.0;
    depth_ = started_ ? a_depth * depth_ + (1.0 - a_depth) * in.depth_m : in.depth_m;
    const double error = in.commanded_depth_m - depth_;
    const double derivative = started_ ? (error - previous_error_) / in.dt_s : 0.0;
    previous_error_ = error;
    started_ = true;
    const double unclamped = -(o.depth_kp * error + o.depth_ki * integral_ + o.depth_kd * derivative);
    out.theta_d_depth_rad = std::clamp(unclamped, -o.theta_d_max_rad, o.theta_d_max_rad);
    // Conditional integration (anti-windup): only near the commanded depth and while the command is
    // not saturated, so the long descent does not wind the integrator up.
    if (std::abs(unclamped) < o.theta_d_max_rad && std::abs(error) < o.depth_integral_band_m) {
        integral_ = std::clamp(integral_ + error * in.dt_s, -o.depth_integral_limit_m_s, o.depth_integral_limit_m_s);
    }

    if (!std::isnan(in.altitude_m)) {
        // First-order low-pass on the altimeter (exact discretisation), restarted after a gap.
        const bool fresh = in.t_s - last_altitude_t_ > o.altitude_hold_s;
        const double a = o.altitude_filter_s > 0.0 ? std::exp(-in.dt_s / o.altitude_filter_s) : 0.0;
        last_altitude_ = fresh ? in.altitude_m : a * last_altitude_ + (1.0 - a) * in.altitude_m;
        last_altitude_t_ = in.t_s;
    }
    const bool altitude_known = in.t_s - last_altitude_t_ <= o.altitude_hold_s;
    // Hysteresis of 2 m on the switch keeps it from toggling on noise.
    if (altitude_known && last_altitude_ < o.switch_altitude_m) avoiding_ = true;
    if (!altitude_known || last_altitude_ > o.switch_altitude_m + 2.0) avoiding_ = false;
    out.theta_d_avoid_rad =
        altitude_known ? std::clamp(o.altitude_kp * (o.target_altitude_m - last_altitude_), -o.theta_d_max_rad, o.theta_d_max_rad)
                       : std::numeric_limits<double>::quiet_NaN(); // no bottom in sight: no opinion
    const bool avoid_wins = avoiding_ && out.theta_d_avoid_rad > out.theta_d_depth_rad;
    out.weight_avoid = avoid_wins ? 1.0 : 0.0;
    out.weight_depth = 1.0 - out.weight_avoid;
    out.theta_d_rad = avoid_wins ? out.theta_d_avoid_rad : out.theta_d_depth_rad;

    out.delta_s_rad = std::clamp(o.pitch_kp * (in.theta_rad - out.theta_d_rad) + o.pitch_kd * in.q_radps, -o.fin_max_rad, o.fin_max_rad);
    out.delta_r_rad = std::clamp(o.heading_kp * wrap_angle(in.psi_rad - in.commanded_heading_rad) + o.heading_kd * in.r_radps,
                                 -o.fin_max_rad, o.fin_max_rad);
    return out;
}

} // namespace auv
