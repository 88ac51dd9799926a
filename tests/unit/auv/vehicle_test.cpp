// SPDX-License-Identifier: MIT
// The vehicle model against research/auv-reference.md (analytic checks, linearisation, pulses).
#include "test_support.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>
#include <unistd.h>
#include <string>

namespace auv {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

State level_flight(double u) {
    State x;
    x.nu_b(0) = u;
    return x;
}

TEST(Vehicle, MassMatrixMatchesPresteroEq69) {
    const VehicleParams p = test::load_remus();
    EXPECT_NEAR(p.mass_kg, 30.479, 30.479e-3);
    const Matrix6d M = p.mass_matrix();
    const double diag[6] = {31.409, 65.979, 65.979, 0.2474, 8.33, 8.33};
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(M(i, i), diag[i], 1e-3 * diag[i]) << "M(" << i << "," << i << ")";
    EXPECT_NEAR(M(0, 4), 0.5974, 1e-3);
    EXPECT_NEAR(M(4, 0), 0.5974, 1e-3);
    EXPECT_NEAR(M(1, 3), -0.5974, 1e-3);
    EXPECT_NEAR(M(1, 5), -1.93, 1e-6);
    EXPECT_NEAR(M(5, 1), -1.93, 1e-6);
    EXPECT_NEAR(M(2, 4), 1.93, 1e-6);
    EXPECT_NEAR(M(4, 2), 1.93, 1e-6);
    EXPECT_TRUE((M - M.transpose()).cwiseAbs().maxCoeff() < 1e-12);
}

TEST(Vehicle, NeutralBuoyancyAndNoPropellerTorqueByDefault) {
    const VehicleParams p = test::load_remus();
    EXPECT_EQ(p.buoyancy_N, p.weight_N);
    EXPECT_EQ(p.K_prop_Nm, 0.0);
    EXPECT_NEAR(p.fins.max_angle_rad, 13.6 * deg, 1e-4);
}

TEST(Vehicle, LevelFlightAtTrimSpeedIsAnExactEquilibrium) {
    const VehicleParams p = test::load_remus();
    EXPECT_NEAR(p.trim_speed_mps(), 1.5436, 1.5436e-3 * 0.1);
    const StateDerivative d = derivatives(p, level_flight(p.trim_speed_mps()), Input{});
    EXPECT_LT(d.nu_dot_b.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(d.eta_dot_n(0), p.trim_speed_mps(), 1e-12);
}

TEST(Vehicle, ConstantThrustSettlesAtTrimSpeed) {
    const VehicleParams p = test::load_remus();
    // The surge-pitch coupling (m z_g) excites the unstable pitch/heave mode, so pitch is held level
    // by the reference PD loop while the speed settles.
    State x = level_flight(1.0);
    for (int k = 0; k < 12000; ++k) {
        Input in;
        in.delta_s_rad = std::clamp(2.0 * x.eta_n(4) + 1.5 * x.nu_b(4), -0.2374, 0.2374);
        x = rk4_step(p, x, in, 0.01);
    }
    EXPECT_NEAR(x.nu_b(0), 1.5436, 1.5436e-3);
    EXPECT_NEAR(x.eta_n(4), 0.0, 1e-4);
}

std::vector<double> zero_crossings(const VehicleParams& p, double theta0, double t_end, std::vector<double>* samples) {
    State x;
    x.eta_n(4) = theta0;
    std::vector<double> crossings;
    const double dt = 0.01;
    double prev = theta0;
    for (int k = 1; k * dt <= t_end + 1e-9; ++k) {
        x = rk4_step(p, x, Input{}, dt);
        const double th = x.eta_n(4);
        if ((prev > 0.0) != (th > 0.0)) crossings.push_back((k - 1) * dt + dt * prev / (prev - th));
        if (samples != nullptr && k % 100 == 0) samples->push_back(th);
        prev = th;
    }
    return crossings;
}

TEST(Vehicle, ZeroSpeedPitchPendulum) {
    VehicleParams p = test::load_remus();
    p.X_prop_N = 0.0;
    const double omega = std::sqrt(p.r_g_b.z() * p.weight_N / (p.inertia_b(1, 1) - p.M_qdot));
    EXPECT_NEAR(omega, 0.8388, 0.8388e-3);

    const std::vector<double> c = zero_crossings(p, 1.0 * deg, 14.0, nullptr);
    ASSERT_GE(c.size(), 4u);
    const double expected[4] = {2.02, 5.76, 9.49, 13.23};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(c[i], expected[i], 0.02) << "crossing " << i;
    const double period = (c[3] - c[1]);
    EXPECT_NEAR(period, 7.47, 0.01 * 7.47);

    std::vector<double> samples;
    const std::vector<double> c10 = zero_crossings(p, 10.0 * deg, 4.0, &samples);
    ASSERT_GE(samples.size(), 3u);
    EXPECT_NEAR(samples[0] / deg, 7.55, 0.05);
    EXPECT_NEAR(samples[1] / deg, 4.15, 0.05);
    EXPECT_NEAR(samples[2] / deg, 1.50, 0.05);
    ASSERT_FALSE(c10.empty());
    EXPECT_NEAR(c10[0], 3.80, 0.02);
}

/// Finite-difference Jacobian of the chosen state components at level trim.
Eigen::MatrixXd jacobian(const VehicleParams& p, const std::vector<std::pair<bool, int>>& states) {
    const State x0 = level_flight(p.trim_speed_mps());
    const auto get_dot = [](const StateDerivative& d, std::pair<bool, int> id) {
        return id.first ? d.eta_dot_n(id.second) : d.nu_dot_b(id.second);
    };
    const int n = static_cast<int>(states.size());
    Eigen::MatrixXd A(n, n);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
        State xp = x0, xm = x0;
        (states[j].first ? xp.eta_n : xp.nu_b)(states[j].second) += h;
        (states[j].first ? xm.eta_n : xm.nu_b)(states[j].second) -= h;
        const StateDerivative dp = derivatives(p, xp, Input{});
        const StateDerivative dm = derivatives(p, xm, Input{});
        for (int i = 0; i < n; ++i) A(i, j) = (get_dot(dp, states[i]) - get_dot(dm, states[i])) / (2 * h);
    }
    return A;
}

void expect_eigenvalues(const Eigen::MatrixXd& A, std::vector<std::complex<double>> expected) {
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(A);
    std::vector<std::complex<double>> got;
    for (int i = 0; i < A.rows(); ++i) got.push_back(solver.eigenvalues()(i));
    for (const std::complex<double>& e : expected) {
        const auto best = std::min_element(got.begin(), got.end(), [&](auto a, auto b) { return std::abs(a - e) < std::abs(b - e); });
        ASSERT_NE(best, got.end());
        EXPECT_NEAR(best->real(), e.real(), std::max(0.02 * std::abs(e.real()), 1e-3)) << "eigenvalue " << e;
        EXPECT_NEAR(best->imag(), e.imag(), std::max(0.02 * std::abs(e.imag()), 1e-3)) << "eigenvalue " << e;
        got.erase(best);
    }
}

TEST(Vehicle, LongitudinalModeIsUnstable) {
    const VehicleParams p = test::load_remus();
    // (u, w, q, theta)
    const Eigen::MatrixXd A = jacobian(p, {{false, 0}, {false, 2}, {false, 4}, {true, 4}});
    EXPECT_NEAR(A(1, 1), -0.805, 0.01);
    EXPECT_NEAR(A(2, 1), 4.640, 0.05);
    EXPECT_NEAR(A(2, 2), -0.512, 0.01);
    EXPECT_NEAR(A(2, 3), -0.709, 0.01);
    expect_eigenvalues(A, {{-2.188, 0.0}, {-0.159, 0.0}, {0.436, 0.164}, {0.436, -0.164}});
}

TEST(Vehicle, LateralModeIsUnstable) {
    const VehicleParams p = test::load_remus();
    // (v, p, r, phi)
    const Eigen::MatrixXd A = jacobian(p, {{false, 1}, {false, 3}, {false, 5}, {true, 3}});
    expect_eigenvalues(A, {{-2.336, 0.0}, {1.023, 0.0}, {-0.008, 4.929}, {-0.008, -4.929}});
}

struct Sample {
    double t, u, w, q, theta, z, delta_s;
};

std::map<std::string, std::vector<Sample>> read_reference() {
    std::map<std::string, std::vector<Sample>> cases;
    std::ifstream in(std::string(FUZZY_SHARED_DIR) + "/auv/reference_timeseries.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string name, cell;
        std::getline(ss, name, ',');
        Sample s{};
        double* fields[7] = {&s.t, &s.u, &s.w, &s.q, &s.theta, &s.z, &s.delta_s};
        for (double* f : fields) {
            std::getline(ss, cell, ',');
            *f = std::stod(cell);
        }
        cases[name].push_back(s);
    }
    return cases;
}

void check_pulse(const std::vector<Sample>& ref, double delta) {
    ASSERT_FALSE(ref.empty());
    const VehicleParams p = test::load_remus();
    State x = level_flight(p.trim_speed_mps());
    const double dt = 0.01;
    std::size_t next = 0;
    for (int k = 0; k <= 600 && next < ref.size(); ++k) {
        const double t = k * dt;
        while (next < ref.size() && std::abs(ref[next].t - t) < 1e-6) {
            const Sample& s = ref[next];
            EXPECT_NEAR(x.eta_n(4), s.theta, std::max(0.01 * std::abs(s.theta), 0.05 * deg)) << "theta at t=" << t;
            EXPECT_NEAR(x.eta_n(2), s.z, std::max(0.01 * std::abs(s.z), 0.005)) << "z at t=" << t;
            EXPECT_NEAR(x.nu_b(0), s.u, 1e-3 * s.u) << "u at t=" << t;
            ++next;
        }
        Input in;
        in.delta_s_rad = (t >= 2.0 - 1e-9 && t < 4.0 - 1e-9) ? delta : 0.0;
        x = rk4_step(p, x, in, dt);
    }
    EXPECT_EQ(next, ref.size());
}

class Reference : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::ifstream(std::string(FUZZY_SHARED_DIR) + "/auv/reference_timeseries.csv"))
            GTEST_SKIP() << "shared/auv/reference_timeseries.csv not found under " << FUZZY_SHARED_DIR;
        cases_ = read_reference();
    }
    std::map<std::string, std::vector<Sample>> cases_;
};

