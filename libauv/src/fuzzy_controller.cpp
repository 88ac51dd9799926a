// SPDX-License-Identifier: MIT
#include <auv/fuzzy_controller.hpp>
#include <auv/vehicle.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#if __has_include(<fuzzy/load.hpp>)
#define AUV_HAVE_FUZZY_ENGINE 1
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/workspace.hpp>
#include <fuzzy/load.hpp>

#include <fmt/format.h>

#include <array>
#include <optional>
#include <sstream>
#endif

namespace auv {

namespace {
constexpr double deg = std::numbers::pi / 180.0;
}

#if AUV_HAVE_FUZZY_ENGINE

namespace {

/// One compiled rule file with its workspace and the indices of the variables we use.
struct Block {
    fuzzy::CompiledEngine engine;
    fuzzy::Workspace workspace;
    std::vector<std::size_t> inputs;
    std::size_t output = 0;
    std::vector<double> in_values;
    std::vector<double> out_values;

    explicit Block(fuzzy::CompiledEngine e) : engine(std::move(e)), workspace(engine) {
        in_values.assign(engine.input_count(), 0.0);
        out_values.assign(engine.output_count(), 0.0);
    }
    double run(std::initializer_list<double> values) {
        std::size_t k = 0;
        for (double v : values) in_values[inputs[k++]] = v;
        fuzzy::evaluate(engine, in_values, out_values, workspace);
        return out_values[output];
    }
};

std::optional<Block> load_block(const std::filesystem::path& file, std::initializer_list<const char*> inputs, const char* output,
                                std::vector<std::string>& errors) {
    fuzzy::SourceManager sources;
    fuzzy::DiagnosticBag diags;
    std::optional<fuzzy::CompiledEngine> engine = fuzzy::load_file(file.string(), sources, diags);
    if (!engine) {
        std::ostringstream text;
        fuzzy::render_text(text, diags.diagnostics(), sources);
        errors.push_back(text.str().empty() ? fmt::format("{}: error: cannot load rule file", file.string()) : text.str());
        return std::nullopt;
    }
    Block b(std::move(*engine));
    for (const char* name : inputs) {
        const std::optional<std::size_t> i = b.engine.find_input(name);
        if (!i) {
            errors.push_back(fmt::format("{}: error: the controller needs an input variable '{}'", file.string(), name));
            return std::nullopt;
        }
        b.inputs.push_back(*i);
    }
    const std::optional<std::size_t> o = b.engine.find_output(output);
    if (!o) {
        errors.push_back(fmt::format("{}: error: the controller needs an output variable '{}'", file.string(), output));
        return std::nullopt;
    }
    b.output = *o;
    return b;
}

} // namespace

struct FuzzyController::Impl {
    FuzzyControllerOptions options;
    Block depth_rules, avoidance, arbiter, pitch, heading;
    double last_range = 0.0;
    double last_range_t = -1e9;
    double depth = 0.0;
    bool started = false;
};

std::unique_ptr<FuzzyController> FuzzyController::load(const RulePaths& rules, const FuzzyControllerOptions& options,
                                                       std::vector<std::string>& errors) {
    const std::size_t before = errors.size();
    std::optional<Block> depth = load_block(rules.depth, {"depth_error"}, "theta_d", errors);
    std::optional<Block> avoidance = load_block(rules.avoidance, {"altitude"}, "theta_d", errors);
    std::optional<Block> arbiter = load_block(rules.arbiter, {"altitude", "theta_depth", "theta_avoid"}, "theta_d", errors);
    std::optional<Block> pitch = load_block(rules.pitch, {"theta_e", "q"}, "delta", errors);
    std::optional<Block> heading = load_block(rules.heading, {"psi_e", "r"}, "rudder", errors);
    if (errors.size() != before) return nullptr;
    auto impl = std::unique_ptr<Impl>(new Impl{options, std::move(*depth), std::move(*avoidance), std::move(*arbiter),
                                               std::move(*pitch), std::move(*heading)});
    return std::unique_ptr<FuzzyController>(new FuzzyController(std::move(impl)));
}

void FuzzyController::reset() {
    impl_->last_range = 0.0;
    impl_->last_range_t = -1e9;
    impl_->started = false;
}

ControllerOutput FuzzyController::update(const ControllerInput& in) {
    Impl& s = *impl_;
    ControllerOutput out;
    const double max_range = s.options.altimeter_max_range_m;

    // Sensor conditioning: first-order low-pass filters (exact discretisation) on depth and range.
    const auto blend = [&](double tau) { return tau > 0.0 ? std::exp(-in.dt_s / tau) : 0.0; };
    const double a_depth = blend(s.options.depth_filter_s);
    s.depth = s.started ? a_depth * s.depth + (1.0 - a_depth) * in.depth_m : in.depth_m;
    s.started = true;
    // A dropout keeps the last range for a while; no return at all reads as the maximum range.
    if (!std::isnan(in.range_m)) {
        const bool fresh = in.t_s - s.last_range_t > s.options.altitude_hold_s;
        const double a_range = blend(s.options.range_filter_s);
        s.last_range = fresh ? in.range_m : a_range * s.last_range + (1.0 - a_range) * in.range_m;
        s.last_range_t = in.t_s;
    }
    const double range =
        std::clamp(in.t_s - s.last_range_t <= s.options.altitude_hold_s ? s.last_range : max_range, 0.0, max_range);

    const double theta_depth = s.depth_rules.run({in.commanded_depth_m - s.depth});
    const double theta_avoid = s.avoidance.run({range});
    double theta_d = s.arbiter.run({range, theta_depth, theta_avoid});
    // Arbiter weights: the firing degrees of its two rules (keep depth, avoid), normalised.
    const std::span<const double> degrees = s.arbiter.workspace.rule_degrees();
    const double w_keep = degrees.size() >= 2 && std::isfinite(degrees[0]) ? degrees[0] : 1.0;
    const double w_avoid = degrees.size() >= 2 && std::isfinite(degrees[1]) ? degrees[1] : 0.0;
    const double w_sum = w_keep + w_avoid;
    out.weight_depth = w_sum > 0.0 ? w_keep / w_sum : 1.0;
    out.weight_avoid = w_sum > 0.0 ? w_avoid / w_sum : 0.0;
    if (!std::isfinite(theta_d)) theta_d = std::isfinite(theta_depth) ? theta_depth : 0.0;

    const double delta = s.pitch.run({in.theta_rad / deg - theta_d, in.q_radps / deg});
    const double rudder = s.heading.run({wrap_angle(in.psi_rad - in.commanded_heading_rad) / deg, in.r_radps / deg});

    const double limit = s.options.fin_max_rad;
    out.theta_d_depth_rad = theta_depth * deg;
    out.theta_d_avoid_rad = theta_avoid * deg;
    out.theta_d_rad = theta_d * deg;
    out.delta_s_rad = std::isfinite(delta) ? std::clamp(delta * deg, -limit, limit) : 0.0;
    out.delta_r_rad = std::isfinite(rudder) ? std::clamp(rudder * deg, -limit, limit) : 0.0;
    return out;
}

bool fuzzy_controller_available() noexcept { return true; }

#else // libfuzzy without its engine: the interface exists, loading reports why it cannot work

struct FuzzyController::Impl {};

std::unique_ptr<FuzzyController> FuzzyController::load(const RulePaths&, const FuzzyControllerOptions&,
                                                       std::vector<std::string>& errors) {
    errors.push_back("auv-sim: error: this build's libfuzzy cannot load rule files yet (no fuzzy/load.hpp); "
                     "use --controller pid");
    return nullptr;
}

void FuzzyController::reset() {}

ControllerOutput FuzzyController::update(const ControllerInput&) { return {}; }

bool fuzzy_controller_available() noexcept { return false; }

#endif

FuzzyController::FuzzyController(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FuzzyController::~FuzzyController() = default;

} // namespace auv
