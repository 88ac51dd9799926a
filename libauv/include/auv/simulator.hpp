// SPDX-License-Identifier: MIT
#pragma once

#include <auv/bottom.hpp>
#include <auv/controller.hpp>
#include <auv/sensors.hpp>
#include <auv/vehicle.hpp>

#include <optional>
#include <string>
#include <vector>

namespace auv {

struct SimulationOptions {
    double duration_s = 1500.0;
    double dt_s = 0.01;               ///< RK4 step
    double control_period_s = 0.1;    ///< controller and sensor period (zero-order hold); also the log period
    double commanded_depth_m = 250.0;
    double commanded_heading_rad = 0.0;
    State initial;                    ///< set eta_n, nu_b; the default is the origin at rest
    SensorOptions sensors;
    Vector3d current_n = Vector3d::Zero(); ///< water current in NED, m/s
};

/// One row per control period.
struct LogRow {
    double t_s, x_m, y_m, depth_m, bottom_depth_m;
    double altitude_true_m;      ///< bottom under the CB minus CB depth
    double clearance_m;          ///< the lowest hull point's height above the bottom
    double range_true_m, range_measured_m, altitude_measured_m, depth_measured_m;
    double theta_rad, q_radps, psi_rad, u_mps, w_mps;
    double theta_d_depth_rad, theta_d_avoid_rad, weight_depth, weight_avoid, theta_d_rad;
    double delta_s_cmd_rad, delta_s_rad, delta_r_rad;
};

struct Collision {
    double t_s = 0.0;
    double x_m = 0.0;
    double depth_m = 0.0;          ///< depth of the hull point that touched
    std::string hull_point;        ///< "nose", "tail", "belly", "back", "lower fin", ...
};

struct SimulationResult {
    std::vector<LogRow> log;
    std::optional<Collision> collision;
    State final_state;
    double sim_time_s = 0.0;
    double wall_time_s = 0.0;
};

/// Owns time and integration (Drake's split: derivatives() is the pure model). Each run starts
/// from options.initial, samples the sensors and runs the controller every control period, holds
/// the commands, moves the fins through their actuators and integrates with RK4. Any hull point
/// at or below the bottom ends the run; between steps every hull point's path is checked against
/// the shallowest bottom it passed over, so a vertical cliff cannot be crossed unseen.
class Simulator {
public:
    Simulator(VehicleParams params, Bottom bottom, SimulationOptions options);

    [[nodiscard]] const VehicleParams& params() const noexcept { return params_; }
    [[nodiscard]] const Bottom& bottom() const noexcept { return bottom_; }
    [[nodiscard]] const SimulationOptions& options() const noexcept { return options_; }

    /// Runs one mission; thread-safe for distinct controllers (the Simulator itself is const).
    [[nodiscard]] SimulationResult run(DepthPitchController& controller) const;

    /// Height of the lowest hull point above the bottom (negative: inside the bottom).
    [[nodiscard]] double hull_clearance_m(const State& x, const char** lowest_point = nullptr) const;

private:
    [[nodiscard]] std::optional<Collision> check_path(const State& from, const State& to, double t_s) const;

    VehicleParams params_;
    Bottom bottom_;
    SimulationOptions options_;
    std::vector<HullPoint> hull_;
    double hull_reach_m_ = 0.0;
};

} // namespace auv
