// SPDX-License-Identifier: MIT
// Bottom profiles, sensors, actuator, collision detection, scenario files and the PID baseline.
#include "test_support.hpp"

#include <auv/actuator.hpp>
#include <auv/bottom.hpp>
#include <auv/fuzzy_controller.hpp>
#include <auv/metrics.hpp>
#include <auv/pid_controller.hpp>
#include <auv/scenario.hpp>
#include <auv/sensors.hpp>
#include <auv/simulator.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <unistd.h>
#include <string>

namespace auv {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

TEST(Bottom, PolynomialPointsFlat) {
    const Bottom poly = Bottom::polynomial({100.0, 0.5, -0.001});
    EXPECT_DOUBLE_EQ(poly.depth_m(0.0), 100.0);
    EXPECT_DOUBLE_EQ(poly.depth_m(100.0), 100.0 + 50.0 - 10.0);
    const Bottom pts = Bottom::points({{100.0, 200.0}, {0.0, 300.0}});
    EXPECT_DOUBLE_EQ(pts.depth_m(-50.0), 300.0); // constant beyond the ends
    EXPECT_DOUBLE_EQ(pts.depth_m(50.0), 250.0);
    EXPECT_DOUBLE_EQ(pts.depth_m(500.0), 200.0);
    EXPECT_DOUBLE_EQ(Bottom::flat(230.0).depth_m(1e6), 230.0);
}

TEST(Bottom, VerticalCliffIsShallowAtTheWallAndSeenBetweenSamples) {
    const Bottom cliff = Bottom::points({{0.0, 300.0}, {800.0, 300.0}, {800.0, 150.0}, {2000.0, 150.0}});
    EXPECT_DOUBLE_EQ(cliff.depth_m(799.9), 300.0);
    EXPECT_DOUBLE_EQ(cliff.depth_m(800.0), 150.0);
    EXPECT_DOUBLE_EQ(cliff.depth_m(800.1), 150.0);
    // A thin spike between two samples is still found.
    const Bottom spike = Bottom::points({{0.0, 300.0}, {500.0, 300.0}, {500.001, 100.0}, {500.002, 300.0}});
    EXPECT_DOUBLE_EQ(spike.depth_m(499.99), 300.0);
    EXPECT_DOUBLE_EQ(spike.depth_m(500.01), 300.0);
    EXPECT_DOUBLE_EQ(spike.min_depth_m(499.99, 500.01), 100.0);
}

TEST(Bottom, CsvFile) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_auv_bottom_test.csv");
    std::ofstream(file) << "# comment\ndistance_m,depth_m\n0,300\n100, 200\n";
    std::string error;
    const std::optional<Bottom> b = load_bottom_csv(file, error);
    ASSERT_TRUE(b.has_value()) << error;
    EXPECT_DOUBLE_EQ(b->depth_m(50.0), 250.0);
    std::ofstream(file) << "distance_m,depth_m\n0,300\nabc\n";
    EXPECT_FALSE(load_bottom_csv(file, error).has_value());
    EXPECT_NE(error.find(":3:"), std::string::npos) << error;
}

State at(double x, double z, double theta) {
    State s;
    s.eta_n(0) = x;
    s.eta_n(2) = z;
    s.eta_n(4) = theta;
    s.nu_b(0) = 1.5;
    return s;
}

TEST(Sensors, AltimeterMeasuresSlantRangeAlongBodyZ) {
    SensorOptions o;
    o.depth_noise_m = 0.0;
    o.altimeter_noise_m = 0.0;
    Sensors sensors(o);
    const Bottom flat = Bottom::flat(100.0);
    const SensorReadings level = sensors.sample(at(0, 70, 0), flat);
    EXPECT_NEAR(level.range_m, 30.0, 1e-5);
    const SensorReadings pitched = sensors.sample(at(0, 70, 20 * deg), flat);
    EXPECT_NEAR(pitched.range_m, 30.0 / std::cos(20 * deg), 1e-5);
    EXPECT_NEAR(pitched.altitude_m, 30.0, 1e-5);
    EXPECT_NEAR(pitched.true_altitude_m, 30.0, 1e-12);
    // Nose up, the beam looks forward and down: on a rising slope it sees the nearer bottom.
    const Bottom slope = Bottom::points({{0.0, 100.0}, {100.0, 50.0}});
    const SensorReadings up = sensors.sample(at(0, 70, 20 * deg), slope);
    EXPECT_LT(up.range_m, 30.0 / std::cos(20 * deg));
    // No return beyond the maximum range, nor closer than the minimum.
    EXPECT_TRUE(std::isnan(sensors.sample(at(0, 10, 0), flat).range_m));
    EXPECT_TRUE(std::isnan(sensors.sample(at(0, 99.8, 0), flat).range_m));
}

