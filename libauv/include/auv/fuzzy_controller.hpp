// SPDX-License-Identifier: MIT
#pragma once

#include <auv/controller.hpp>
#include <auv/scenario.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace auv {

/// Options of the host side of the fuzzy controller (the rules themselves live in the FCL files).
struct FuzzyControllerOptions {
    double altimeter_max_range_m = 50.0; ///< a missing return is given to the rules as this range
    double altitude_hold_s = 3.0;        ///< a dropout keeps the last range this long
    double depth_filter_s = 1.0;         ///< first-order low-pass on the measured depth (0: none)
    double range_filter_s = 1.0;         ///< first-order low-pass on the measured range (0: none)
    double depth_rate_filter_s = 1.0;    ///< low-pass on the depth rate signal (0: none)
    /// The depth-error integral runs only while |depth_error| is at most this (conditional
    /// integration); it is also weighted by the arbiter's depth weight and clamped to the RANGE the
    /// depth rule file gives 'depth_error_integral' (anti-windup).
    double integral_band_m = 5.0;
    /// The integrand is depth_error + lead * d(depth_error)/dt: with the lead equal to the time
    /// constant of the proportional depth loop (about 20 s with depth.fcl) an undisturbed
    /// exponential approach integrates to nothing (no windup), while a steady disturbance shows
    /// up in full. 0: the plain integral of depth_error.
    double integral_lead_s = 20.0;
    /// theta_e_integral (the pitch file's) integrates only while |theta_e| is at most this, and is
    /// clamped to the RANGE pitch.fcl gives it.
    double pitch_integral_band_deg = 5.0;
    /// Reference prefilter: the desired pitch fed to the pitch loop slews at most this fast (so the
    /// 27 deg step at the start of a dive does not throw the pitch loop into overshoot; 0: no
    /// limit) ...
    double theta_d_rate_limit_deg_s = 5.0;
    /// ... and then passes a first-order low-pass with this time constant (0: none).
    double theta_d_filter_s = 1.0;
    double fin_max_rad = 0.2374;
    /// Follow edits of the rule files (fuzzy::ReloadingEngine): a new engine is taken at the next
    /// control period; a file that fails to load, or asks for a signal the controller does not
    /// have, keeps the last good engine and reports why.
    bool watch = false;
    /// With watch: how often the watcher thread looks at the files; 0 means no thread, the host
    /// calls check_rule_files().
    double watch_poll_s = 0.2;
    /// Where reload reports go (one message per event, no trailing newline); empty: stderr.
    /// Called from the watcher thread or the simulating thread, never twice at the same time.
    std::function<void(const std::string&)> on_message;
};

/// The five rule files, in the order generations() reports them.
enum class RuleFile : std::uint8_t { depth, avoidance, arbiter, pitch, heading };

/// One named signal the host can feed a rule file: its name (the input variable's name in the
/// file), unit, meaning, and the rule files that may read it.
struct FuzzySignalInfo {
    std::string_view name;
    std::string_view unit;
    std::string_view meaning;
    std::string_view files; ///< comma-separated: "depth, avoidance"
};

/// The paper's controller: five compiled rule files (rules/auv/*.fcl) loaded through libfuzzy.
/// Each file's inputs are bound by name to the host's signals (fuzzy_signals()), so a file may
/// read any of the signals offered to it:
///   depth.fcl      depth_error, depth_error_integral, depth_rate, ...  -> theta_d (deg)
///   avoidance.fcl  altitude (m, slant range along body z), ...        -> theta_d (deg)
///   arbiter.fcl    altitude, theta_depth, theta_avoid (Takagi-Sugeno) -> theta_d (deg)
///   pitch.fcl      theta_e = theta - theta_d (deg), q (deg/s), ...    -> delta (deg, stern planes)
///   heading.fcl    psi_e = wrap(psi - psi_d) (deg), r (deg/s)         -> rudder (deg)
/// The arbiter weights logged are the firing degrees of its two rules, normalised.
class FuzzyController final : public DepthPitchController {
public:
    /// Loads and compiles the five files; nullptr with one message per problem (the rendered
    /// libfuzzy diagnostics, or an input that names no signal) when any file is missing or wrong.
    [[nodiscard]] static std::unique_ptr<FuzzyController> load(const RulePaths& rules, const FuzzyControllerOptions& options,
                                                               std::vector<std::string>& errors);
    ~FuzzyController() override;

    [[nodiscard]] std::string_view name() const noexcept override { return "fuzzy"; }
    void reset() override;
    ControllerOutput update(const ControllerInput& in) override;

    /// With watch: reads every rule file now on the calling thread (for hosts and tests that set
    /// watch_poll_s = 0); returns how many files have a new engine waiting for the next update().
    std::size_t check_rule_files();
    /// The generation of each file's engine in use (1: the one loaded first), in RuleFile order.
    [[nodiscard]] std::vector<std::uint64_t> generations() const;

private:
    struct Impl;
    explicit FuzzyController(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// The signals a rule file may declare as inputs (docs/auv.md lists them too).
[[nodiscard]] std::span<const FuzzySignalInfo> fuzzy_signals() noexcept;

/// Whether this build's libfuzzy can load rule files (false until its engine is built in).
[[nodiscard]] bool fuzzy_controller_available() noexcept;

} // namespace auv
