// SPDX-License-Identifier: MIT
#pragma once

#include <limits>
#include <string_view>

namespace auv {

/// What a depth/pitch/heading controller sees every control period (SI units, radians).
struct ControllerInput {
    double t_s = 0.0;
    double dt_s = 0.1;                ///< the control period
    double commanded_depth_m = 0.0;
    double commanded_heading_rad = 0.0;
    double depth_m = 0.0;             ///< measured (noisy) depth
    /// Measured altitude above the bottom (slant range x cos(phi) cos(theta)); NaN when the
    /// altimeter has no return (dropout, out of range).
    double altitude_m = std::numeric_limits<double>::quiet_NaN();
    /// Measured slant range of the altimeter along body +z; NaN when there is no return.
    double range_m = std::numeric_limits<double>::quiet_NaN();
    double theta_rad = 0.0;           ///< pitch, > 0 nose up
    double q_radps = 0.0;             ///< pitch rate
    double psi_rad = 0.0;             ///< heading
    double r_radps = 0.0;             ///< yaw rate
};

/// Fin commands plus the internals that get logged. Fin sign: delta_s < 0 pitches nose up;
/// delta_r > 0 turns to port (psi decreases).
struct ControllerOutput {
    double delta_s_rad = 0.0;         ///< stern-plane command (before the actuator)
    double delta_r_rad = 0.0;         ///< rudder command
    double theta_d_depth_rad = 0.0;   ///< desired pitch of the depth behaviour
    double theta_d_avoid_rad = 0.0;   ///< desired pitch of the bottom-avoidance behaviour (NaN: no opinion)
    double weight_depth = 1.0;        ///< arbiter weight of the depth behaviour, 0..1
    double weight_avoid = 0.0;        ///< arbiter weight of the avoidance behaviour, 0..1
    double theta_d_rad = 0.0;         ///< final desired pitch fed to the pitch loop
};

/// A controller run by the Simulator every control period with zero-order hold in between.
/// Implementations may keep state (integrators, filters); reset() returns them to the start.
/// One instance serves one run; the Simulator never shares it between threads.
class DepthPitchController {
public:
    virtual ~DepthPitchController() = default;
    [[nodiscard]] virtual std::string_view name() const noexcept = 0;
    virtual void reset() {}
    virtual ControllerOutput update(const ControllerInput& in) = 0;
};

} // namespace auv