TEST_F(Reference, SternPlanePulseMinus4Deg) {
    check_pulse(cases_["P1_prestero_pulse_m4deg"], -4.0 * deg);
}

TEST_F(Reference, SternPlanePulsePlus8Deg) {
    check_pulse(cases_["P2_prestero_pulse_p8deg"], 8.0 * deg);
}

TEST_F(Reference, ClosedLoopDescent50To250) {
    const std::vector<Sample>& ref = cases_["P3_prestero_closedloop_50to250"];
    ASSERT_FALSE(ref.empty());
    const VehicleParams p = test::load_remus();
    State x = level_flight(p.trim_speed_mps());
    x.eta_n(2) = 50.0;
    const double dt = 0.02;
    std::size_t next = 0;
    double t_245 = -1.0;
    for (int k = 0; k <= 20000 && next < ref.size(); ++k) {
        const double t = k * dt;
        if (t_245 < 0.0 && x.eta_n(2) >= 245.0) t_245 = t;
        while (next < ref.size() && ref[next].t <= t + 1e-6) {
            if (std::abs(ref[next].t - t) < 1e-6) {
                EXPECT_NEAR(x.eta_n(2), ref[next].z, 0.5) << "z at t=" << t;
            }
            ++next;
        }
        const double theta_d = std::clamp(-0.05 * (250.0 - x.eta_n(2)), -0.5236, 0.5236);
        Input in;
        in.delta_s_rad = std::clamp(2.0 * (x.eta_n(4) - theta_d) + 1.5 * x.nu_b(4), -0.2374, 0.2374);
        if (std::abs(t - 100.0) < 1e-6) {
            EXPECT_NEAR(x.eta_n(4) / deg, -27.57, 0.1);
        }
        x = rk4_step(p, x, in, dt);
    }
    EXPECT_NEAR(t_245, 292.3, 2.0);
}

