// SPDX-License-Identifier: MIT
#pragma once

#include <auv/simulator.hpp>

#include <optional>

namespace auv {

/// The mission metrics of summary.json (docs/auv.md defines each one).
struct Metrics {
    bool collided = false;
    std::optional<double> collision_time_s;
    std::optional<double> collision_x_m;
    std::string collision_point;
    double min_altitude_m = 0.0;          ///< minimum hull clearance over the run
    double min_cb_altitude_m = 0.0;       ///< minimum altitude of the CB
    std::optional<double> time_to_depth_s; ///< first |depth - commanded| <= 0.5 m
    double depth_rmse_clear_m = 0.0;      ///< RMS depth error after time_to_depth where the bottom is >= 60 m below the command
    double clear_time_s = 0.0;            ///< how long that RMS was taken over
    double max_fin_deg = 0.0;
    double fin_saturated_fraction = 0.0;
    double fin_reversals_per_min = 0.0;
    double max_abs_pitch_deg = 0.0;
    double distance_m = 0.0;
    double sim_time_s = 0.0;
    double wall_time_s = 0.0;
    double real_time_factor = 0.0;        ///< simulated seconds per wall-clock second
};

struct MetricsOptions {
    double clear_water_margin_m = 60.0;
    double reach_tolerance_m = 0.5;
    double saturation_tolerance_rad = 0.0002;
    double reversal_hysteresis_rad = 0.00873; ///< 0.5 deg: smaller wiggles are not reversals
};

[[nodiscard]] Metrics compute_metrics(const SimulationResult& result, const SimulationOptions& options,
                                      const VehicleParams& params, const MetricsOptions& metric_options = {});

} // namespace auv
