// SPDX-License-Identifier: MIT
#pragma once

#include <auv/controller.hpp>
#include <auv/metrics.hpp>
#include <auv/scenario.hpp>
#include <auv/simulator.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace auv_sim {

/// Everything one run needs, resolved: vehicle, scenario, rule files, controller kind.
struct Mission {
    auv::Scenario scenario;
    auv::VehicleParams vehicle;
    std::string controller;          ///< "pid" or "fuzzy"
    std::filesystem::path rules_dir; ///< where the default rule files are
};

/// The project's rules/auv/ directory: next to or above the executable, else the source tree.
[[nodiscard]] std::filesystem::path default_rules_dir(const std::filesystem::path& executable);

/// Builds the controller the mission asks for; nullptr with errors filled when it cannot.
[[nodiscard]] std::unique_ptr<auv::DepthPitchController> make_controller(const Mission& mission,
                                                                         std::vector<std::string>& errors);

struct RunOutcome {
    auv::SimulationResult result;
    auv::Metrics metrics;
};

/// Flies the mission once.
[[nodiscard]] RunOutcome fly(const Mission& mission, auv::DepthPitchController& controller);

} // namespace auv_sim