TEST(Vehicle, RudderStepTurnsToPort) {
    const VehicleParams p = test::load_remus();
    State x = level_flight(p.trim_speed_mps());
    const double dt = 0.01;
    for (int k = 0; k < 1500; ++k) {
        Input in;
        in.delta_r_rad = k * dt >= 10.0 - 1e-9 ? 4.0 * deg : 0.0;
        x = rk4_step(p, x, in, dt);
    }
    EXPECT_NEAR(x.nu_b(5) / deg, -9.66, 0.0966);
}

TEST(Vehicle, CurrentEntersThroughRelativeVelocity) {
    const VehicleParams p = test::load_remus();
    // Moving with the water: no relative velocity, so no hydrodynamic force at all.
    State x = level_flight(0.5);
    Input in;
    in.current_n = Vector3d(0.5, 0.0, 0.0);
    const ForceBreakdown f = forces(p, x, in);
    EXPECT_LT(f.viscous_b.cwiseAbs().maxCoeff(), 1e-12);
    // A downward current carries the vehicle down.
    in.current_n = Vector3d(0.0, 0.0, 0.2);
    State y = level_flight(p.trim_speed_mps());
    for (int k = 0; k < 500; ++k) y = rk4_step(p, y, in, 0.01);
    EXPECT_GT(y.eta_n(2), 0.1);
}

TEST(Vehicle, HullOutline) {
    const VehicleParams p = test::load_remus();
    EXPECT_NEAR(p.hull.length_m(), 1.3327, 1e-3);
    EXPECT_NEAR(p.hull.radius_m(0.5), 0.0955, 1e-4);
    EXPECT_GT(p.hull.radius_m(0.0), 0.0);
    EXPECT_LT(p.hull.radius_m(p.hull.length_m()), 0.03);
    const std::vector<HullPoint> pts = p.hull_points();
    double x_max = -1, x_min = 1;
    for (const HullPoint& h : pts) {
        x_max = std::max(x_max, h.r_b.x());
        x_min = std::min(x_min, h.r_b.x());
    }
    EXPECT_NEAR(x_max, 0.611, 1e-6);
    EXPECT_NEAR(x_min, -0.7217, 1e-3);
}

TEST(Vehicle, MissingKeyIsReportedNotThrown) {
    std::string error;
    const std::filesystem::path bad = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_auv_bad_vehicle.json");
    std::ofstream(bad) << R"({"environment": {"rho_kg_m3": 1030}})";
    EXPECT_FALSE(load_vehicle_params(bad, error).has_value());
    EXPECT_NE(error.find("environment.g_m_s2"), std::string::npos) << error;
    EXPECT_FALSE(load_vehicle_params("/nonexistent/file.json", error).has_value());
    EXPECT_NE(error.find("cannot open"), std::string::npos);
}

} // namespace
} // namespace auv
