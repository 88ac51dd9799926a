// SPDX-License-Identifier: MIT
#pragma once

#include <auv/vehicle.hpp>

namespace auv {

/// One fin pair: command -> first-order lag (time constant T) -> rate limit -> angle limit.
/// Discrete, advanced once per integration step; the angle is then held over the step.
class FinActuator {
public:
    explicit FinActuator(const FinActuatorParams& params, double angle_rad = 0.0) : params_(params), angle_(angle_rad) {}

    /// Advances by dt_s towards command_rad and returns the new actual angle.
    double step(double command_rad, double dt_s) noexcept;
    [[nodiscard]] double angle_rad() const noexcept { return angle_; }
    [[nodiscard]] const FinActuatorParams& params() const noexcept { return params_; }

private:
    FinActuatorParams params_;
    double angle_;
};

} // namespace auv