TEST(Sensors, SeededNoiseIsReproducibleAndDropoutsHaveTheirRate) {
    SensorOptions o;
    o.altimeter_dropout_rate = 0.3;
    o.seed = 42;
    Sensors a(o), b(o);
    o.seed = 43;
    Sensors c(o);
    const Bottom flat = Bottom::flat(100.0);
    int dropped = 0, differ = 0;
    double sum = 0.0, sum_sq = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const SensorReadings ra = a.sample(at(0, 80, 0), flat);
        const SensorReadings rb = b.sample(at(0, 80, 0), flat);
        const SensorReadings rc = c.sample(at(0, 80, 0), flat);
        EXPECT_EQ(ra.depth_m, rb.depth_m);
        differ += ra.depth_m != rc.depth_m ? 1 : 0;
        dropped += std::isnan(ra.range_m) ? 1 : 0;
        sum += ra.depth_m - 80.0;
        sum_sq += (ra.depth_m - 80.0) * (ra.depth_m - 80.0);
    }
    EXPECT_GT(differ, n - 10);
    EXPECT_NEAR(static_cast<double>(dropped) / n, 0.3, 0.02);
    EXPECT_NEAR(std::sqrt(sum_sq / n - (sum / n) * (sum / n)), 0.05, 0.003);
}

TEST(Actuator, LagRateLimitAndSaturation) {
    FinActuatorParams p; // 0.1 s lag, 30 deg/s, 13.6 deg
    FinActuator fin(p);
    double previous = 0.0;
    for (int k = 0; k < 100; ++k) {
        const double a = fin.step(0.5, 0.01); // beyond the limit
        EXPECT_LE(a - previous, p.rate_limit_rad_s * 0.01 + 1e-12);
        previous = a;
    }
    EXPECT_LE(fin.angle_rad(), p.max_angle_rad);
    EXPECT_NEAR(fin.angle_rad(), p.max_angle_rad, 1e-3);
    // Small steps are not rate limited: first-order response, 63 % after one time constant.
    FinActuator small(p);
    for (int k = 0; k < 10; ++k) small.step(1.0 * deg, 0.01);
    EXPECT_NEAR(small.angle_rad(), (1.0 - std::exp(-1.0)) * deg, 1e-9);
}

/// Holds the commanded depth and ignores the altimeter.
class BlindDepthHold final : public DepthPitchController {
public:
    std::string_view name() const noexcept override { return "blind"; }
    ControllerOutput update(const ControllerInput& in) override {
        ControllerOutput out;
        out.theta_d_depth_rad = std::clamp(-0.05 * (in.commanded_depth_m - in.depth_m), -0.5, 0.5);
        out.theta_d_rad = out.theta_d_depth_rad;
        out.delta_s_rad = 2.0 * (in.theta_rad - out.theta_d_rad) + 1.5 * in.q_radps;
        out.delta_r_rad = in.psi_rad + in.r_radps;
        return out;
    }
};

SimulationOptions mission(double depth0, double commanded, double duration) {
    SimulationOptions o;
    o.duration_s = duration;
    o.commanded_depth_m = commanded;
    o.initial.eta_n(2) = depth0;
    o.initial.nu_b(0) = 1.5436;
    return o;
}

TEST(Simulator, VerticalCliffIsACollisionNotMissed) {
    const Simulator sim(test::load_remus(), Bottom::points({{0.0, 300.0}, {100.0, 300.0}, {100.0, 150.0}, {500.0, 150.0}}),
                        mission(200.0, 200.0, 200.0));
    BlindDepthHold c;
    const SimulationResult r = sim.run(c);
    ASSERT_TRUE(r.collision.has_value());
    EXPECT_EQ(r.collision->hull_point, "nose");
    EXPECT_NEAR(r.collision->x_m, 100.0, 0.05);
    EXPECT_LT(r.final_state.eta_n(0), 100.8); // stopped at the wall, not through it
    EXPECT_NEAR(r.collision->t_s, r.sim_time_s, 1e-9);
}

