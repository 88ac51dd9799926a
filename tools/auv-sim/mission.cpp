// SPDX-License-Identifier: MIT
#include "mission.hpp"

#include <auv/fuzzy_controller.hpp>
#include <auv/pid_controller.hpp>

#include <fmt/format.h>

namespace auv_sim {

std::filesystem::path default_rules_dir(const std::filesystem::path& executable) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!executable.empty()) {
        fs::path dir = fs::weakly_canonical(executable, ec).parent_path();
        for (int up = 0; up < 5 && !dir.empty(); ++up) {
            for (const fs::path& candidate : {dir / "rules" / "auv", dir / "share" / "fuzzyc" / "rules" / "auv"}) {
                if (fs::is_directory(candidate, ec)) return candidate;
            }
            if (dir == dir.parent_path()) break;
            dir = dir.parent_path();
        }
    }
    return fs::path(AUV_SOURCE_DIR) / "rules" / "auv";
}

std::unique_ptr<auv::DepthPitchController> make_controller(const Mission& mission, std::vector<std::string>& errors) {
    if (mission.controller == "pid") return std::make_unique<auv::PidController>(mission.scenario.pid);
    if (mission.controller == "fuzzy") {
        auv::FuzzyControllerOptions options;
        options.altimeter_max_range_m = mission.scenario.simulation.sensors.altimeter_max_range_m;
        options.fin_max_rad = mission.vehicle.fins.max_angle_rad;
        return auv::FuzzyController::load(mission.scenario.rules, options, errors);
    }
    errors.push_back(fmt::format("auv-sim: error: unknown controller '{}' (expected 'fuzzy' or 'pid')", mission.controller));
    return nullptr;
}

RunOutcome fly(const Mission& mission, auv::DepthPitchController& controller) {
    const auv::Simulator sim(mission.vehicle, mission.scenario.bottom, mission.scenario.simulation);
    RunOutcome out;
    out.result = sim.run(controller);
    out.metrics = auv::compute_metrics(out.result, mission.scenario.simulation, mission.vehicle);
    return out;
}

} // namespace auv_sim
