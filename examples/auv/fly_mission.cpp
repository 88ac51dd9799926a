// SPDX-License-Identifier: MIT
// The smallest libauv program: load the REMUS-100, lay a bottom, fly the PID baseline, print metrics.
//
//   build/examples/auv/auv_fly_mission [path/to/remus100.json]
#include <auv/bottom.hpp>
#include <auv/metrics.hpp>
#include <auv/pid_controller.hpp>
#include <auv/simulator.hpp>
#include <auv/vehicle.hpp>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    const std::filesystem::path vehicle_file =
        argc > 1 ? std::filesystem::path(argv[1]) : auv::default_vehicle_file(argc > 0 ? argv[0] : "");
    std::string error;
    const std::optional<auv::VehicleParams> remus = auv::load_vehicle_params(vehicle_file, error);
    if (!remus) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }

    // A 20 deg ramp from 320 m up to a 220 m shelf; start at 50 m, commanded 250 m.
    const auv::Bottom bottom = auv::Bottom::points({{0.0, 320.0}, {600.0, 320.0}, {874.7, 220.0}, {3000.0, 220.0}});
    auv::SimulationOptions mission;
    mission.duration_s = 1000.0;
    mission.commanded_depth_m = 250.0;
    mission.initial.eta_n(2) = 50.0;                   // depth, m
    mission.initial.nu_b(0) = remus->trim_speed_mps(); // 1.5436 m/s

    const auv::Simulator sim(*remus, bottom, mission);
    auv::PidController pid;                             // or any auv::DepthPitchController
    const auv::SimulationResult result = sim.run(pid);
    const auv::Metrics m = auv::compute_metrics(result, mission, *remus);

    std::printf("collided: %s\n", m.collided ? "yes" : "no");
    std::printf("minimum hull clearance: %.2f m\n", m.min_altitude_m);
    std::printf("final depth %.1f m at x = %.0f m, altitude %.1f m\n", result.final_state.eta_n(2),
                result.final_state.eta_n(0), result.log.back().altitude_true_m);
    std::printf("%.0f s simulated in %.3f s (%.0fx real time)\n", m.sim_time_s, m.wall_time_s, m.real_time_factor);
    return m.collided ? 2 : 0;
}
