// SPDX-License-Identifier: MIT
#include "output.hpp"

#include "svg.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace auv_sim {

namespace {

constexpr double to_deg = 180.0 / std::numbers::pi;

std::string num(double v) {
    if (std::isnan(v)) return "nan";
    return fmt::format("{:.6g}", v);
}

template <typename F>
std::vector<double> column(const auv::SimulationResult& r, F f) {
    std::vector<double> out;
    out.reserve(r.log.size());
    for (const auv::LogRow& row : r.log) out.push_back(f(row));
    return out;
}

svg::Panel panel(std::string title, std::string x_label, std::string y_label) {
    svg::Panel p;
    p.title = std::move(title);
    p.x_label = std::move(x_label);
    p.y_label = std::move(y_label);
    return p;
}

} // namespace

bool write_text(const std::filesystem::path& file, const std::string& text, std::string& error) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out) {
        error = fmt::format("auv-sim: error: cannot write '{}'", file.string());
        return false;
    }
    return true;
}

bool write_log_csv(const std::filesystem::path& file, const auv::SimulationResult& r, std::string& error) {
    std::string text =
        "t_s,x_m,y_m,depth_m,bottom_depth_m,altitude_true_m,clearance_m,range_true_m,range_measured_m,"
        "altitude_measured_m,depth_measured_m,pitch_deg,q_deg_s,heading_deg,u_mps,w_mps,theta_d_depth_deg,"
        "theta_d_avoid_deg,weight_depth,weight_avoid,theta_d_deg,fin_cmd_deg,fin_deg,rudder_deg\n";
    text.reserve(r.log.size() * 200);
    for (const auv::LogRow& row : r.log) {
        const double cols[] = {row.t_s, row.x_m, row.y_m, row.depth_m, row.bottom_depth_m, row.altitude_true_m,
                               row.clearance_m, row.range_true_m, row.range_measured_m, row.altitude_measured_m,
                               row.depth_measured_m, row.theta_rad * to_deg, row.q_radps * to_deg, row.psi_rad * to_deg,
                               row.u_mps, row.w_mps, row.theta_d_depth_rad * to_deg, row.theta_d_avoid_rad * to_deg,
                               row.weight_depth, row.weight_avoid, row.theta_d_rad * to_deg, row.delta_s_cmd_rad * to_deg,
                               row.delta_s_rad * to_deg, row.delta_r_rad * to_deg};
        bool first = true;
        for (double c : cols) {
            if (!first) text += ',';
            text += num(c);
            first = false;
        }
        text += '\n';
    }
    return write_text(file, text, error);
}

std::string metrics_json(const Mission& mission, const RunOutcome& o, int indent) {
    const auv::Metrics& m = o.metrics;
    nlohmann::ordered_json j;
    j["scenario"] = mission.scenario.name;
    j["controller"] = mission.controller;
    j["collided"] = m.collided;
    j["collision_time_s"] = m.collision_time_s ? nlohmann::ordered_json(*m.collision_time_s) : nlohmann::ordered_json();
    j["collision_x_m"] = m.collision_x_m ? nlohmann::ordered_json(*m.collision_x_m) : nlohmann::ordered_json();
    j["collision_point"] = m.collided ? nlohmann::ordered_json(m.collision_point) : nlohmann::ordered_json();
    j["min_altitude_m"] = m.min_altitude_m;
    j["min_cb_altitude_m"] = m.min_cb_altitude_m;
    j["time_to_depth_s"] = m.time_to_depth_s ? nlohmann::ordered_json(*m.time_to_depth_s) : nlohmann::ordered_json();
    j["depth_rmse_clear_m"] = m.depth_rmse_clear_m;
    j["clear_water_time_s"] = m.clear_time_s;
    j["max_fin_deg"] = m.max_fin_deg;
    j["fin_saturated_fraction"] = m.fin_saturated_fraction;
    j["fin_reversals_per_min"] = m.fin_reversals_per_min;
    j["max_abs_pitch_deg"] = m.max_abs_pitch_deg;
    j["distance_m"] = m.distance_m;
    j["sim_time_s"] = m.sim_time_s;
    j["wall_time_s"] = m.wall_time_s;
    j["real_time_factor"] = m.real_time_factor;
    return j.dump(indent);
}

