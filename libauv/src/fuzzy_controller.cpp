// SPDX-License-Identifier: MIT
#include <auv/fuzzy_controller.hpp>
#include <auv/vehicle.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#if __has_include(<fuzzy/load.hpp>) && __has_include(<fuzzy/reload.hpp>)
#define AUV_HAVE_FUZZY_ENGINE 1
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/workspace.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/reload.hpp>

#include <fmt/format.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <sstream>
#endif

namespace auv {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// The host's signals, in the order of kSignals.
enum class Signal : std::uint8_t {
    depth_error,
    depth_error_integral,
    depth_rate,
    depth,
    commanded_depth,
    altitude,
    theta,
    q,
    theta_depth,
    theta_avoid,
    theta_d,
    theta_e,
    theta_e_integral,
    psi_e,
    r,
    count
};

constexpr std::array<FuzzySignalInfo, static_cast<std::size_t>(Signal::count)> kSignals{{
    {"depth_error", "m", "commanded depth - filtered measured depth (> 0: above the command, must descend)",
     "depth, avoidance, arbiter"},
    {"depth_error_integral", "m s",
     "integral of depth_error + 20 s * d(depth_error)/dt, taken only while |depth_error| <= 5 m, weighted by the "
     "arbiter's depth weight, clamped to the variable's RANGE (anti-windup)",
     "depth"},
    {"depth_rate", "m/s", "rate of the filtered depth through a 1 s low-pass (> 0: descending)", "depth, avoidance"},
    {"depth", "m", "filtered measured depth (1 s low-pass)", "depth, avoidance"},
    {"commanded_depth", "m", "the commanded depth", "depth, avoidance"},
    {"altitude", "m",
     "altimeter slant range along body z, 1 s low-pass, held 3 s through a dropout, the maximum range when there "
     "is no return",
     "depth, avoidance, arbiter"},
    {"theta", "deg", "pitch (> 0 nose up)", "depth, avoidance, pitch"},
    {"q", "deg/s", "pitch rate (> 0 nose pitching up)", "depth, avoidance, pitch"},
    {"theta_depth", "deg", "the depth behaviour's desired pitch (depth.fcl's theta_d)", "arbiter"},
    {"theta_avoid", "deg", "the avoidance behaviour's desired pitch (avoidance.fcl's theta_d)", "arbiter"},
    {"theta_d", "deg", "the final desired pitch: arbiter.fcl's theta_d through a 5 deg/s rate limit and a 1 s low-pass", "pitch"},
    {"theta_e", "deg", "theta - theta_d (> 0: nose above the desired pitch)", "pitch"},
    {"theta_e_integral", "deg s",
     "integral of theta_e, taken only while |theta_e| <= 5 deg, clamped to the variable's RANGE (anti-windup)", "pitch"},
    {"psi_e", "deg", "wrap(psi - psi_d) (> 0: nose to starboard of the desired heading)", "heading"},
    {"r", "deg/s", "yaw rate", "heading"},
}};

} // namespace

std::span<const FuzzySignalInfo> fuzzy_signals() noexcept { return kSignals; }

#if AUV_HAVE_FUZZY_ENGINE

namespace {

constexpr std::array<const char*, 5> kFileNames{"depth", "avoidance", "arbiter", "pitch", "heading"};
constexpr std::array<const char*, 5> kOutputs{"theta_d", "theta_d", "theta_d", "delta", "rudder"};

bool offered(Signal s, RuleFile f) {
    const std::string_view files = kSignals[static_cast<std::size_t>(s)].files;
    const std::string_view name = kFileNames[static_cast<std::size_t>(f)];
    for (std::size_t pos = 0; pos < files.size();) {
        std::size_t end = files.find(',', pos);
        if (end == std::string_view::npos) end = files.size();
        std::string_view item = files.substr(pos, end - pos);
        while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
        if (item == name) return true;
        pos = end + 1;
    }
    return false;
}

std::string offered_list(RuleFile f) {
    std::string list;
    for (std::size_t i = 0; i < kSignals.size(); ++i) {
        if (!offered(static_cast<Signal>(i), f)) continue;
        if (!list.empty()) list += ", ";
        list += fmt::format("'{}'", kSignals[i].name);
    }
    return list;
}

/// One engine bound to the host: which signal feeds each input, where the output is.
struct Binding {
    std::shared_ptr<const fuzzy::CompiledEngine> engine;
    fuzzy::Workspace workspace;
    std::vector<Signal> feeds;          ///< per engine input
    std::size_t output = 0;
    std::uint64_t generation = 1;
    std::vector<double> in_values, out_values;
    double integral_low = -std::numeric_limits<double>::infinity();  ///< RANGE of the integral input
    double integral_high = std::numeric_limits<double>::infinity();
    bool reads_integral = false;

