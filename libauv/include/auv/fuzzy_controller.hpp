// SPDX-License-Identifier: MIT
#pragma once

#include <auv/controller.hpp>
#include <auv/scenario.hpp>

#include <memory>
#include <string>
#include <vector>

namespace auv {

/// Options of the host side of the fuzzy controller (the rules themselves live in the FCL files).
struct FuzzyControllerOptions {
    double altimeter_max_range_m = 50.0; ///< a missing return is given to the rules as this range
    double altitude_hold_s = 3.0;        ///< a dropout keeps the last range this long
    double depth_filter_s = 1.0;         ///< first-order low-pass on the measured depth (0: none)
    double range_filter_s = 1.0;         ///< first-order low-pass on the measured range (0: none)
    double fin_max_rad = 0.2374;
};

/// The paper's controller: five compiled rule files (rules/auv/*.fcl) loaded through libfuzzy.
///   depth.fcl      depth_error (m, commanded - measured)            -> theta_d (deg)
///   avoidance.fcl  altitude (m, slant range along body z)           -> theta_d (deg)
///   arbiter.fcl    altitude, theta_depth, theta_avoid (Takagi-Sugeno) -> theta_d (deg)
///   pitch.fcl      theta_e = theta - theta_d (deg), q (deg/s)       -> delta (deg, stern planes)
///   heading.fcl    psi_e = wrap(psi - psi_d) (deg), r (deg/s)       -> rudder (deg)
/// The arbiter weights logged are the firing degrees of its two rules, normalised.
class FuzzyController final : public DepthPitchController {
public:
    /// Loads and compiles the five files; nullptr with one message per problem (the rendered
    /// libfuzzy diagnostics) when any file is missing or wrong.
    [[nodiscard]] static std::unique_ptr<FuzzyController> load(const RulePaths& rules, const FuzzyControllerOptions& options,
                                                               std::vector<std::string>& errors);
    ~FuzzyController() override;

    [[nodiscard]] std::string_view name() const noexcept override { return "fuzzy"; }
    void reset() override;
    ControllerOutput update(const ControllerInput& in) override;

private:
    struct Impl;
    explicit FuzzyController(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Whether this build's libfuzzy can load rule files (false until its engine is built in).
[[nodiscard]] bool fuzzy_controller_available() noexcept;

} // namespace auv