TEST(Simulator, ThinSpikeBetweenStepsIsACollision) {
    const Simulator sim(test::load_remus(),
                        Bottom::points({{0.0, 300.0}, {50.0, 300.0}, {50.001, 100.0}, {50.002, 300.0}}),
                        mission(200.0, 200.0, 100.0));
    BlindDepthHold c;
    const SimulationResult r = sim.run(c);
    ASSERT_TRUE(r.collision.has_value());
    EXPECT_NEAR(r.collision->x_m, 50.0, 0.05);
}

TEST(Simulator, HullClearanceAccountsForPitch) {
    const Simulator sim(test::load_remus(), Bottom::flat(100.0), mission(99.0, 99.0, 1.0));
    const char* point = nullptr;
    const double level = sim.hull_clearance_m(at(0, 99.0, 0.0), &point);
    EXPECT_NEAR(level, 1.0 - 0.131, 1e-9); // the lower rudder tip
    EXPECT_STREQ(point, "lower fin");
    const double nose_down = sim.hull_clearance_m(at(0, 99.0, -30 * deg), &point);
    EXPECT_STRNE(point, "lower fin"); // the forward belly is now lowest
    EXPECT_LT(nose_down, 1.0 - 0.611 * std::sin(30 * deg));
}

TEST(Simulator, PidHoldsDepthInClearWater) {
    const Simulator sim(test::load_remus(), Bottom::flat(400.0), mission(50.0, 250.0, 700.0));
    PidController pid;
    const SimulationResult r = sim.run(pid);
    EXPECT_FALSE(r.collision.has_value());
    const Metrics m = compute_metrics(r, sim.options(), sim.params());
    ASSERT_TRUE(m.time_to_depth_s.has_value());
    EXPECT_LT(*m.time_to_depth_s, 320.0); // 200 m at <= 30 deg needs >= 260 s
    EXPECT_LT(m.depth_rmse_clear_m, 0.5);
    EXPECT_LT(m.max_abs_pitch_deg, 31.0);
    EXPECT_NEAR(r.final_state.eta_n(5), 0.0, 1 * deg); // the heading hold keeps it in the plane
    EXPECT_GT(m.real_time_factor, 0.0);
}

TEST(Simulator, PidFollowsAShallowFlatBottom) {
    SimulationOptions o = mission(50.0, 250.0, 600.0);
    const Simulator sim(test::load_remus(), Bottom::flat(230.0), o);
    PidController pid;
    const SimulationResult r = sim.run(pid);
    EXPECT_FALSE(r.collision.has_value());
    const Metrics m = compute_metrics(r, o, sim.params());
    EXPECT_GE(m.min_altitude_m, 3.0);
    EXPECT_NEAR(r.log.back().altitude_true_m, pid.options().target_altitude_m, 1.0);
}

TEST(Simulator, RunsAreReproducible) {
    SimulationOptions o = mission(50.0, 250.0, 100.0);
    o.sensors.altimeter_dropout_rate = 0.2;
    const Simulator sim(test::load_remus(), Bottom::flat(120.0), o);
    PidController a, b;
    const SimulationResult ra = sim.run(a);
    const SimulationResult rb = sim.run(b);
    ASSERT_EQ(ra.log.size(), rb.log.size());
    EXPECT_EQ(ra.final_state.eta_n, rb.final_state.eta_n);
}

TEST(Scenario, UnknownKeyIsAnErrorNamingTheKey) {
    std::vector<std::string> errors;
    const auto s = parse_scenario(R"({"bottom": {"kind": "flat", "depth_m": 300}, "sensors": {"depth_noize_m": 0.1}})",
                                  "bad.json", errors);
    EXPECT_FALSE(s.has_value());
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("unknown key 'sensors.depth_noize_m'"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("did you mean 'depth_noise_m'"), std::string::npos) << errors[0];
}

