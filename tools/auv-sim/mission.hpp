// SPDX-License-Identifier: MIT
#pragma once

#include <auv/controller.hpp>
#include <auv/metrics.hpp>
#include <auv/scenario.hpp>
#include <auv/simulator.hpp>

#include <chrono>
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

/// How `auv-sim run` watches and paces a run (both off for sweeps).
struct LiveOptions {
    bool watch = false;          ///< reload edited rule files while the vehicle runs
    double realtime_factor = 0;  ///< > 0: simulated time runs this many times faster than wall time
    double status_every_s = 0;   ///< > 0: print a status line every so many simulated seconds
};

/// Builds the controller the mission asks for; nullptr with errors filled when it cannot.
[[nodiscard]] std::unique_ptr<auv::DepthPitchController> make_controller(const Mission& mission,
                                                                         std::vector<std::string>& errors,
                                                                         const LiveOptions& live = {});

/// Wraps a controller so that every control period waits until simulated time / factor has passed
/// on the wall clock (factor <= 0: no waiting), and prints a status line every status_every_s.
class PacedController final : public auv::DepthPitchController {
public:
    PacedController(std::unique_ptr<auv::DepthPitchController> inner, LiveOptions live);
    [[nodiscard]] std::string_view name() const noexcept override { return inner_->name(); }
    void reset() override;
    auv::ControllerOutput update(const auv::ControllerInput& in) override;

private:
    std::unique_ptr<auv::DepthPitchController> inner_;
    LiveOptions live_;
    std::chrono::steady_clock::time_point start_{};
    double next_status_s_ = 0.0;
};

struct RunOutcome {
    auv::SimulationResult result;
    auv::Metrics metrics;
};

/// Flies the mission once.
[[nodiscard]] RunOutcome fly(const Mission& mission, auv::DepthPitchController& controller);

} // namespace auv_sim
