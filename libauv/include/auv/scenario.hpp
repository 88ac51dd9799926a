// SPDX-License-Identifier: MIT
#pragma once

#include <auv/bottom.hpp>
#include <auv/pid_controller.hpp>
#include <auv/simulator.hpp>
#include <auv/vehicle.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace auv {

/// The five rule files of the fuzzy controller; empty means "the project's rules/auv/ file".
struct RulePaths {
    std::filesystem::path depth, avoidance, arbiter, pitch, heading;
};

/// Ranges of the Monte-Carlo variants drawn by `auv-sim sweep` (uniform, per run).
struct SweepOptions {
    double noise_scale_max = 2.0;          ///< sensor sigmas scaled by U(0.5, max)
    double dropout_rate_max = 0.3;         ///< altimeter dropout rate U(0, max)
    double current_north_max_mps = 0.3;    ///< north current U(-max, max)
    double current_down_max_mps = 0.05;    ///< vertical current U(-max, max)
};

/// Vehicle changes a scenario may ask for (all optional; the data file's values otherwise).
struct VehicleOverrides {
    std::optional<double> buoyancy_N;
    std::optional<double> fin_effectiveness;
    std::optional<double> Z_ww_kg_per_m;
    std::optional<double> fin_rate_limit_rad_s;
    std::optional<double> fin_time_constant_s;
    std::optional<double> fin_max_rad;
    std::optional<double> propeller_torque_Nm;
};

/// A parsed scenario file (docs/auv.md lists every key).
struct Scenario {
    std::filesystem::path file;
    std::string name;
    std::string description;
    SimulationOptions simulation;
    Bottom bottom = Bottom::flat(1e4);
    RulePaths rules;                 ///< already resolved relative to the scenario file
    std::string controller = "fuzzy";
    PidOptions pid;
    VehicleOverrides vehicle;
    SweepOptions sweep;
};

/// Reads a scenario file. Every mistake (unknown key, wrong type, bad value, missing 'bottom')
/// becomes one message "FILE: error: ..." naming the key; nullopt when there is any.
[[nodiscard]] std::optional<Scenario> load_scenario(const std::filesystem::path& file, std::vector<std::string>& errors);
/// The same from text; relative paths resolve against base_dir.
[[nodiscard]] std::optional<Scenario> parse_scenario(const std::string& text, const std::filesystem::path& file_label,
                                                     std::vector<std::string>& errors);

/// Applies the overrides to the vehicle parameters (and recomputes the mass matrices).
void apply_overrides(const VehicleOverrides& overrides, VehicleParams& params);

} // namespace auv