bool write_plots(const std::filesystem::path& dir, const Mission& mission, const RunOutcome& outcome, std::string& error) {
    namespace svg = auv_sim::svg;
    const auv::SimulationResult& r = outcome.result;
    const auv::SimulationOptions& so = mission.scenario.simulation;
    const std::vector<double> x = column(r, [](const auv::LogRow& row) { return row.x_m; });
    const std::vector<double> t = column(r, [](const auv::LogRow& row) { return row.t_s; });
    const std::string title_suffix = fmt::format(" — {} ({})", mission.scenario.name, mission.controller);

    // trajectory.svg: the paper's Fig. 9, depth increasing downwards.
    {
        svg::Panel p = panel("Vehicle path over the bottom" + title_suffix, "horizontal distance x (m)", "depth (m)");
        p.y_down = true;
        double x_end = x.empty() ? 1.0 : std::max(x.back(), x.front() + 1.0);
        if (r.collision && !x.empty()) x_end += 0.1 * (x_end - x.front()); // show what was hit
        std::vector<double> bx, bd;
        const int samples = 1200;
        const double x0 = x.empty() ? 0.0 : x.front();
        for (int i = 0; i <= samples; ++i) {
            const double xi = x0 + (x_end - x0) * i / samples;
            bx.push_back(xi);
            bd.push_back(mission.scenario.bottom.depth_m(xi));
        }
        // Add the vertices of a piecewise bottom so cliffs stay vertical in the picture.
        for (const auto& v : mission.scenario.bottom.vertices()) {
            if (v.first <= x0 || v.first >= x_end) continue;
            const auto pos = std::upper_bound(bx.begin(), bx.end(), v.first) - bx.begin();
            bx.insert(bx.begin() + pos, v.first);
            bd.insert(bd.begin() + pos, v.second);
        }
        double d_min = 0.0;
        double d_max = 0.0;
        for (double d : bd) d_max = std::max(d_max, d);
        for (const auv::LogRow& row : r.log) d_max = std::max(d_max, row.depth_m);
        p.y_range = std::make_pair(d_min, d_max * 1.08 + 5.0);
        p.x_range = std::make_pair(x0, x_end);
        svg::Series bottom = svg::line("sea bottom", bx, bd, "#6b4f2a", 2.2);
        bottom.fill_to_edge = true;
        bottom.fill = "#e3d3b0";
        svg::Series path = svg::line("vehicle path", x, column(r, [](const auv::LogRow& row) { return row.depth_m; }), "#0b4f9c", 2.0, "7 4");
        p.series = {bottom, path};
        p.guides.push_back({so.commanded_depth_m, fmt::format("commanded depth {:g} m", so.commanded_depth_m), "#c0392b", "2 3"});
        if (r.collision) {
            svg::Series hit = svg::line(fmt::format("collision at t = {:.1f} s ({})", r.collision->t_s, r.collision->hull_point),
                                        {r.collision->x_m, r.collision->x_m}, {r.collision->depth_m - 8, r.collision->depth_m + 8},
                                        "#d62728", 4.0);
            p.series.push_back(hit);
        }
        if (!write_text(dir / "trajectory.svg", svg::render({p}, {1000.0, 460.0}), error)) return false;
    }

    // pitch_fin.svg: pitch and desired pitch, stern plane with its limits.
    {
        svg::Panel pitch = panel("Pitch and desired pitch" + title_suffix, "time (s)", "angle (deg)");
        pitch.series = {
            svg::line("theta (pitch)", t, column(r, [](const auv::LogRow& row) { return row.theta_rad * to_deg; }), "#0b4f9c", 1.8),
            svg::line("theta_d (final)", t, column(r, [](const auv::LogRow& row) { return row.theta_d_rad * to_deg; }), "#e67e22", 1.4, "6 3"),
        };
        svg::Panel fin = panel("Stern-plane angle (delta_s < 0 pitches nose up)", "time (s)", "delta_s (deg)");
        const double lim = mission.vehicle.fins.max_angle_rad * to_deg;
        fin.series = {
            svg::line("commanded", t, column(r, [](const auv::LogRow& row) { return row.delta_s_cmd_rad * to_deg; }), "#95a5a6", 1.0),
            svg::line("actual", t, column(r, [](const auv::LogRow& row) { return row.delta_s_rad * to_deg; }), "#27ae60", 1.6),
        };
        fin.guides = {{lim, fmt::format("limits +/-{:.1f} deg", lim), "#c0392b", "4 3"}, {-lim, "", "#c0392b", "4 3"}};
        fin.y_range = std::make_pair(-lim * 1.15, lim * 1.15);
        if (!write_text(dir / "pitch_fin.svg", svg::render({pitch, fin}, {1000.0, 330.0}), error)) return false;
    }

    // arbiter.svg: behaviour outputs and arbiter weights, with the altitude for context.
    {
        svg::Panel behaviours = panel("Behaviours' desired pitch" + title_suffix, "time (s)", "theta_d (deg)");
        behaviours.series = {
            svg::line("depth behaviour", t, column(r, [](const auv::LogRow& row) { return row.theta_d_depth_rad * to_deg; }), "#2980b9", 1.4),
            svg::line("avoidance behaviour", t, column(r, [](const auv::LogRow& row) { return row.theta_d_avoid_rad * to_deg; }), "#c0392b", 1.4),
            svg::line("arbitrated", t, column(r, [](const auv::LogRow& row) { return row.theta_d_rad * to_deg; }), "#111111", 1.2, "5 3"),
        };
        svg::Panel weights = panel("Arbiter weights", "time (s)", "weight");
        weights.y_range = std::make_pair(-0.05, 1.1);
        weights.series = {
            svg::line("depth", t, column(r, [](const auv::LogRow& row) { return row.weight_depth; }), "#2980b9", 1.6),
            svg::line("avoidance", t, column(r, [](const auv::LogRow& row) { return row.weight_avoid; }), "#c0392b", 1.6, "6 3"),
        };
        svg::Panel altitude = panel("Altitude above the bottom", "time (s)", "altitude (m)");
        altitude.series = {
            svg::line("measured (altimeter)", t, column(r, [](const auv::LogRow& row) { return row.altitude_measured_m; }), "#8e44ad", 1.0),
            svg::line("true (CB)", t, column(r, [](const auv::LogRow& row) { return row.altitude_true_m; }), "#111111", 1.4),
            svg::line("hull clearance", t, column(r, [](const auv::LogRow& row) { return row.clearance_m; }), "#e67e22", 1.2, "4 2"),
        };
        double alt_max = 10.0;
        for (const auv::LogRow& row : r.log) alt_max = std::max(alt_max, std::min(row.altitude_true_m, 120.0));
        altitude.y_range = std::make_pair(0.0, alt_max * 1.05);
        if (!write_text(dir / "arbiter.svg", svg::render({behaviours, weights, altitude}, {1000.0, 300.0}), error)) return false;
    }
    return true;
}

} // namespace auv_sim
