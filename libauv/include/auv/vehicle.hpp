// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

/// The 6-DOF REMUS-100 vehicle of Prestero (2001) in Fossen's matrix form.
///
/// Frames: NED earth frame (z down, so z is depth) and the body frame (x forward, y starboard,
/// z down) with its origin at the centre of buoyancy. Angles in radians, SI units throughout.
namespace auv {

using Vector3d = Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix3d = Eigen::Matrix3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Myring hull outline (Prestero Table 2.1); x measured from the nose tip, metres.
struct HullProfile {
    double a_nose_m = 0.191;
    double a_offset_m = 0.0165;
    double b_midbody_m = 0.654;
    double c_tail_m = 0.541;
    double c_offset_m = 0.0368;
    double n_exponent = 2.0;
    double tail_included_angle_rad = 0.436;
    double max_diameter_m = 0.191;
    /// Body x of the nose tip (the CB is this far behind the nose).
    double x_nose_b_m = 0.611;
    /// Lower rudder fin tip below the centreline, at the fin post.
    double fin_tip_depth_b_m = 0.131;
    double x_fin_post_b_m = -0.638;

    [[nodiscard]] double length_m() const noexcept {
        return a_nose_m - a_offset_m + b_midbody_m + c_tail_m - c_offset_m;
    }
    /// Hull radius at distance xi_m behind the nose tip; 0 outside the hull.
    [[nodiscard]] double radius_m(double xi_m) const noexcept;
};

/// A point of the hull in body coordinates, with a name for collision reports.
struct HullPoint {
    Vector3d r_b;
    const char* name;
};

/// Stern-plane and rudder actuator: first-order lag, rate limit, angle limit.
struct FinActuatorParams {
    double max_angle_rad = 0.2374;
    double time_constant_s = 0.1;
    double rate_limit_rad_s = 0.5236;
};

/// Every coefficient of the model, SI units. Produced by load_vehicle_params(); if you edit a
/// mass property afterwards call update_mass_matrices().
struct VehicleParams {
    double rho_kg_m3 = 1030.0;
    double g_m_s2 = 9.81;
    double weight_N = 299.0;
    double buoyancy_N = 299.0;
    double mass_kg = 30.4791;
    Vector3d r_g_b = Vector3d(0.0, 0.0, 0.0196);
    Vector3d r_b_b = Vector3d::Zero();
    Matrix3d inertia_b = Matrix3d::Zero();

    // Added-mass derivatives (Table C.5), sign as published.
    double X_udot = 0, Y_vdot = 0, Y_rdot = 0, Z_wdot = 0, Z_qdot = 0, K_pdot = 0;
    double M_wdot = 0, M_qdot = 0, N_vdot = 0, N_rdot = 0;

    // Quadratic drag (Tables C.1-C.3): X = X_uu u|u| and so on.
    double X_uu = 0, Y_vv = 0, Y_rr = 0, Z_ww = 0, Z_qq = 0, K_pp = 0;
    double M_ww = 0, M_qq = 0, N_vv = 0, N_rr = 0;

    // Body lift + fin lift from motion (Tables C.4, C.10), without the added-mass part (in C_A).
    double Y_uv = 0, Y_ur = 0, Z_uw = 0, Z_uq = 0, M_uw = 0, M_uq = 0, N_uv = 0, N_ur = 0;

    // Control fins (Table C.10): Z = Z_uuds u^2 delta_s, per radian.
    double Z_uuds = 0, M_uuds = 0, Y_uudr = 0, N_uudr = 0;
    /// Scales all four fin coefficients (fin effectiveness is uncertain by ~2x).
    double fin_effectiveness = 1.0;

    // Constant-thrust propeller (Sec. 4.6).
    double X_prop_N = 3.86;
    double K_prop_Nm = 0.0;

    FinActuatorParams fins;
    HullProfile hull;

    /// Derived: rigid-body and added-mass matrices and the inverse of their sum.
    Matrix6d M_RB = Matrix6d::Zero();
    Matrix6d M_A = Matrix6d::Zero();
    Matrix6d M_inv = Matrix6d::Identity();

    /// Recomputes M_RB, M_A and M_inv from the scalar fields.
    void update_mass_matrices();
    [[nodiscard]] Matrix6d mass_matrix() const { return M_RB + M_A; }
    /// Steady forward speed of the constant-thrust propeller: sqrt(-X_prop / X_uu).
    [[nodiscard]] double trim_speed_mps() const;
    /// Hull outline samples (nose, belly, back, tail, lower fin tip) in body x-z.
    [[nodiscard]] std::vector<HullPoint> hull_points(int stations = 24) const;
};

/// Reads the vehicle data file (libauv/data/remus100.json layout). Sets buoyancy to the weight
/// (neutral) and the propeller torque to zero, the defaults of our simulations; returns nullopt
/// and fills error (naming the file and the missing key) when the file is unreadable or incomplete.
[[nodiscard]] std::optional<VehicleParams> load_vehicle_params(const std::filesystem::path& file,
                                                               std::string& error);

/// Where the project's vehicle file is: $AUV_VEHICLE_FILE, then data/remus100.json next to or
/// above the executable (share/fuzzyc/auv/ when installed), then the source tree.
[[nodiscard]] std::filesystem::path default_vehicle_file(const std::filesystem::path& executable = {});

/// The 12 states: eta_n = [x y z phi theta psi] (NED, ZYX Euler) and nu_b = [u v w p q r].
struct State {
    Vector6d eta_n = Vector6d::Zero();
    Vector6d nu_b = Vector6d::Zero();
};

struct StateDerivative {
    Vector6d eta_dot_n = Vector6d::Zero();
    Vector6d nu_dot_b = Vector6d::Zero();
};

/// What acts on the vehicle besides its own state: the actual fin angles (after the actuator)
/// and the water current in NED (m/s; constant and irrotational).
struct Input {
    double delta_s_rad = 0.0;
    double delta_r_rad = 0.0;
    Vector3d current_n = Vector3d::Zero();
};

/// R_zyx(phi, theta, psi): body to NED rotation.
[[nodiscard]] Matrix3d rotation_n_b(double phi, double theta, double psi);

/// Generalised forces of the model at the given state, body frame (all except M nu_dot).
struct ForceBreakdown {
    Vector6d coriolis_b;  ///< C_RB(nu) nu + C_A(nu_r) nu_r
    Vector6d viscous_b;   ///< f_visc(nu_r) = -D(nu_r) nu_r: drag and lift
    Vector6d restoring_b; ///< g(eta)
    Vector6d fins_b;      ///< tau_fin
    Vector6d prop_b;      ///< tau_prop
};
[[nodiscard]] ForceBreakdown forces(const VehicleParams& params, const State& x, const Input& u);

/// Fossen's 6-DOF model, pure:
///   (M_RB + M_A) nu_dot = tau_fin + tau_prop + f_visc(nu_r) - C_RB(nu) nu - C_A(nu_r) nu_r - g(eta)
///                         + M_A nu_c_dot,      eta_dot = J(eta) nu,
/// with nu_r = nu - nu_c the velocity relative to the water.
[[nodiscard]] StateDerivative derivatives(const VehicleParams& params, const State& x, const Input& u);

/// One classical Runge-Kutta step with the input held constant over the step.
[[nodiscard]] State rk4_step(const VehicleParams& params, const State& x, const Input& u, double dt_s);

/// Wraps an angle to (-pi, pi].
[[nodiscard]] double wrap_angle(double a) noexcept;

} // namespace auv
