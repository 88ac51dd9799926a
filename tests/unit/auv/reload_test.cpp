// SPDX-License-Identifier: MIT
// The fuzzy controller's named signals, the depth rules with and without integral action on the
// example scenarios, and hot reload of a rule file in the middle of a run.
#include "test_support.hpp"

#include <auv/fuzzy_controller.hpp>
#include <auv/metrics.hpp>
#include <auv/scenario.hpp>
#include <auv/simulator.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <unistd.h>
#include <vector>

namespace auv {
namespace {

namespace fs = std::filesystem;
constexpr double deg = std::numbers::pi / 180.0;

fs::path rules_dir() { return fs::path(FUZZY_SOURCE_DIR) / "rules" / "auv"; }

RulePaths rules_in(const fs::path& dir) {
    return {dir / "depth.fcl", dir / "avoidance.fcl", dir / "arbiter.fcl", dir / "pitch.fcl", dir / "heading.fcl"};
}

std::string joined(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& l : lines) all += l + "\n";
    return all;
}

/// A fresh copy of the project's rule files in a temporary folder.
struct TempRules {
    fs::path dir;
    TempRules() {
        dir = fs::temp_directory_path() / ("auv_reload_test_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        for (const char* name : {"depth.fcl", "avoidance.fcl", "arbiter.fcl", "pitch.fcl", "heading.fcl"}) {
            fs::copy_file(rules_dir() / name, dir / name, fs::copy_options::overwrite_existing);
        }
    }
    ~TempRules() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    /// Saves like an editor that writes a new file and renames it over the old one.
    void save(const char* name, const std::string& text) const {
        const fs::path tmp = dir / (std::string(name) + ".new");
        std::ofstream(tmp) << text;
        fs::rename(tmp, dir / name);
    }
};

/// Flies a scenario of examples/auv with the project's rules, `depth_file` replacing depth.fcl.
struct Flown {
    SimulationResult result;
    Metrics metrics;
};
Flown fly_example(const std::string& name, const fs::path& depth_file, const fs::path& pitch_file = {}) {
    std::vector<std::string> errors;
    std::optional<Scenario> scenario = load_scenario(fs::path(FUZZY_SOURCE_DIR) / "examples" / "auv" / (name + ".json"), errors);
    EXPECT_TRUE(scenario.has_value()) << joined(errors);
    if (!scenario) return {};
    VehicleParams vehicle = test::load_remus();
    apply_overrides(scenario->vehicle, vehicle);
    RulePaths rules = rules_in(rules_dir());
    rules.depth = depth_file;
    if (!pitch_file.empty()) rules.pitch = pitch_file;
    FuzzyControllerOptions options;
    options.altimeter_max_range_m = scenario->simulation.sensors.altimeter_max_range_m;
    options.fin_max_rad = vehicle.fins.max_angle_rad;
    std::unique_ptr<FuzzyController> c = FuzzyController::load(rules, options, errors);
    EXPECT_NE(c, nullptr) << joined(errors);
    if (!c) return {};
    const Simulator sim(vehicle, scenario->bottom, scenario->simulation);
    Flown f;
    f.result = sim.run(*c);
    f.metrics = compute_metrics(f.result, scenario->simulation, vehicle);
    return f;
}

bool have_engine() { return fuzzy_controller_available() && fs::exists(rules_dir() / "depth.fcl"); }

TEST(FuzzySignals, UnknownInputIsAnErrorListingTheSignals) {
    if (!have_engine()) GTEST_SKIP() << "libfuzzy cannot load rule files in this build";
    TempRules t;
    t.save("depth.fcl", R"(FUNCTION_BLOCK d
VAR_INPUT depth_eror : REAL; END_VAR
VAR_OUTPUT theta_d : REAL; END_VAR
FUZZIFY depth_eror RANGE := (-50 .. 50); TERM all := (-50, 1) (50, 1); END_FUZZIFY
DEFUZZIFY theta_d RANGE := (-30 .. 30); TERM z := 0; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK r RULE 1 : IF depth_eror IS all THEN theta_d IS z; END_RULEBLOCK
END_FUNCTION_BLOCK
)");
    std::vector<std::string> errors;
    EXPECT_EQ(FuzzyController::load(rules_in(t.dir), {}, errors), nullptr);
    ASSERT_EQ(errors.size(), 1u) << joined(errors);
    EXPECT_NE(errors[0].find("depth.fcl: error: input 'depth_eror' is not a signal"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("'depth_error_integral'"), std::string::npos) << errors[0];
    // The pitch loop's signals are not offered to the depth rules.
    EXPECT_EQ(errors[0].find("'theta_e'"), std::string::npos) << errors[0];
    // Every signal is documented with a unit and the files that may read it.
    for (const FuzzySignalInfo& s : fuzzy_signals()) {
        EXPECT_FALSE(s.unit.empty()) << s.name;
        EXPECT_FALSE(s.files.empty()) << s.name;
    }
}

TEST(FuzzySignals, IntegralActionRemovesTheCurrentsDepthOffset) {
    if (!have_engine()) GTEST_SKIP() << "libfuzzy cannot load rule files in this build";
    // The paper's seven rules (proportional only) settle about 1 m deep in the 0.05 m/s downwelling;
    // the same table with the depth-error integral as a second input meets the 0.5 m target.
    const Flown paper = fly_example("current", rules_dir() / "depth_paper.fcl");
    const Flown pi = fly_example("current", rules_dir() / "depth.fcl");
    EXPECT_FALSE(paper.result.collision.has_value());
    EXPECT_FALSE(pi.result.collision.has_value());
    EXPECT_GT(paper.metrics.depth_rmse_clear_m, 0.7);
    EXPECT_LT(pi.metrics.depth_rmse_clear_m, 0.5);
    EXPECT_NEAR(pi.result.log.back().depth_m, 250.0, 0.5);
}

TEST(FuzzySignals, ExampleScenariosMeetTheTargets) {
    if (!have_engine()) GTEST_SKIP() << "libfuzzy cannot load rule files in this build";
    for (const char* name : {"paper_fig9", "seamount", "slope_20deg_plateau", "sinusoidal_ridges", "flat_shallow",
                             "noisy_dropout", "current"}) {
        SCOPED_TRACE(name);
        const Flown f = fly_example(name, rules_dir() / "depth.fcl");
        EXPECT_FALSE(f.metrics.collided);
        EXPECT_GE(f.metrics.min_altitude_m, 3.0);
        EXPECT_LT(f.metrics.depth_rmse_clear_m, 0.5);
        EXPECT_LT(f.metrics.fin_saturated_fraction, 0.01);
        EXPECT_LT(f.metrics.fin_reversals_per_min, 10.0); // no chattering
    }
    const Flown cliff = fly_example("vertical_cliff", rules_dir() / "depth.fcl");
    EXPECT_TRUE(cliff.metrics.collided);
}

double mean_dive_pitch_error_deg(const SimulationResult& r) {
    double sum = 0.0;
    int n = 0;
    for (const LogRow& row : r.log) {
        if (row.t_s < 60.0 || row.t_s > 200.0) continue; // the 27 deg dive, well before 250 m
        sum += (row.theta_rad - row.theta_d_rad) / deg;
        ++n;
    }
    return n > 0 ? sum / n : 0.0;
}

TEST(FuzzySignals, PitchTrimRemovesTheDivesPitchError) {
    if (!have_engine()) GTEST_SKIP() << "libfuzzy cannot load rule files in this build";
    // Table 1 alone needs a steady pitch error to hold the fin the dive needs (Munk moment).
    const Flown table1 = fly_example("paper_fig9", rules_dir() / "depth.fcl", rules_dir() / "pitch_paper.fcl");
    const Flown trimmed = fly_example("paper_fig9", rules_dir() / "depth.fcl", rules_dir() / "pitch.fcl");
    EXPECT_GT(mean_dive_pitch_error_deg(table1.result), 2.0);
    EXPECT_LT(std::abs(mean_dive_pitch_error_deg(trimmed.result)), 0.2);
    // The start of the dive: the fin pushes the nose down and brakes, never swinging to nose up.
    double min_fin = 0.0;
    for (const LogRow& row : trimmed.result.log) {
        if (row.t_s <= 30.0) min_fin = std::min(min_fin, row.delta_s_rad / deg);
    }
    EXPECT_GT(min_fin, -0.5);
}

/// Runs the controller and, before the control periods at the given times, does something
/// (edit a file, call check_rule_files()).
class Scripted final : public DepthPitchController {
public:
    struct Step {
        double t_s;
        std::function<void()> action;
        bool done = false;
    };
    Scripted(FuzzyController& inner, std::vector<Step> steps) : inner_(inner), steps_(std::move(steps)) {}
    std::string_view name() const noexcept override { return "scripted"; }
    void reset() override { inner_.reset(); }
    ControllerOutput update(const ControllerInput& in) override {
        for (Step& s : steps_) {
            if (!s.done && in.t_s >= s.t_s - 1e-9) {
                s.done = true;
                s.action();
            }
        }
        return inner_.update(in);
    }

private:
    FuzzyController& inner_;
    std::vector<Step> steps_;
};

constexpr const char* kClimb10 = R"((* any depth error: 10 degrees nose up *)
FUNCTION_BLOCK climb
VAR_INPUT depth_error : REAL; END_VAR
VAR_OUTPUT theta_d : REAL; END_VAR
FUZZIFY depth_error RANGE := (-1000 .. 1000); TERM all := (-1000, 1) (1000, 1); END_FUZZIFY
DEFUZZIFY theta_d RANGE := (-30 .. 30); TERM up := 10; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK r RULE 1 : IF depth_error IS all THEN theta_d IS up; END_RULEBLOCK
END_FUNCTION_BLOCK
)";

TEST(HotReload, EditsTakeEffectMidRunAndBadEditsKeepTheLastGoodEngine) {
    if (!have_engine()) GTEST_SKIP() << "libfuzzy cannot load rule files in this build";
    TempRules t;
    std::vector<std::string> messages;
    FuzzyControllerOptions options;
    options.watch = true;
    options.watch_poll_s = 0.0; // no watcher thread: the test decides when the files are read
    options.on_message = [&](const std::string& m) { messages.push_back(m); };
    std::vector<std::string> errors;
    std::unique_ptr<FuzzyController> c = FuzzyController::load(rules_in(t.dir), options, errors);
    ASSERT_NE(c, nullptr) << joined(errors);
    EXPECT_EQ(c->generations(), (std::vector<std::uint64_t>{1, 1, 1, 1, 1}));

    std::size_t swapped_broken = 99, swapped_good = 99, swapped_foreign = 99;
    std::vector<std::uint64_t> generations_after_broken;
    std::string climb_with_foo = kClimb10;
    climb_with_foo.replace(climb_with_foo.find("VAR_INPUT depth_error : REAL;"), 29, "VAR_INPUT depth_error : REAL; foo : REAL;");
    Scripted script(*c, {
        {100.0, [&] {
             t.save("depth.fcl", "FUNCTION_BLOCK broken\nVAR_INPUT depth_error : REAL END_VAR\n");
             swapped_broken = c->check_rule_files();
         }},
        {150.0, [&] { generations_after_broken = c->generations(); }},
        {200.0, [&] {
             t.save("depth.fcl", kClimb10);
             swapped_good = c->check_rule_files();
         }},
        {300.0, [&] {
             t.save("depth.fcl", climb_with_foo);
             swapped_foreign = c->check_rule_files();
         }},
    });

    SimulationOptions o;
    o.duration_s = 400.0;
    o.initial.eta_n(2) = 50.0;
    o.initial.nu_b(0) = 1.5436;
    o.commanded_depth_m = 250.0;
    const Simulator sim(test::load_remus(), Bottom::flat(1000.0), o);
    const SimulationResult r = sim.run(script);
    ASSERT_FALSE(r.collision.has_value());

    // The broken edit is reported and changes nothing.
    EXPECT_EQ(swapped_broken, 0u);
    EXPECT_EQ(generations_after_broken, (std::vector<std::uint64_t>{1, 1, 1, 1, 1}));
    ASSERT_FALSE(messages.empty());
    EXPECT_NE(messages[0].find("does not load; keeping the engine in use"), std::string::npos) << joined(messages);
    EXPECT_NE(messages[0].find("depth.fcl:"), std::string::npos) << messages[0];
    // The good edit is flown from the next control period on; the file asking for an unknown
    // signal loads but is refused, and the good edit keeps flying.
    EXPECT_EQ(swapped_good, 1u);
    EXPECT_EQ(swapped_foreign, 1u);
    EXPECT_EQ(c->generations(), (std::vector<std::uint64_t>{2, 1, 1, 1, 1}));
    const std::string all = joined(messages);
    EXPECT_NE(all.find("t = 200.0 s: reloaded, flying generation 2"), std::string::npos) << all;
    EXPECT_NE(all.find("input 'foo' is not a signal"), std::string::npos) << all;
    EXPECT_NE(all.find("t = 300.0 s: keeping the engine in use (generation 2)"), std::string::npos) << all;

    double depth_at_200 = 0.0;
    for (const LogRow& row : r.log) {
        if (row.t_s < 199.95) {
            EXPECT_LT(row.theta_d_depth_rad, 0.0) << row.t_s; // still diving to 250 m
        } else {
            EXPECT_NEAR(row.theta_d_depth_rad, 10.0 * deg, 1e-9) << row.t_s;
        }
        if (std::abs(row.t_s - 200.0) < 1e-6) depth_at_200 = row.depth_m;
    }
    EXPECT_LT(r.final_state.eta_n(2), depth_at_200 - 10.0); // it climbs on the edited rules
}

} // namespace
} // namespace auv
