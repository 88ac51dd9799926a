// SPDX-License-Identifier: MIT
#include <auv/vehicle.hpp>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>

namespace auv {

namespace {

using nlohmann::json;

Matrix3d skew(const Vector3d& a) {
    Matrix3d s;
    s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return s;
}

/// C(nu) nu from Fossen's formula (MSS m2c.m), without forming C:
/// C = [[0, -S(M11 nu1 + M12 nu2)], [-S(M11 nu1 + M12 nu2), -S(M21 nu1 + M22 nu2)]].
Vector6d coriolis_times_nu(const Matrix6d& M, const Vector6d& nu) {
    const Vector3d nu1 = nu.head<3>();
    const Vector3d nu2 = nu.tail<3>();
    const Vector3d a = M.topLeftCorner<3, 3>() * nu1 + M.topRightCorner<3, 3>() * nu2;
    const Vector3d b = M.bottomLeftCorner<3, 3>() * nu1 + M.bottomRightCorner<3, 3>() * nu2;
    Vector6d c;
    c.head<3>() = -a.cross(nu2);
    c.tail<3>() = -a.cross(nu1) - b.cross(nu2);
    return c;
}

/// Reads json[path...] as a number, recording the first missing key.
class Reader {
public:
    Reader(const json& root, std::string& error) : root_(root), error_(error) {}

    double number(std::initializer_list<const char*> path) {
        std::string name;
        const json* node = find(path, name);
        if (!node) return 0.0;
        if (!node->is_number()) {
            fail(fmt::format("key '{}' is not a number", name));
            return 0.0;
        }
        return node->get<double>();
    }

    Vector3d vector3(std::initializer_list<const char*> path) {
        std::string name;
        const json* node = find(path, name);
        if (!node) return Vector3d::Zero();
        if (!node->is_array() || node->size() != 3 || !(*node)[0].is_number() || !(*node)[1].is_number() ||
            !(*node)[2].is_number()) {
            fail(fmt::format("key '{}' is not an array of 3 numbers", name));
            return Vector3d::Zero();
        }
        return Vector3d((*node)[0].get<double>(), (*node)[1].get<double>(), (*node)[2].get<double>());
    }