    explicit Binding(std::shared_ptr<const fuzzy::CompiledEngine> e)
        : engine(std::move(e)), workspace(*engine), in_values(engine->input_count(), 0.0),
          out_values(engine->output_count(), 0.0) {}
};

/// Binds every input of `engine` to a signal by name; nullptr and `why` when an input names no
/// signal offered to this file or the output is missing.
std::unique_ptr<Binding> bind(std::shared_ptr<const fuzzy::CompiledEngine> engine, RuleFile file, std::string& why) {
    auto b = std::make_unique<Binding>(std::move(engine));
    const fuzzy::model::Engine& model = b->engine->model();
    for (std::size_t i = 0; i < b->engine->input_count(); ++i) {
        const std::string& name = b->engine->input_name(i);
        std::optional<Signal> found;
        for (std::size_t k = 0; k < kSignals.size(); ++k) {
            if (kSignals[k].name == name) found = static_cast<Signal>(k);
        }
        if (!found || !offered(*found, file)) {
            why = fmt::format("input '{}' is not a signal the controller gives {}.fcl (it gives {})", name,
                              kFileNames[static_cast<std::size_t>(file)], offered_list(file));
            return nullptr;
        }
        b->feeds.push_back(*found);
        if ((*found == Signal::depth_error_integral || *found == Signal::theta_e_integral) && i < model.inputs.size()) {
            const fuzzy::model::Variable& v = model.variable(model.inputs[i]);
            b->integral_low = v.range_low;
            b->integral_high = v.range_high;
            b->reads_integral = true;
        }
    }
    const std::optional<std::size_t> o = b->engine->find_output(kOutputs[static_cast<std::size_t>(file)]);
    if (!o) {
        why = fmt::format("the controller needs an output variable '{}'", kOutputs[static_cast<std::size_t>(file)]);
        return nullptr;
    }
    b->output = *o;
    return b;
}

using Signals = std::array<double, static_cast<std::size_t>(Signal::count)>;

struct Block {
    RuleFile file = RuleFile::depth;
    std::string path;
    std::unique_ptr<fuzzy::ReloadingEngine> source; ///< set when watching
    std::unique_ptr<Binding> current;
    std::shared_ptr<const fuzzy::CompiledEngine> refused; ///< the last engine that could not be bound

    double run(const Signals& s) {
        Binding& b = *current;
        for (std::size_t i = 0; i < b.feeds.size(); ++i) b.in_values[i] = s[static_cast<std::size_t>(b.feeds[i])];
        fuzzy::evaluate(*b.engine, b.in_values, b.out_values, b.workspace);
        return b.out_values[b.output];
    }
};

std::string render(const fuzzy::DiagnosticBag& diags, const fuzzy::SourceManager& sources) {
    std::ostringstream text;
    fuzzy::render_text(text, diags.diagnostics(), sources);
    return text.str();
}

std::string trim_newlines(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

} // namespace

struct FuzzyController::Impl {
    FuzzyControllerOptions options;
    std::mutex report_mutex;  // declared before the blocks: their watcher threads report through it
    std::array<Block, 5> blocks;
    // State of the host side, cleared by reset().
    double last_range = 0.0;
    double last_range_t = -1e9;
    double depth = 0.0;
    double depth_rate = 0.0;
    double integral = 0.0;
    double last_weight_depth = 1.0;
    double pitch_integral = 0.0;
    double theta_d_slewed = 0.0;
    double theta_d_ramp = 0.0;
    bool started = false;
    bool started_integral = false;

    void report(const std::string& message) {
        const std::lock_guard lock(report_mutex);
        if (options.on_message) {
            options.on_message(message);
        } else {
            std::fprintf(stderr, "%s\n", message.c_str());
        }
    }

    Block& block(RuleFile f) { return blocks[static_cast<std::size_t>(f)]; }

