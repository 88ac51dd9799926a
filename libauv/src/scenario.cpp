// SPDX-License-Identifier: MIT
#include <auv/scenario.hpp>

#include <fuzzy/diagnostic.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace auv {

namespace {

using nlohmann::json;
constexpr double deg = std::numbers::pi / 180.0;

class Parser {
public:
    Parser(std::string label, std::vector<std::string>& errors) : label_(std::move(label)), errors_(errors) {}

    void error(const std::string& message) { errors_.push_back(fmt::format("{}: error: {}", label_, message)); }

    /// Reports every key of object `node` (at `where`) that is not in `allowed`.
    bool check_keys(const json& node, const std::string& where, const std::vector<std::string>& allowed) {
        if (!node.is_object()) {
            error(fmt::format("'{}' must be an object", where));
            return false;
        }
        for (const auto& item : node.items()) {
            if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
            const std::string path = where.empty() ? item.key() : fmt::format("{}.{}", where, item.key());
            if (const std::optional<std::string> close = fuzzy::closest_match(item.key(), allowed)) {
                error(fmt::format("unknown key '{}' (did you mean '{}'?)", path, *close));
            } else {
                error(fmt::format("unknown key '{}'", path));
            }
        }
        return true;
    }

    /// Reads an optional number; min/max bound the accepted range (inclusive).
    void number(const json& node, const std::string& where, const char* key, double& out,
                double min = -std::numeric_limits<double>::infinity(), double max = std::numeric_limits<double>::infinity()) {
        if (!node.is_object() || !node.contains(key)) return;
        const std::string path = where.empty() ? key : fmt::format("{}.{}", where, key);
        const json& v = node[key];
        if (!v.is_number()) {
            error(fmt::format("'{}' must be a number", path));
            return;
        }
        const double d = v.get<double>();
        if (!std::isfinite(d) || d < min || d > max) {
            error(fmt::format("'{}' = {} is out of range [{}, {}]", path, d, min, max));
            return;
        }
        out = d;
    }

    void optional_number(const json& node, const std::string& where, const char* key, std::optional<double>& out,
                         double min, double max, double scale = 1.0) {
        double d = std::numeric_limits<double>::quiet_NaN();
        number(node, where, key, d, min, max);
        if (!std::isnan(d)) out = d * scale;
    }

    void string(const json& node, const std::string& where, const char* key, std::string& out) {
        if (!node.is_object() || !node.contains(key)) return;
        if (!node[key].is_string()) {
            error(fmt::format("'{}' must be a string", where.empty() ? std::string(key) : fmt::format("{}.{}", where, key)));
            return;
        }
        out = node[key].get<std::string>();
    }

private:
    std::string label_;
    std::vector<std::string>& errors_;
};

std::optional<Bottom> parse_bottom(Parser& p, const json& b, const std::filesystem::path& base) {
    if (!b.is_object()) {
        p.error("'bottom' must be an object");
        return std::nullopt;
    }
    if (!b.contains("kind") || !b["kind"].is_string()) {
        p.error("'bottom.kind' is required: one of 'polynomial', 'points', 'csv', 'flat'");
        return std::nullopt;
    }
    const std::string kind = b["kind"].get<std::string>();
    if (kind == "flat") {
        p.check_keys(b, "bottom", {"kind", "depth_m"});
        if (!b.contains("depth_m")) {
            p.error("'bottom.depth_m' is required for a flat bottom");
            return std::nullopt;
        }
        double d = 0.0;
        p.number(b, "bottom", "depth_m", d, 0.0);
        return Bottom::flat(d);
    }
    if (kind == "polynomial") {
        p.check_keys(b, "bottom", {"kind", "coefficients"});
        if (!b.contains("coefficients") || !b["coefficients"].is_array() || b["coefficients"].empty()) {
            p.error("'bottom.coefficients' must be a non-empty array of numbers");
            return std::nullopt;
        }
        std::vector<double> c;
        for (const json& v : b["coefficients"]) {
            if (!v.is_number()) {
                p.error("'bottom.coefficients' must contain only numbers");
                return std::nullopt;
            }
            c.push_back(v.get<double>());
        }
        return Bottom::polynomial(std::move(c));
    }
    if (kind == "points") {
        p.check_keys(b, "bottom", {"kind", "points"});
        if (!b.contains("points") || !b["points"].is_array() || b["points"].empty()) {
            p.error("'bottom.points' must be a non-empty array of [x_m, depth_m] pairs");
            return std::nullopt;
        }
        std::vector<std::pair<double, double>> pts;
        for (const json& v : b["points"]) {
            if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
                p.error("'bottom.points' must contain only [x_m, depth_m] pairs of numbers");
                return std::nullopt;
            }
            pts.emplace_back(v[0].get<double>(), v[1].get<double>());
        }
        return Bottom::points(std::move(pts));
    }
    if (kind == "csv") {
        p.check_keys(b, "bottom", {"kind", "file"});
        if (!b.contains("file") || !b["file"].is_string()) {
            p.error("'bottom.file' must be the path of a CSV file (relative to the scenario file)");
            return std::nullopt;
        }
        std::string err;
        std::optional<Bottom> bottom = load_bottom_csv(base / b["file"].get<std::string>(), err);
        if (!bottom) p.error(fmt::format("'bottom.file': {}", err));
        return bottom;
    }
    p.error(fmt::format("unknown bottom kind '{}': expected 'polynomial', 'points', 'csv' or 'flat'", kind));
    return std::nullopt;
}

} // namespace