    [[nodiscard]] bool ok() const { return error_.empty(); }

private:
    /// The node at `path` (its dotted name in `name`); null, with the first missing key recorded,
    /// when there is none.
    const json* find(std::initializer_list<const char*> path, std::string& name) {
        const json* node = &root_;
        for (const char* key : path) {
            name += name.empty() ? key : fmt::format(".{}", key);
            if (!node->is_object() || !node->contains(key)) {
                fail(fmt::format("missing key '{}'", name));
                return nullptr;
            }
            node = &(*node)[key];
        }
        return node;
    }
    void fail(std::string message) {
        if (error_.empty()) error_ = std::move(message);
    }
    const json& root_;
    std::string& error_;
};

} // namespace

double HullProfile::radius_m(double xi_m) const noexcept {
    const double r_max = 0.5 * max_diameter_m;
    const double x_nose_end = a_nose_m - a_offset_m;
    const double l_f = x_nose_end + b_midbody_m;
    if (xi_m < 0.0 || xi_m > length_m()) return 0.0;
    if (xi_m < x_nose_end) {
        // Myring nose: r = d/2 (1 - ((xi + a_off - a)/a)^2)^(1/n)
        const double s = (xi_m + a_offset_m - a_nose_m) / a_nose_m;
        return r_max * std::pow(std::max(0.0, 1.0 - s * s), 1.0 / n_exponent);
    }
    if (xi_m <= l_f) return r_max;
    // Myring tail: r = d/2 - (3d/(2c^2) - tan(t)/c) s^2 + (d/c^3 - tan(t)/c^2) s^3, s = xi - l_f
    const double s = xi_m - l_f;
    const double d = max_diameter_m;
    const double c = c_tail_m;
    const double t = std::tan(tail_included_angle_rad);
    const double r = r_max - (3.0 * d / (2.0 * c * c) - t / c) * s * s + (d / (c * c * c) - t / (c * c)) * s * s * s;
    return std::max(0.0, r);
}

void VehicleParams::update_mass_matrices() {
    const double m = mass_kg;
    const Matrix3d S_rg = skew(r_g_b);
    M_RB.setZero();
    M_RB.topLeftCorner<3, 3>() = m * Matrix3d::Identity();
    M_RB.topRightCorner<3, 3>() = -m * S_rg;
    M_RB.bottomLeftCorner<3, 3>() = m * S_rg;
    M_RB.bottomRightCorner<3, 3>() = inertia_b;

    M_A.setZero();
    M_A(0, 0) = -X_udot;
    M_A(1, 1) = -Y_vdot;
    M_A(1, 5) = -Y_rdot;
    M_A(2, 2) = -Z_wdot;
    M_A(2, 4) = -Z_qdot;
    M_A(3, 3) = -K_pdot;
    M_A(4, 2) = -M_wdot;
    M_A(4, 4) = -M_qdot;
    M_A(5, 1) = -N_vdot;
    M_A(5, 5) = -N_rdot;

    const Matrix6d M_total = M_RB + M_A;
    M_inv = M_total.inverse();
}

double VehicleParams::trim_speed_mps() const {
    return X_uu < 0.0 ? std::sqrt(-X_prop_N / X_uu) : 0.0;
}

std::vector<HullPoint> VehicleParams::hull_points(int stations) const {
    std::vector<HullPoint> points;
    const double length = hull.length_m();
    stations = std::max(stations, 3);
    for (int i = 0; i < stations; ++i) {
        const double xi = length * static_cast<double>(i) / static_cast<double>(stations - 1);
        const double x_b = hull.x_nose_b_m - xi;
        const double r = hull.radius_m(xi);
        const char* name = i == 0 ? "nose" : (i == stations - 1 ? "tail" : nullptr);
        if (name != nullptr) {
            points.push_back({Vector3d(x_b, 0.0, 0.0), name});
        }
        points.push_back({Vector3d(x_b, 0.0, r), name != nullptr ? name : "belly"});
        points.push_back({Vector3d(x_b, 0.0, -r), name != nullptr ? name : "back"});
    }
    points.push_back({Vector3d(hull.x_fin_post_b_m, 0.0, hull.fin_tip_depth_b_m), "lower fin"});
    points.push_back({Vector3d(hull.x_fin_post_b_m, 0.0, -hull.fin_tip_depth_b_m), "upper fin"});
    return points;
}

std::optional<VehicleParams> load_vehicle_params(const std::filesystem::path& file, std::string& error) {
    error.clear();
    std::ifstream in(file);
    if (!in) {
        error = fmt::format("{}: cannot open vehicle file", file.string());
        return std::nullopt;
    }
    const json root = json::parse(in, nullptr, false);
    if (root.is_discarded() || !root.is_object()) {
        error = fmt::format("{}: not a valid JSON object", file.string());
        return std::nullopt;
    }
    std::string key_error;
    Reader r(root, key_error);
    VehicleParams p;
    p.rho_kg_m3 = r.number({"environment", "rho_kg_m3"});
    p.g_m_s2 = r.number({"environment", "g_m_s2"});
    p.weight_N = r.number({"mass_properties", "weight_N"});
    p.buoyancy_N = p.weight_N; // neutral buoyancy: the recommended simulation default
    p.mass_kg = r.number({"mass_properties", "mass_kg"});
    p.r_g_b = r.vector3({"mass_properties", "r_g_m"});
    p.r_b_b = r.vector3({"mass_properties", "r_b_m"});
    p.inertia_b.setZero();
    p.inertia_b(0, 0) = r.number({"mass_properties", "inertia_about_CB_kg_m2", "Ixx"});
    p.inertia_b(1, 1) = r.number({"mass_properties", "inertia_about_CB_kg_m2", "Iyy"});
    p.inertia_b(2, 2) = r.number({"mass_properties", "inertia_about_CB_kg_m2", "Izz"});
    p.inertia_b(0, 1) = p.inertia_b(1, 0) = -r.number({"mass_properties", "inertia_about_CB_kg_m2", "Ixy"});
    p.inertia_b(0, 2) = p.inertia_b(2, 0) = -r.number({"mass_properties", "inertia_about_CB_kg_m2", "Ixz"});
    p.inertia_b(1, 2) = p.inertia_b(2, 1) = -r.number({"mass_properties", "inertia_about_CB_kg_m2", "Iyz"});

    p.X_udot = r.number({"added_mass", "X_udot_kg"});
    p.Y_vdot = r.number({"added_mass", "Y_vdot_kg"});
    p.Y_rdot = r.number({"added_mass", "Y_rdot_kg_m_per_rad"});
    p.Z_wdot = r.number({"added_mass", "Z_wdot_kg"});
    p.Z_qdot = r.number({"added_mass", "Z_qdot_kg_m_per_rad"});
    p.K_pdot = r.number({"added_mass", "K_pdot_kg_m2_per_rad"});
    p.M_wdot = r.number({"added_mass", "M_wdot_kg_m"});
    p.M_qdot = r.number({"added_mass", "M_qdot_kg_m2_per_rad"});
    p.N_vdot = r.number({"added_mass", "N_vdot_kg_m"});
    p.N_rdot = r.number({"added_mass", "N_rdot_kg_m2_per_rad"});

    p.X_uu = r.number({"viscous_damping", "X_uu_kg_per_m"});
    p.Y_vv = r.number({"viscous_damping", "Y_vv_kg_per_m"});
    p.Y_rr = r.number({"viscous_damping", "Y_rr_kg_m_per_rad2"});
    p.Z_ww = r.number({"viscous_damping", "Z_ww_kg_per_m"});
    p.Z_qq = r.number({"viscous_damping", "Z_qq_kg_m_per_rad2"});
    p.M_ww = r.number({"viscous_damping", "M_ww_kg"});
    p.M_qq = r.number({"viscous_damping", "M_qq_kg_m2_per_rad2"});
    p.N_vv = r.number({"viscous_damping", "N_vv_kg"});
    p.N_rr = r.number({"viscous_damping", "N_rr_kg_m2_per_rad2"});
    p.K_pp = r.number({"viscous_damping", "K_pp_kg_m2_per_rad2"});

    // Lift: body part + fin part; the added-mass part comes from C_A (README section 3.4).
    p.Y_uv = r.number({"lift_terms", "body_lift", "Y_uvl_kg_per_m_derived"}) +
             r.number({"lift_terms", "fin_lift_from_motion", "Y_uvf_kg_per_m"});
    p.Z_uw = r.number({"lift_terms", "body_lift", "Z_uwl_kg_per_m_derived"}) +
             r.number({"lift_terms", "fin_lift_from_motion", "Z_uwf_kg_per_m"});
    p.M_uw = r.number({"lift_terms", "body_lift", "M_uwl_kg"}) +
             r.number({"lift_terms", "fin_lift_from_motion", "M_uwf_kg"});
    p.N_uv = r.number({"lift_terms", "body_lift", "N_uvl_kg"}) +
             r.number({"lift_terms", "fin_lift_from_motion", "N_uvf_kg"});
    p.Y_ur = r.number({"lift_terms", "fin_lift_from_motion", "Y_urf_kg_per_rad"});
    p.Z_uq = r.number({"lift_terms", "fin_lift_from_motion", "Z_uqf_kg_per_rad"});
    p.M_uq = r.number({"lift_terms", "fin_lift_from_motion", "M_uqf_kg_m_per_rad"});
    p.N_ur = r.number({"lift_terms", "fin_lift_from_motion", "N_urf_kg_m_per_rad"});

    p.Z_uuds = r.number({"control_fins", "Z_uuds_kg_per_m_rad"});
    p.M_uuds = r.number({"control_fins", "M_uuds_kg_per_rad"});
    p.Y_uudr = r.number({"control_fins", "Y_uudr_kg_per_m_rad"});
    p.N_uudr = r.number({"control_fins", "N_uudr_kg_per_rad"});
    p.fins.max_angle_rad = r.number({"control_fins", "delta_max_rad"});
    p.fins.time_constant_s = r.number({"control_fins", "actuator_model", "time_constant_s"});
    p.fins.rate_limit_rad_s = r.number({"control_fins", "actuator_model", "rate_limit_rad_s"});

    p.X_prop_N = r.number({"propulsion", "X_prop_N"});
    p.K_prop_Nm = 0.0; // no propeller torque by default (keeps the run in the vertical plane)

    p.hull.a_nose_m = r.number({"geometry", "myring_profile", "a_nose_m"});
    p.hull.a_offset_m = r.number({"geometry", "myring_profile", "a_offset_m"});
    p.hull.b_midbody_m = r.number({"geometry", "myring_profile", "b_midbody_m"});
    p.hull.c_tail_m = r.number({"geometry", "myring_profile", "c_tail_m"});
    p.hull.c_offset_m = r.number({"geometry", "myring_profile", "c_offset_m"});
    p.hull.n_exponent = r.number({"geometry", "myring_profile", "n_exponent"});
    p.hull.tail_included_angle_rad = r.number({"geometry", "myring_profile", "tail_included_angle_rad"});
    p.hull.max_diameter_m = r.number({"geometry", "max_diameter_m"});
    p.hull.x_nose_b_m = -r.number({"geometry", "x_cb_from_nose_m"});
    p.hull.x_fin_post_b_m = r.number({"control_fins", "x_fin_post_m"});

    if (!r.ok()) {
        error = fmt::format("{}: {}", file.string(), key_error);
        return std::nullopt;
    }
    p.update_mass_matrices();
    return p;
}

std::filesystem::path default_vehicle_file(const std::filesystem::path& executable) {
    namespace fs = std::filesystem;
    if (const char* env = std::getenv("AUV_VEHICLE_FILE"); env != nullptr && *env != '\0') return fs::path(env);
    std::error_code ec;
    if (!executable.empty()) {
        fs::path dir = fs::weakly_canonical(executable, ec).parent_path();
        for (int up = 0; up < 5 && !dir.empty(); ++up) {
            for (const fs::path& candidate :
                 {dir / "libauv" / "data" / "remus100.json", dir / "share" / "fuzzyc" / "auv" / "remus100.json",
                  dir / "data" / "remus100.json"}) {
                if (fs::exists(candidate, ec)) return candidate;
            }
            if (dir == dir.parent_path()) break;
            dir = dir.parent_path();
        }
    }
#ifdef AUV_SOURCE_DATA_DIR
    return fs::path(AUV_SOURCE_DATA_DIR) / "remus100.json";
#else
    return fs::path("libauv") / "data" / "remus100.json";
#endif
}

Matrix3d rotation_n_b(double phi, double theta, double psi) {
    const double cphi = std::cos(phi), sphi = std::sin(phi);
    const double cth = std::cos(theta), sth = std::sin(theta);
    const double cpsi = std::cos(psi), spsi = std::sin(psi);
    Matrix3d R;
    R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth, //
        spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,  //
        -sth, cth * sphi, cth * cphi;
    return R;
}

ForceBreakdown forces(const VehicleParams& p, const State& x, const Input& in) {
    const Matrix3d R = rotation_n_b(x.eta_n(3), x.eta_n(4), x.eta_n(5));
    Vector6d nu_c_b = Vector6d::Zero();
    nu_c_b.head<3>() = R.transpose() * in.current_n;
    const Vector6d nu_b = x.nu_b;
    const Vector6d nu_r_b = nu_b - nu_c_b;

    ForceBreakdown f;
    f.coriolis_b = coriolis_times_nu(p.M_RB, nu_b) + coriolis_times_nu(p.M_A, nu_r_b);

    const double u = nu_r_b(0), v = nu_r_b(1), w = nu_r_b(2);
    const double pr = nu_r_b(3), q = nu_r_b(4), r = nu_r_b(5);
    f.viscous_b << p.X_uu * u * std::abs(u),                                                           //
        p.Y_vv * v * std::abs(v) + p.Y_rr * r * std::abs(r) + p.Y_uv * u * v + p.Y_ur * u * r,         //
        p.Z_ww * w * std::abs(w) + p.Z_qq * q * std::abs(q) + p.Z_uw * u * w + p.Z_uq * u * q,         //
        p.K_pp * pr * std::abs(pr),                                                                     //
        p.M_ww * w * std::abs(w) + p.M_qq * q * std::abs(q) + p.M_uw * u * w + p.M_uq * u * q,         //
        p.N_vv * v * std::abs(v) + p.N_rr * r * std::abs(r) + p.N_uv * u * v + p.N_ur * u * r;

    // g(eta) = -[f_g + f_b; r_g x f_g + r_b x f_b], f_g = R^T [0 0 W], f_b = -R^T [0 0 B]
    const Vector3d f_g_b = R.transpose() * Vector3d(0.0, 0.0, p.weight_N);
    const Vector3d f_b_b = -(R.transpose() * Vector3d(0.0, 0.0, p.buoyancy_N));
    f.restoring_b.head<3>() = -(f_g_b + f_b_b);
    f.restoring_b.tail<3>() = -(p.r_g_b.cross(f_g_b) + p.r_b_b.cross(f_b_b));

    const double uu = u * u * p.fin_effectiveness;
    f.fins_b << 0.0, p.Y_uudr * uu * in.delta_r_rad, p.Z_uuds * uu * in.delta_s_rad, 0.0,
        p.M_uuds * uu * in.delta_s_rad, p.N_uudr * uu * in.delta_r_rad;
    f.prop_b << p.X_prop_N, 0.0, 0.0, p.K_prop_Nm, 0.0, 0.0;
    return f;
}

StateDerivative derivatives(const VehicleParams& p, const State& x, const Input& in) {
    const double phi = x.eta_n(3), theta = x.eta_n(4), psi = x.eta_n(5);
    const Matrix3d R = rotation_n_b(phi, theta, psi);
    const ForceBreakdown f = forces(p, x, in);

    // The current is constant in NED, so in the body frame nu_c_dot = [-omega x v_c_b; 0].
    Vector6d nu_c_dot_b = Vector6d::Zero();
    const Vector3d v_c_b = R.transpose() * in.current_n;
    nu_c_dot_b.head<3>() = -x.nu_b.tail<3>().cross(v_c_b);

    const Vector6d tau_b = f.fins_b + f.prop_b + f.viscous_b - f.coriolis_b - f.restoring_b + p.M_A * nu_c_dot_b;

    StateDerivative d;
    d.nu_dot_b = p.M_inv * tau_b;

    // eta_dot = J(eta) nu, J = blockdiag(R_zyx, T_zyx)
    const double cphi = std::cos(phi), sphi = std::sin(phi);
    const double cth = std::cos(theta), tth = std::tan(theta);
    Matrix3d T;
    T << 1.0, sphi * tth, cphi * tth, 0.0, cphi, -sphi, 0.0, sphi / cth, cphi / cth;
    d.eta_dot_n.head<3>() = R * x.nu_b.head<3>();
    d.eta_dot_n.tail<3>() = T * x.nu_b.tail<3>();
    return d;
}

State rk4_step(const VehicleParams& p, const State& x, const Input& in, double dt) {
    const auto advance = [](const State& s, const StateDerivative& d, double h) {
        State out;
        out.eta_n = s.eta_n + h * d.eta_dot_n;
        out.nu_b = s.nu_b + h * d.nu_dot_b;
        return out;
    };
    const StateDerivative k1 = derivatives(p, x, in);
    const StateDerivative k2 = derivatives(p, advance(x, k1, 0.5 * dt), in);
    const StateDerivative k3 = derivatives(p, advance(x, k2, 0.5 * dt), in);
    const StateDerivative k4 = derivatives(p, advance(x, k3, dt), in);
    State out;
    out.eta_n = x.eta_n + (dt / 6.0) * (k1.eta_dot_n + 2.0 * k2.eta_dot_n + 2.0 * k3.eta_dot_n + k4.eta_dot_n);
    out.nu_b = x.nu_b + (dt / 6.0) * (k1.nu_dot_b + 2.0 * k2.nu_dot_b + 2.0 * k3.nu_dot_b + k4.nu_dot_b);
    return out;
}

double wrap_angle(double a) noexcept {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    a = std::fmod(a + std::numbers::pi, two_pi);
    if (a <= 0.0) a += two_pi;
    return a - std::numbers::pi;
}

} // namespace auv
