// SPDX-License-Identifier: MIT
#include "mission.hpp"

#include <auv/fuzzy_controller.hpp>
#include <auv/pid_controller.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>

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

std::unique_ptr<auv::DepthPitchController> make_controller(const Mission& mission, std::vector<std::string>& errors,
                                                           const LiveOptions& live) {
    std::unique_ptr<auv::DepthPitchController> controller;
    if (mission.controller == "pid") {
        controller = std::make_unique<auv::PidController>(mission.scenario.pid);
    } else if (mission.controller == "fuzzy") {
        auv::FuzzyControllerOptions options;
        options.altimeter_max_range_m = mission.scenario.simulation.sensors.altimeter_max_range_m;
        options.fin_max_rad = mission.vehicle.fins.max_angle_rad;
        options.watch = live.watch;
        options.on_message = [](const std::string& message) {
            std::fprintf(stderr, "auv-sim: %s\n", message.c_str());
            std::fflush(stderr);
        };
        controller = auv::FuzzyController::load(mission.scenario.rules, options, errors);
    } else {
        errors.push_back(fmt::format("auv-sim: error: unknown controller '{}' (expected 'fuzzy' or 'pid')", mission.controller));
    }
    if (controller && (live.realtime_factor > 0.0 || live.status_every_s > 0.0)) {
        return std::make_unique<PacedController>(std::move(controller), live);
    }
    return controller;
}

PacedController::PacedController(std::unique_ptr<auv::DepthPitchController> inner, LiveOptions live)
    : inner_(std::move(inner)), live_(live) {}

void PacedController::reset() {
    inner_->reset();
    start_ = std::chrono::steady_clock::now();
    next_status_s_ = 0.0;
}

auv::ControllerOutput PacedController::update(const auv::ControllerInput& in) {
    if (live_.realtime_factor > 0.0) {
        const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(in.t_s / live_.realtime_factor));
        std::this_thread::sleep_until(due);
    }
    const auv::ControllerOutput out = inner_->update(in);
    if (live_.status_every_s > 0.0 && in.t_s >= next_status_s_) {
        next_status_s_ = in.t_s + live_.status_every_s;
        std::printf("t = %7.1f s  depth %7.2f m  altitude %s  pitch %6.2f deg  desired %6.2f deg  fin %6.2f deg\n", in.t_s,
                    in.depth_m, std::isnan(in.range_m) ? "   none" : fmt::format("{:5.1f} m", in.range_m).c_str(),
                    in.theta_rad * 180.0 / std::numbers::pi, out.theta_d_rad * 180.0 / std::numbers::pi,
                    out.delta_s_rad * 180.0 / std::numbers::pi);
        std::fflush(stdout);
    }
    return out;
}

RunOutcome fly(const Mission& mission, auv::DepthPitchController& controller) {
    const auv::Simulator sim(mission.vehicle, mission.scenario.bottom, mission.scenario.simulation);
    RunOutcome out;
    out.result = sim.run(controller);
    out.metrics = auv::compute_metrics(out.result, mission.scenario.simulation, mission.vehicle);
    return out;
}

} // namespace auv_sim