    /// Takes a newer engine of a watched file into use, if it binds.
    void refresh(Block& b, double t_s) {
        if (!b.source) return;
        std::shared_ptr<const fuzzy::CompiledEngine> engine = b.source->acquire();
        if (engine == b.current->engine || engine == b.refused) return;
        const std::uint64_t generation = b.source->generation();
        std::string why;
        std::unique_ptr<Binding> next = bind(engine, b.file, why);
        if (!next) {
            b.refused = std::move(engine);
            report(fmt::format("{}: error: {}; t = {:.1f} s: keeping the engine in use (generation {})", b.path, why, t_s,
                               b.current->generation));
            return;
        }
        next->generation = generation;
        b.current = std::move(next);
        b.refused.reset();
        report(fmt::format("{}: t = {:.1f} s: reloaded, flying generation {}", b.path, t_s, generation));
    }
};

std::unique_ptr<FuzzyController> FuzzyController::load(const RulePaths& rules, const FuzzyControllerOptions& options,
                                                       std::vector<std::string>& errors) {
    auto impl = std::make_unique<Impl>();
    impl->options = options;
    const std::array<const std::filesystem::path*, 5> paths{&rules.depth, &rules.avoidance, &rules.arbiter, &rules.pitch,
                                                            &rules.heading};
    const std::size_t before = errors.size();
    Impl* self = impl.get();
    for (std::size_t k = 0; k < paths.size(); ++k) {
        Block& b = impl->blocks[k];
        b.file = static_cast<RuleFile>(k);
        b.path = paths[k]->string();
        std::shared_ptr<const fuzzy::CompiledEngine> engine;
        if (options.watch) {
            fuzzy::ReloadOptions ro;
            ro.poll_interval = std::chrono::milliseconds(static_cast<long long>(std::max(0.0, options.watch_poll_s) * 1000.0));
            ro.accept_interface_change = true; // inputs are bound by name at every reload
            const std::string path = b.path;
            ro.on_reload = [self, path](const fuzzy::ReloadEvent& e) {
                if (e.status == fuzzy::ReloadStatus::failed || e.status == fuzzy::ReloadStatus::interface_refused) {
                    self->report(fmt::format("{}: the edit does not load; keeping the engine in use:\n{}", path,
                                             trim_newlines(e.message)));
                } else if (!e.message.empty()) {
                    self->report(trim_newlines(e.message));
                }
            };
            std::string diagnostics;
            b.source = fuzzy::ReloadingEngine::open(b.path, std::move(ro), diagnostics);
            if (!b.source) {
                errors.push_back(diagnostics.empty() ? fmt::format("{}: error: cannot load rule file", b.path)
                                                     : trim_newlines(diagnostics));
                continue;
            }
            engine = b.source->acquire();
        } else {
            fuzzy::SourceManager sources;
            fuzzy::DiagnosticBag diags;
            std::optional<fuzzy::CompiledEngine> loaded = fuzzy::load_file(b.path, sources, diags);
            if (!loaded) {
                const std::string text = render(diags, sources);
                errors.push_back(text.empty() ? fmt::format("{}: error: cannot load rule file", b.path) : trim_newlines(text));
                continue;
            }
            engine = std::make_shared<const fuzzy::CompiledEngine>(std::move(*loaded));
        }
        std::string why;
        b.current = bind(std::move(engine), b.file, why);
        if (!b.current) errors.push_back(fmt::format("{}: error: {}", b.path, why));
    }
    if (errors.size() != before) return nullptr;
    return std::unique_ptr<FuzzyController>(new FuzzyController(std::move(impl)));
}

void FuzzyController::reset() {
    impl_->last_range = 0.0;
    impl_->last_range_t = -1e9;
    impl_->depth_rate = 0.0;
    impl_->integral = 0.0;
    impl_->last_weight_depth = 1.0;
    impl_->pitch_integral = 0.0;
    impl_->theta_d_slewed = 0.0;
    impl_->started = false;
    impl_->started_integral = false;
}

std::size_t FuzzyController::check_rule_files() {
    std::size_t changed = 0;
    for (Block& b : impl_->blocks) {
        if (b.source && b.source->check_now()) ++changed;
    }
    return changed;
}

std::vector<std::uint64_t> FuzzyController::generations() const {
    std::vector<std::uint64_t> g;
    for (const Block& b : impl_->blocks) g.push_back(b.current ? b.current->generation : 0);
    return g;
}

ControllerOutput FuzzyController::update(const ControllerInput& in) {
    Impl& s = *impl_;
    const bool first = !s.started;
    for (Block& b : s.blocks) s.refresh(b, in.t_s);
    ControllerOutput out;
    const double max_range = s.options.altimeter_max_range_m;
    const double dt = in.dt_s;

    // Sensor conditioning: first-order low-pass filters (exact discretisation) on depth and range.
    const auto blend = [&](double tau) { return tau > 0.0 ? std::exp(-dt / tau) : 0.0; };
    const double previous_depth = s.depth;
    const double a_depth = blend(s.options.depth_filter_s);
    s.depth = s.started ? a_depth * s.depth + (1.0 - a_depth) * in.depth_m : in.depth_m;
    if (s.started && dt > 0.0) {
        const double a_rate = blend(s.options.depth_rate_filter_s);
        s.depth_rate = a_rate * s.depth_rate + (1.0 - a_rate) * (s.depth - previous_depth) / dt;
    }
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

    // The depth-error integral: conditional integration near the command, weighted by how much the
    // arbiter listened to the depth behaviour last period, clamped to the depth file's RANGE.
    const double depth_error = in.commanded_depth_m - s.depth;
    const double previous_error = in.commanded_depth_m - previous_depth;
    const Binding& depth_binding = *s.block(RuleFile::depth).current;
    if (std::abs(depth_error) <= s.options.integral_band_m && s.started_integral) {
        s.integral += s.last_weight_depth * (depth_error * dt + s.options.integral_lead_s * (depth_error - previous_error));
    }
    s.started_integral = true;
    if (depth_binding.reads_integral) s.integral = std::clamp(s.integral, depth_binding.integral_low, depth_binding.integral_high);

    Signals sig{};
    const auto set = [&](Signal k, double v) { sig[static_cast<std::size_t>(k)] = v; };
    const auto get = [&](Signal k) { return sig[static_cast<std::size_t>(k)]; };
    set(Signal::depth_error, depth_error);
    set(Signal::depth_error_integral, s.integral);
    set(Signal::depth_rate, s.depth_rate);
    set(Signal::depth, s.depth);
    set(Signal::commanded_depth, in.commanded_depth_m);
    set(Signal::altitude, range);
    set(Signal::theta, in.theta_rad / deg);
    set(Signal::q, in.q_radps / deg);
    set(Signal::psi_e, wrap_angle(in.psi_rad - in.commanded_heading_rad) / deg);
    set(Signal::r, in.r_radps / deg);

    const double theta_depth = s.block(RuleFile::depth).run(sig);
    set(Signal::theta_depth, theta_depth);
    const double theta_avoid = s.block(RuleFile::avoidance).run(sig);
    set(Signal::theta_avoid, theta_avoid);
    Block& arbiter = s.block(RuleFile::arbiter);
    double theta_d = arbiter.run(sig);
    // Arbiter weights: the firing degrees of its two rules (keep depth, avoid), normalised.
    const std::span<const double> degrees = arbiter.current->workspace.rule_degrees();
    const double w_keep = degrees.size() >= 2 && std::isfinite(degrees[0]) ? degrees[0] : 1.0;
    const double w_avoid = degrees.size() >= 2 && std::isfinite(degrees[1]) ? degrees[1] : 0.0;
    const double w_sum = w_keep + w_avoid;
    out.weight_depth = w_sum > 0.0 ? w_keep / w_sum : 1.0;
    out.weight_avoid = w_sum > 0.0 ? w_avoid / w_sum : 0.0;
    s.last_weight_depth = out.weight_depth;
    if (!std::isfinite(theta_d)) theta_d = std::isfinite(theta_depth) ? theta_depth : 0.0;
    // Reference prefilter: the pitch loop's desired pitch follows the arbiter's through a rate
    // limit and a first-order low-pass, starting from the pitch the vehicle has.
    const double slew = s.options.theta_d_rate_limit_deg_s * dt;
    if (first) {
        s.theta_d_slewed = get(Signal::theta);
        s.theta_d_ramp = get(Signal::theta);
    }
    if (slew > 0.0) {
        s.theta_d_ramp += std::clamp(theta_d - s.theta_d_ramp, -slew, slew);
    } else {
        s.theta_d_ramp = theta_d;
    }
    const double a_cmd = blend(s.options.theta_d_filter_s);
    s.theta_d_slewed = a_cmd * s.theta_d_slewed + (1.0 - a_cmd) * s.theta_d_ramp;
    theta_d = s.theta_d_slewed;
    set(Signal::theta_d, theta_d);
    const double theta_e = get(Signal::theta) - theta_d;
    set(Signal::theta_e, theta_e);
    const Binding& pitch_binding = *s.block(RuleFile::pitch).current;
    if (std::abs(theta_e) <= s.options.pitch_integral_band_deg) s.pitch_integral += theta_e * dt;
    if (pitch_binding.reads_integral) s.pitch_integral = std::clamp(s.pitch_integral, pitch_binding.integral_low, pitch_binding.integral_high);
    set(Signal::theta_e_integral, s.pitch_integral);

    const double delta = s.block(RuleFile::pitch).run(sig);
    const double rudder = s.block(RuleFile::heading).run(sig);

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

std::size_t FuzzyController::check_rule_files() { return 0; }

std::vector<std::uint64_t> FuzzyController::generations() const { return {}; }

bool fuzzy_controller_available() noexcept { return false; }

#endif

FuzzyController::FuzzyController(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FuzzyController::~FuzzyController() = default;

} // namespace auv