TEST(Scenario, BottomIsRequiredAndTypesAreChecked) {
    std::vector<std::string> errors;
    EXPECT_FALSE(parse_scenario(R"({"duration_s": "long"})", "x.json", errors).has_value());
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("'duration_s' must be a number"), std::string::npos) << errors[0];
    EXPECT_NE(errors[1].find("'bottom' is required"), std::string::npos) << errors[1];
    errors.clear();
    EXPECT_FALSE(parse_scenario(R"({"bottom": {"kind": "spline"}})", "x.json", errors).has_value());
    EXPECT_NE(errors.at(0).find("unknown bottom kind 'spline'"), std::string::npos);
    errors.clear();
    EXPECT_FALSE(parse_scenario("{not json", "x.json", errors).has_value());
    EXPECT_FALSE(errors.empty());
}

TEST(Scenario, DefaultsAndRelativePaths) {
    std::vector<std::string> errors;
    const auto s = parse_scenario(R"({"bottom": {"kind": "polynomial", "coefficients": [300, 0.01]},
                                       "rules": {"pitch": "mine/pitch.fcl"}})",
                                  "/some/dir/s.json", errors);
    ASSERT_TRUE(s.has_value()) << (errors.empty() ? "" : errors[0]);
    EXPECT_EQ(s->simulation.duration_s, 1500.0);
    EXPECT_EQ(s->simulation.dt_s, 0.01);
    EXPECT_EQ(s->simulation.control_period_s, 0.1);
    EXPECT_EQ(s->simulation.commanded_depth_m, 250.0);
    EXPECT_EQ(s->simulation.initial.eta_n(2), 50.0);
    EXPECT_EQ(s->simulation.initial.nu_b(0), 1.5436);
    EXPECT_EQ(s->simulation.sensors.depth_noise_m, 0.05);
    EXPECT_EQ(s->simulation.sensors.altimeter_max_range_m, 50.0);
    EXPECT_EQ(s->rules.pitch, std::filesystem::path("/some/dir/mine/pitch.fcl"));
    EXPECT_TRUE(s->rules.depth.empty());
    EXPECT_DOUBLE_EQ(s->bottom.depth_m(100.0), 301.0);
}

TEST(Scenario, ExampleScenariosLoad) {
    const std::filesystem::path dir = std::filesystem::path(FUZZY_SOURCE_DIR) / "examples" / "auv";
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        std::vector<std::string> errors;
        EXPECT_TRUE(load_scenario(entry.path(), errors).has_value()) << entry.path() << ": " << (errors.empty() ? "" : errors[0]);
        ++count;
    }
    EXPECT_GE(count, 7);
}

} // namespace
} // namespace auv

namespace auv {
namespace {

RulePaths project_rules() {
    const std::filesystem::path dir = std::filesystem::path(FUZZY_SOURCE_DIR) / "rules" / "auv";
    return {dir / "depth.fcl", dir / "avoidance.fcl", dir / "arbiter.fcl", dir / "pitch.fcl", dir / "heading.fcl"};
}

TEST(FuzzyController, MissingRuleFileIsReported) {
    if (!fuzzy_controller_available()) {
        std::vector<std::string> errors;
        EXPECT_EQ(FuzzyController::load(project_rules(), {}, errors), nullptr);
        EXPECT_FALSE(errors.empty());
        GTEST_SKIP() << "libfuzzy cannot load rule files in this build";
    }
    RulePaths rules = project_rules();
    rules.pitch = "/nonexistent/pitch.fcl";
    std::vector<std::string> errors;
    EXPECT_EQ(FuzzyController::load(rules, {}, errors), nullptr);
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors[0].find("pitch.fcl"), std::string::npos) << errors[0];
}

TEST(FuzzyController, FliesTheDescentAndHoldsDepth) {
    if (!fuzzy_controller_available()) GTEST_SKIP() << "libfuzzy cannot load rule files in this build";
    if (!std::filesystem::exists(project_rules().depth)) GTEST_SKIP() << "rules/auv/ not in this tree";
    std::vector<std::string> errors;
    std::unique_ptr<FuzzyController> c = FuzzyController::load(project_rules(), {}, errors);
    ASSERT_NE(c, nullptr) << (errors.empty() ? "" : errors[0]);
    const Simulator sim(test::load_remus(), Bottom::flat(400.0), mission(50.0, 250.0, 600.0));
    const SimulationResult r = sim.run(*c);
    EXPECT_FALSE(r.collision.has_value());
    EXPECT_NEAR(r.final_state.eta_n(2), 250.0, 2.0);
    EXPECT_NEAR(r.final_state.eta_n(5), 0.0, 2 * deg);
}

} // namespace
} // namespace auv
