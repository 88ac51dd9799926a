// SPDX-License-Identifier: MIT
// auv-sim: flies the REMUS-100 mission of a scenario file and writes logs, metrics and pictures.
#include "mission.hpp"
#include "output.hpp"

#include <auv/fuzzy_controller.hpp>
#include <auv/scenario.hpp>
#include <auv/vehicle.hpp>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

namespace fs = std::filesystem;

namespace {

struct RunOptions {
    fs::path scenario;
    fs::path out;
    fs::path rules_dir;
    std::string controller;   ///< empty: the scenario's choice
    fs::path vehicle_file;
    auv_sim::LiveOptions live;  ///< run only
};

struct SweepCliOptions {
    RunOptions common;
    int runs = 20;
    std::uint64_t seed = 1;
    int jobs = 0;             ///< 0: all cores
};

void print_errors(const std::vector<std::string>& errors) {
    for (const std::string& e : errors) std::fprintf(stderr, "%s\n", e.c_str());
}

/// Loads vehicle and scenario and resolves the rule files; nullopt after printing the errors.
std::optional<auv_sim::Mission> setup(const RunOptions& o, const fs::path& executable) {
    std::vector<std::string> errors;
    std::optional<auv::Scenario> scenario = auv::load_scenario(o.scenario, errors);
    if (!scenario) {
        print_errors(errors);
        return std::nullopt;
    }
    const fs::path vehicle_file = o.vehicle_file.empty() ? auv::default_vehicle_file(executable) : o.vehicle_file;
    std::string error;
    std::optional<auv::VehicleParams> vehicle = auv::load_vehicle_params(vehicle_file, error);
    if (!vehicle) {
        std::fprintf(stderr, "auv-sim: error: %s\n", error.c_str());
        return std::nullopt;
    }
    auv::apply_overrides(scenario->vehicle, *vehicle);

    auv_sim::Mission m{std::move(*scenario), std::move(*vehicle), "", {}};
    m.rules_dir = o.rules_dir.empty() ? auv_sim::default_rules_dir(executable) : o.rules_dir;
    auv::RulePaths& rp = m.scenario.rules;
    const auto resolve = [&](fs::path& p, const char* name) {
        if (!o.rules_dir.empty() || p.empty()) p = m.rules_dir / name;
    };
    resolve(rp.depth, "depth.fcl");
    resolve(rp.avoidance, "avoidance.fcl");
    resolve(rp.arbiter, "arbiter.fcl");
    resolve(rp.pitch, "pitch.fcl");
    resolve(rp.heading, "heading.fcl");
    m.controller = o.controller.empty() ? m.scenario.controller : o.controller;
    if (o.controller.empty() && m.controller == "fuzzy" && !auv::fuzzy_controller_available()) {
        std::fprintf(stderr, "auv-sim: note: this build's libfuzzy cannot load rule files yet; flying the PID baseline\n");
        m.controller = "pid";
    }
    return m;
}

int run_command(const RunOptions& o, const fs::path& executable) {
    const std::optional<auv_sim::Mission> mission = setup(o, executable);
    if (!mission) return 1;
    std::vector<std::string> errors;
    if (o.live.watch && mission->controller != "fuzzy") {
        std::fprintf(stderr, "auv-sim: note: --watch follows rule files; the %s controller has none\n", mission->controller.c_str());
    } else if (o.live.watch && o.live.realtime_factor <= 0.0) {
        std::fprintf(stderr, "auv-sim: note: without --realtime the run takes well under a second; "
                             "try --realtime 10 to have time to edit\n");
    }
    if (o.live.watch && mission->controller == "fuzzy") {
        std::fprintf(stderr, "auv-sim: watching the rule files (depth %s, avoidance %s, arbiter %s, pitch %s, heading %s)\n",
                     mission->scenario.rules.depth.string().c_str(), mission->scenario.rules.avoidance.string().c_str(),
                     mission->scenario.rules.arbiter.string().c_str(), mission->scenario.rules.pitch.string().c_str(),
                     mission->scenario.rules.heading.string().c_str());
    }
    std::unique_ptr<auv::DepthPitchController> controller = auv_sim::make_controller(*mission, errors, o.live);
    if (!controller) {
        print_errors(errors);
        return 1;
    }
    const auv_sim::RunOutcome outcome = auv_sim::fly(*mission, *controller);

    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) {
        std::fprintf(stderr, "auv-sim: error: cannot create '%s': %s\n", o.out.string().c_str(), ec.message().c_str());
        return 1;
    }
    std::string error;
    if (!auv_sim::write_log_csv(o.out / "log.csv", outcome.result, error) ||
        !auv_sim::write_text(o.out / "summary.json", auv_sim::metrics_json(*mission, outcome) + "\n", error) ||
        !auv_sim::write_plots(o.out, *mission, outcome, error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    const auv::Metrics& m = outcome.metrics;
    std::printf("%s (%s): %s, min hull clearance %.2f m, depth RMSE in clear water %.3f m, max fin %.1f deg, "
                "%.1f fin reversals/min, %.0f m in %.0f s simulated (%.0fx real time)\n",
                mission->scenario.name.c_str(), mission->controller.c_str(),
                m.collided ? fmt::format("COLLISION at t = {:.1f} s ({})", *m.collision_time_s, m.collision_point).c_str() : "no collision",
                m.min_altitude_m, m.depth_rmse_clear_m, m.max_fin_deg, m.fin_reversals_per_min, m.distance_m, m.sim_time_s,
                m.real_time_factor);
    std::printf("wrote %s/{log.csv,summary.json,trajectory.svg,pitch_fin.svg,arbiter.svg}\n", o.out.string().c_str());
    return 0;
}

int sweep_command(const SweepCliOptions& o, const fs::path& executable) {
    const std::optional<auv_sim::Mission> base = setup(o.common, executable);
    if (!base) return 1;
    {
        std::vector<std::string> errors;
        if (!auv_sim::make_controller(*base, errors)) {
            print_errors(errors);
            return 1;
        }
    }
    struct Variant {
        auv_sim::Mission mission;
        double noise_scale = 1.0;
        auv_sim::RunOutcome outcome;
    };
    std::vector<Variant> variants;
    const auv::SweepOptions& range = base->scenario.sweep;
    for (int i = 0; i < o.runs; ++i) {
        std::mt19937_64 rng(o.seed + static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ULL);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        Variant v{*base, 1.0, {}};
        auv::SimulationOptions& s = v.mission.scenario.simulation;
        v.noise_scale = 0.5 + (range.noise_scale_max - 0.5) * unit(rng);
        s.sensors.depth_noise_m *= v.noise_scale;
        s.sensors.altimeter_noise_m *= v.noise_scale;
        s.sensors.altimeter_dropout_rate = range.dropout_rate_max * unit(rng);
        s.current_n.x() = range.current_north_max_mps * (2.0 * unit(rng) - 1.0);
        s.current_n.z() = range.current_down_max_mps * (2.0 * unit(rng) - 1.0);
        s.sensors.seed = rng();
        variants.push_back(std::move(v));
    }

    const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
        for (std::size_t i = next++; i < variants.size(); i = next++) {
            std::vector<std::string> errors;
            std::unique_ptr<auv::DepthPitchController> c = auv_sim::make_controller(variants[i].mission, errors);
            if (c) variants[i].outcome = auv_sim::fly(variants[i].mission, *c);
        }
    };
    const auto wall_start = std::chrono::steady_clock::now();
    std::vector<std::thread> threads;
    for (int j = 0; j < std::min<int>(jobs, o.runs); ++j) threads.emplace_back(worker);
    for (std::thread& th : threads) th.join();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    std::error_code ec;
    fs::create_directories(o.common.out, ec);
    std::string table =
        "run,sensor_seed,noise_scale,dropout_rate,current_north_mps,current_down_mps,collided,collision_time_s,"
        "min_altitude_m,depth_rmse_clear_m,max_fin_deg,fin_saturated_fraction,fin_reversals_per_min,max_abs_pitch_deg,"
        "distance_m,sim_time_s,wall_time_s\n";
    int collisions = 0;
    double worst_clearance = std::numeric_limits<double>::infinity();
    double worst_rmse = 0.0, sum_rmse = 0.0, sum_rev = 0.0;
    for (std::size_t i = 0; i < variants.size(); ++i) {
        const Variant& v = variants[i];
        const auv::Metrics& m = v.outcome.metrics;
        const auv::SimulationOptions& s = v.mission.scenario.simulation;
        collisions += m.collided ? 1 : 0;
        worst_clearance = std::min(worst_clearance, m.min_altitude_m);
        worst_rmse = std::max(worst_rmse, m.depth_rmse_clear_m);
        sum_rmse += m.depth_rmse_clear_m;
        sum_rev += m.fin_reversals_per_min;
        table += fmt::format("{},{},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{:.3f},{:.4f},{:.2f},{:.4f},{:.2f},{:.2f},{:.1f},{:.1f},{:.3f}\n", i,
                             s.sensors.seed, v.noise_scale, s.sensors.altimeter_dropout_rate, s.current_n.x(), s.current_n.z(),
                             m.collided ? "true" : "false", m.collision_time_s ? fmt::format("{:.2f}", *m.collision_time_s) : "",
                             m.min_altitude_m, m.depth_rmse_clear_m, m.max_fin_deg, m.fin_saturated_fraction,
                             m.fin_reversals_per_min, m.max_abs_pitch_deg, m.distance_m, m.sim_time_s, m.wall_time_s);
    }
    nlohmann::ordered_json j;
    j["scenario"] = base->scenario.name;
    j["controller"] = base->controller;
    j["runs"] = o.runs;
    j["seed"] = o.seed;
    j["threads"] = threads.size();
    j["collisions"] = collisions;
    j["collision_rate"] = o.runs > 0 ? static_cast<double>(collisions) / o.runs : 0.0;
    j["worst_min_altitude_m"] = worst_clearance;
    j["mean_depth_rmse_clear_m"] = o.runs > 0 ? sum_rmse / o.runs : 0.0;
    j["worst_depth_rmse_clear_m"] = worst_rmse;
    j["mean_fin_reversals_per_min"] = o.runs > 0 ? sum_rev / o.runs : 0.0;
    j["wall_time_s"] = wall;
    std::string error;
    if (!auv_sim::write_text(o.common.out / "sweep.csv", table, error) ||
        !auv_sim::write_text(o.common.out / "sweep_summary.json", j.dump(2) + "\n", error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    std::printf("%s (%s): %d runs on %zu threads in %.2f s: %d collisions, worst hull clearance %.2f m, "
                "depth RMSE in clear water mean %.3f m / worst %.3f m\n",
                base->scenario.name.c_str(), base->controller.c_str(), o.runs, threads.size(), wall, collisions,
                worst_clearance, o.runs > 0 ? sum_rmse / o.runs : 0.0, worst_rmse);
    std::printf("wrote %s/{sweep.csv,sweep_summary.json}\n", o.common.out.string().c_str());
    return 0;
}

void add_common(CLI::App& cmd, RunOptions& o) {
    cmd.add_option("scenario", o.scenario, "scenario file (JSON, see docs/auv.md)")->required();
    cmd.add_option("--out", o.out, "output directory")->required();
    cmd.add_option("--rules", o.rules_dir, "directory with depth/avoidance/arbiter/pitch/heading.fcl (overrides the scenario)");
    cmd.add_option("--controller", o.controller, "controller: fuzzy or pid (default: the scenario's, else fuzzy)")
        ->check(CLI::IsMember({"fuzzy", "pid"}));
    cmd.add_option("--vehicle", o.vehicle_file, "vehicle data file (default: the project's libauv/data/remus100.json)");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"auv-sim: fly a REMUS-100 mission over a sea bottom (docs/auv.md)"};
    app.require_subcommand(1);
    RunOptions run;
    CLI::App* run_cmd = app.add_subcommand("run", "fly one scenario and write log.csv, summary.json and three SVG pictures");
    add_common(*run_cmd, run);
    run_cmd->add_flag("--watch", run.live.watch,
                      "reload a rule file when it is saved, while the vehicle runs (a bad edit keeps the last good engine)");
    run_cmd->add_option("--realtime", run.live.realtime_factor,
                        "pace the run: simulated time runs FACTOR times faster than the wall clock (1: real time)")
        ->check(CLI::PositiveNumber);
    run_cmd->add_option("--status", run.live.status_every_s, "print a status line every SECONDS of simulated time (with --realtime: every 10 s of wall time)")
        ->check(CLI::PositiveNumber);
    SweepCliOptions sweep;
    CLI::App* sweep_cmd = app.add_subcommand("sweep", "seeded Monte-Carlo variants (noise, dropouts, current) on all cores");
    add_common(*sweep_cmd, sweep.common);
    sweep_cmd->add_option("--runs", sweep.runs, "number of runs")->check(CLI::Range(1, 100000));
    sweep_cmd->add_option("--seed", sweep.seed, "base seed");
    sweep_cmd->add_option("--jobs", sweep.jobs, "threads (default: all cores)")->check(CLI::Range(0, 256));
    CLI11_PARSE(app, argc, argv);
    const fs::path executable = argc > 0 ? fs::path(argv[0]) : fs::path();
    if (run_cmd->parsed()) {
        if (run.live.realtime_factor > 0.0 && run.live.status_every_s <= 0.0) run.live.status_every_s = 10.0 * run.live.realtime_factor; // a line every 10 s of wall time
        return run_command(run, executable);
    }
    return sweep_command(sweep, executable);
}
