// SPDX-License-Identifier: MIT
#pragma once

#include <auv/controller.hpp>

namespace auv {

/// Gains and limits of the conventional baseline (radians, metres, seconds).
struct PidOptions {
    // Outer depth loop: theta_d = -(kp e + ki int e + kd de/dt), e = commanded - measured depth.
    double depth_kp = 0.05;
    double depth_ki = 0.0005;
    double depth_kd = 0.0;
    double depth_integral_limit_m_s = 100.0;
    double depth_filter_s = 1.0;       ///< low-pass time constant on the measured depth
    double depth_integral_band_m = 3.0;  ///< integrate only within this distance of the command
    double theta_d_max_rad = 0.5236;   ///< 30 deg, REMUS's pitch abort
    // Inner pitch loop: delta_s = kp (theta - theta_d) + kd q.
    double pitch_kp = 2.0;
    double pitch_kd = 1.5;
    // Minimum-altitude switch: below switch_altitude the avoidance behaviour
    // theta_d_avoid = k_alt (target_altitude - altitude) may take over (the larger nose-up wins).
    double target_altitude_m = 15.0;
    double switch_altitude_m = 30.0;
    double altitude_kp = 0.05;
    double altitude_hold_s = 3.0;      ///< keep the last altitude this long through dropouts
    double altitude_filter_s = 1.0;    ///< low-pass time constant on the measured altitude
    // Heading hold: delta_r = kp wrap(psi - psi_d) + kd r.
    double heading_kp = 1.0;
    double heading_kd = 1.0;
    double fin_max_rad = 0.2374;
};

/// The conventional baseline: PID depth autopilot (depth -> theta_d -> delta_s) with a
/// minimum-altitude switch, and a PD heading hold on the rudder.
class PidController final : public DepthPitchController {
public:
    explicit PidController(const PidOptions& options = {}) : options_(options) {}
    [[nodiscard]] std::string_view name() const noexcept override { return "pid"; }
    void reset() override;
    ControllerOutput update(const ControllerInput& in) override;
    [[nodiscard]] const PidOptions& options() const noexcept { return options_; }

private:
    PidOptions options_;
    double integral_ = 0.0;
    double previous_error_ = 0.0;
    double depth_ = 0.0;
    bool started_ = false;
    double last_altitude_ = 0.0;
    double last_altitude_t_ = -1e9;
    bool avoiding_ = false;
};

} // namespace auv