std::optional<Scenario> parse_scenario(const std::string& text, const std::filesystem::path& file,
                                       std::vector<std::string>& errors) {
    const std::size_t errors_before = errors.size();
    Parser p(file.string(), errors);
    const json root = json::parse(text, nullptr, false, true);
    if (root.is_discarded()) {
        p.error("not valid JSON");
        return std::nullopt;
    }
    if (!root.is_object()) {
        p.error("a scenario must be a JSON object");
        return std::nullopt;
    }
    const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    Scenario s;
    s.file = file;
    s.name = file.stem().string();
    SimulationOptions& o = s.simulation;
    p.check_keys(root, "", {"name", "description", "duration_s", "dt_s", "control_period_s", "initial",
                            "commanded_depth_m", "commanded_heading_deg", "bottom", "sensors", "current", "rules",
                            "controller", "fins", "vehicle", "pid", "sweep"});
    p.string(root, "", "name", s.name);
    p.string(root, "", "description", s.description);
    p.number(root, "", "duration_s", o.duration_s, 0.0, 1e6);
    p.number(root, "", "dt_s", o.dt_s, 1e-4, 0.1);
    p.number(root, "", "control_period_s", o.control_period_s, 1e-4, 10.0);
    p.number(root, "", "commanded_depth_m", o.commanded_depth_m, 0.0, 1e4);
    double heading_deg = 0.0;
    p.number(root, "", "commanded_heading_deg", heading_deg, -360.0, 360.0);
    o.commanded_heading_rad = heading_deg * deg;

    double x0 = 0.0, depth0 = 50.0, pitch0 = 0.0, u0 = 1.5436, heading0 = heading_deg;
    if (root.contains("initial") && p.check_keys(root["initial"], "initial", {"x_m", "depth_m", "pitch_deg", "u_mps", "heading_deg"})) {
        const json& n = root["initial"];
        p.number(n, "initial", "x_m", x0);
        p.number(n, "initial", "depth_m", depth0, -10.0, 1e4);
        p.number(n, "initial", "pitch_deg", pitch0, -80.0, 80.0);
        p.number(n, "initial", "u_mps", u0, -5.0, 5.0);
        p.number(n, "initial", "heading_deg", heading0, -360.0, 360.0);
    }
    o.initial = State{};
    o.initial.eta_n(0) = x0;
    o.initial.eta_n(2) = depth0;
    o.initial.eta_n(4) = pitch0 * deg;
    o.initial.eta_n(5) = heading0 * deg;
    o.initial.nu_b(0) = u0;

    if (!root.contains("bottom")) {
        p.error("'bottom' is required (kinds: polynomial, points, csv, flat)");
    } else if (std::optional<Bottom> b = parse_bottom(p, root["bottom"], base)) {
        s.bottom = std::move(*b);
    }

    if (root.contains("sensors") &&
        p.check_keys(root["sensors"], "sensors", {"depth_noise_m", "altimeter_noise_m", "altimeter_min_range_m",
                                                  "altimeter_max_range_m", "altimeter_dropout_rate", "seed"})) {
        const json& n = root["sensors"];
        SensorOptions& so = o.sensors;
        p.number(n, "sensors", "depth_noise_m", so.depth_noise_m, 0.0, 100.0);
        p.number(n, "sensors", "altimeter_noise_m", so.altimeter_noise_m, 0.0, 100.0);
        p.number(n, "sensors", "altimeter_min_range_m", so.altimeter_min_range_m, 0.0, 1e4);
        p.number(n, "sensors", "altimeter_max_range_m", so.altimeter_max_range_m, 0.0, 1e4);
        p.number(n, "sensors", "altimeter_dropout_rate", so.altimeter_dropout_rate, 0.0, 1.0);
        if (n.contains("seed")) {
            if (n["seed"].is_number_unsigned()) {
                so.seed = n["seed"].get<std::uint64_t>();
            } else {
                p.error("'sensors.seed' must be a non-negative integer");
            }
        }
    }
    if (root.contains("current") && p.check_keys(root["current"], "current", {"north_mps", "down_mps"})) {
        double north = 0.0, down = 0.0;
        p.number(root["current"], "current", "north_mps", north, -5.0, 5.0);
        p.number(root["current"], "current", "down_mps", down, -5.0, 5.0);
        o.current_n = Vector3d(north, 0.0, down);
    }
    if (root.contains("rules") && p.check_keys(root["rules"], "rules", {"depth", "avoidance", "arbiter", "pitch", "heading"})) {
        const json& n = root["rules"];
        const auto path = [&](const char* key, std::filesystem::path& out) {
            std::string v;
            p.string(n, "rules", key, v);
            if (!v.empty()) out = base / v;
        };
        path("depth", s.rules.depth);
        path("avoidance", s.rules.avoidance);
        path("arbiter", s.rules.arbiter);
        path("pitch", s.rules.pitch);
        path("heading", s.rules.heading);
    }
    p.string(root, "", "controller", s.controller);
    if (s.controller != "fuzzy" && s.controller != "pid") p.error(fmt::format("'controller' must be 'fuzzy' or 'pid', not '{}'", s.controller));

    if (root.contains("fins") && p.check_keys(root["fins"], "fins", {"rate_limit_deg_s", "time_constant_s", "max_deg"})) {
        const json& n = root["fins"];
        p.optional_number(n, "fins", "rate_limit_deg_s", s.vehicle.fin_rate_limit_rad_s, 0.0, 1000.0, deg);
        p.optional_number(n, "fins", "time_constant_s", s.vehicle.fin_time_constant_s, 0.0, 10.0);
        p.optional_number(n, "fins", "max_deg", s.vehicle.fin_max_rad, 0.0, 45.0, deg);
    }
    if (root.contains("vehicle") &&
        p.check_keys(root["vehicle"], "vehicle", {"buoyancy_N", "fin_effectiveness", "Z_ww_kg_per_m", "propeller_torque_Nm"})) {
        const json& n = root["vehicle"];
        p.optional_number(n, "vehicle", "buoyancy_N", s.vehicle.buoyancy_N, 0.0, 1e4);
        p.optional_number(n, "vehicle", "fin_effectiveness", s.vehicle.fin_effectiveness, 0.0, 10.0);
        p.optional_number(n, "vehicle", "Z_ww_kg_per_m", s.vehicle.Z_ww_kg_per_m, -1e5, 0.0);
        p.optional_number(n, "vehicle", "propeller_torque_Nm", s.vehicle.propeller_torque_Nm, -100.0, 100.0);
    }
    if (root.contains("pid") &&
        p.check_keys(root["pid"], "pid", {"depth_kp", "depth_ki", "depth_kd", "depth_filter_s", "theta_d_max_deg", "pitch_kp", "pitch_kd",
                                          "target_altitude_m", "switch_altitude_m", "altitude_kp", "altitude_hold_s", "altitude_filter_s",
                                          "heading_kp", "heading_kd"})) {
        const json& n = root["pid"];
        PidOptions& g = s.pid;
        p.number(n, "pid", "depth_kp", g.depth_kp, 0.0, 10.0);
        p.number(n, "pid", "depth_ki", g.depth_ki, 0.0, 10.0);
        p.number(n, "pid", "depth_kd", g.depth_kd, 0.0, 100.0);
        p.number(n, "pid", "depth_filter_s", g.depth_filter_s, 0.0, 100.0);
        double th = g.theta_d_max_rad / deg;
        p.number(n, "pid", "theta_d_max_deg", th, 0.0, 80.0);
        g.theta_d_max_rad = th * deg;
        p.number(n, "pid", "pitch_kp", g.pitch_kp, 0.0, 100.0);
        p.number(n, "pid", "pitch_kd", g.pitch_kd, 0.0, 100.0);
        p.number(n, "pid", "target_altitude_m", g.target_altitude_m, 0.0, 1e4);
        p.number(n, "pid", "switch_altitude_m", g.switch_altitude_m, 0.0, 1e4);
        p.number(n, "pid", "altitude_kp", g.altitude_kp, 0.0, 10.0);
        p.number(n, "pid", "altitude_hold_s", g.altitude_hold_s, 0.0, 1e4);
        p.number(n, "pid", "altitude_filter_s", g.altitude_filter_s, 0.0, 100.0);
        p.number(n, "pid", "heading_kp", g.heading_kp, 0.0, 100.0);
        p.number(n, "pid", "heading_kd", g.heading_kd, 0.0, 100.0);
    }
    if (root.contains("sweep") &&
        p.check_keys(root["sweep"], "sweep", {"noise_scale_max", "dropout_rate_max", "current_north_max_mps", "current_down_max_mps"})) {
        const json& n = root["sweep"];
        p.number(n, "sweep", "noise_scale_max", s.sweep.noise_scale_max, 0.5, 100.0);
        p.number(n, "sweep", "dropout_rate_max", s.sweep.dropout_rate_max, 0.0, 1.0);
        p.number(n, "sweep", "current_north_max_mps", s.sweep.current_north_max_mps, 0.0, 5.0);
        p.number(n, "sweep", "current_down_max_mps", s.sweep.current_down_max_mps, 0.0, 5.0);
    }
    if (o.control_period_s < o.dt_s) p.error("'control_period_s' must not be shorter than 'dt_s'");
    s.pid.fin_max_rad = s.vehicle.fin_max_rad.value_or(s.pid.fin_max_rad);
    if (errors.size() != errors_before) return std::nullopt;
    return s;
}

std::optional<Scenario> load_scenario(const std::filesystem::path& file, std::vector<std::string>& errors) {
    std::ifstream in(file);
    if (!in) {
        errors.push_back(fmt::format("{}: error: cannot open scenario file", file.string()));
        return std::nullopt;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    return parse_scenario(ss.str(), file, errors);
}

void apply_overrides(const VehicleOverrides& v, VehicleParams& p) {
    if (v.buoyancy_N) p.buoyancy_N = *v.buoyancy_N;
    if (v.fin_effectiveness) p.fin_effectiveness = *v.fin_effectiveness;
    if (v.Z_ww_kg_per_m) p.Z_ww = *v.Z_ww_kg_per_m;
    if (v.fin_rate_limit_rad_s) p.fins.rate_limit_rad_s = *v.fin_rate_limit_rad_s;
    if (v.fin_time_constant_s) p.fins.time_constant_s = *v.fin_time_constant_s;
    if (v.fin_max_rad) p.fins.max_angle_rad = *v.fin_max_rad;
    if (v.propeller_torque_Nm) p.K_prop_Nm = *v.propeller_torque_Nm;
    p.update_mass_matrices();
}

} // namespace auv
