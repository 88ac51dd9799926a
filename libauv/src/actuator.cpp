// SPDX-License-Identifier: MIT
#include <auv/actuator.hpp>

#include <algorithm>
#include <cmath>

namespace auv {

double FinActuator::step(double command, double dt) noexcept {
    const double limit = params_.max_angle_rad;
    command = std::clamp(command, -limit, limit);
    // Exact discretisation of T delta_dot = command - delta over the step.
    const double lagged = params_.time_constant_s > 0.0
                              ? command + (angle_ - command) * std::exp(-dt / params_.time_constant_s)
                              : command;
    const double max_change = params_.rate_limit_rad_s > 0.0 ? params_.rate_limit_rad_s * dt : std::abs(lagged - angle_);
    angle_ = std::clamp(angle_ + std::clamp(lagged - angle_, -max_change, max_change), -limit, limit);
    return angle_;
}

} // namespace auv
