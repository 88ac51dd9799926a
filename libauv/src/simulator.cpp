// SPDX-License-Identifier: MIT
#include <auv/actuator.hpp>
#include <auv/simulator.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace auv {

Simulator::Simulator(VehicleParams params, Bottom bottom, SimulationOptions options)
    : params_(std::move(params)), bottom_(std::move(bottom)), options_(std::move(options)), hull_(params_.hull_points()) {
    for (const HullPoint& h : hull_) hull_reach_m_ = std::max(hull_reach_m_, h.r_b.norm());
}

double Simulator::hull_clearance_m(const State& x, const char** lowest_point) const {
    const Matrix3d R = rotation_n_b(x.eta_n(3), x.eta_n(4), x.eta_n(5));
    const Vector3d p_n = x.eta_n.head<3>();
    double best = std::numeric_limits<double>::infinity();
    for (const HullPoint& h : hull_) {
        const Vector3d q_n = p_n + R * h.r_b;
        const double c = bottom_.depth_m(q_n.x()) - q_n.z();
        if (c < best) {
            best = c;
            if (lowest_point != nullptr) *lowest_point = h.name;
        }
    }
    return best;
}

std::optional<Collision> Simulator::check_path(const State& from, const State& to, double t_s) const {
    const Vector3d p0 = from.eta_n.head<3>();
    const Vector3d p1 = to.eta_n.head<3>();
    // Quick rejection: the whole hull is within hull_reach_m_ of the CB.
    const double x_lo = std::min(p0.x(), p1.x()) - hull_reach_m_;
    const double x_hi = std::max(p0.x(), p1.x()) + hull_reach_m_;
    if (bottom_.min_depth_m(x_lo, x_hi) > std::max(p0.z(), p1.z()) + hull_reach_m_) return std::nullopt;

    const Matrix3d R0 = rotation_n_b(from.eta_n(3), from.eta_n(4), from.eta_n(5));
    const Matrix3d R1 = rotation_n_b(to.eta_n(3), to.eta_n(4), to.eta_n(5));
    for (const HullPoint& h : hull_) {
        const Vector3d a_n = p0 + R0 * h.r_b;
        const Vector3d b_n = p1 + R1 * h.r_b;
        // The point's path over the step is close to the segment a-b; it hits the bottom if it ends
        // below it or if anything it passed over reaches above its deepest end.
        const bool ends_below = b_n.z() >= bottom_.depth_m(b_n.x());
        const bool swept = std::max(a_n.z(), b_n.z()) >= bottom_.min_depth_m(a_n.x(), b_n.x());
        if (ends_below || swept) {
            Collision c;
            c.t_s = t_s;
            c.x_m = b_n.x();
            c.depth_m = b_n.z();
            c.hull_point = h.name;
            return c;
        }
    }
    return std::nullopt;
}

SimulationResult Simulator::run(DepthPitchController& controller) const {
    const auto wall_start = std::chrono::steady_clock::now();
    const SimulationOptions& o = options_;
    SimulationResult result;
    controller.reset();

    Sensors sensors(o.sensors);
    FinActuator stern(params_.fins);
    FinActuator rudder(params_.fins);
    State x = o.initial;

    const double dt = o.dt_s;
    const long steps = static_cast<long>(std::llround(o.duration_s / dt));
    const long control_every = std::max(1L, static_cast<long>(std::llround(o.control_period_s / dt)));
    result.log.reserve(static_cast<std::size_t>(steps / control_every + 2));

    ControllerOutput command;
    Input input;
    input.current_n = o.current_n;

    for (long k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) * dt;
        if (k % control_every == 0) {
            const SensorReadings s = sensors.sample(x, bottom_);
            ControllerInput ci;
            ci.t_s = t;
            ci.dt_s = static_cast<double>(control_every) * dt;
            ci.commanded_depth_m = o.commanded_depth_m;
            ci.commanded_heading_rad = o.commanded_heading_rad;
            ci.depth_m = s.depth_m;
            ci.altitude_m = s.altitude_m;
            ci.range_m = s.range_m;
            ci.theta_rad = x.eta_n(4);
            ci.q_radps = x.nu_b(4);
            ci.psi_rad = x.eta_n(5);
            ci.r_radps = x.nu_b(5);
            command = controller.update(ci);

            LogRow row{};
            row.t_s = t;
            row.x_m = x.eta_n(0);
            row.y_m = x.eta_n(1);
            row.depth_m = x.eta_n(2);
            row.bottom_depth_m = bottom_.depth_m(x.eta_n(0));
            row.altitude_true_m = s.true_altitude_m;
            row.clearance_m = hull_clearance_m(x);
            row.range_true_m = s.true_range_m;
            row.range_measured_m = s.range_m;
            row.altitude_measured_m = s.altitude_m;
            row.depth_measured_m = s.depth_m;
            row.theta_rad = x.eta_n(4);
            row.q_radps = x.nu_b(4);
            row.psi_rad = x.eta_n(5);
            row.u_mps = x.nu_b(0);
            row.w_mps = x.nu_b(2);
            row.theta_d_depth_rad = command.theta_d_depth_rad;
            row.theta_d_avoid_rad = command.theta_d_avoid_rad;
            row.weight_depth = command.weight_depth;
            row.weight_avoid = command.weight_avoid;
            row.theta_d_rad = command.theta_d_rad;
            row.delta_s_cmd_rad = command.delta_s_rad;
            row.delta_s_rad = stern.angle_rad();
            row.delta_r_rad = rudder.angle_rad();
            result.log.push_back(row);
        }
        if (k == steps) break;

        input.delta_s_rad = stern.step(command.delta_s_rad, dt);
        input.delta_r_rad = rudder.step(command.delta_r_rad, dt);
        const State next = rk4_step(params_, x, input, dt);
        if (std::optional<Collision> c = check_path(x, next, t + dt)) {
            result.collision = std::move(c);
            x = next;
            result.sim_time_s = t + dt;
            break;
        }
        x = next;
        result.sim_time_s = t + dt;
    }
    result.final_state = x;
    result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
}

} // namespace auv
