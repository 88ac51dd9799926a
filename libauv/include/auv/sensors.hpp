// SPDX-License-Identifier: MIT
#pragma once

#include <auv/bottom.hpp>
#include <auv/vehicle.hpp>

#include <cstdint>
#include <random>

namespace auv {

/// Sensor models; the defaults are engineering assumptions (shared/auv/remus100.json,
/// suggested_sensor_defaults_assumptions), not REMUS data.
struct SensorOptions {
    double depth_noise_m = 0.05;          ///< Gaussian sigma of the pressure depth
    double altimeter_noise_m = 0.1;       ///< Gaussian sigma of the slant range
    double altimeter_min_range_m = 0.5;   ///< closer returns are "no reading"
    double altimeter_max_range_m = 50.0;  ///< no return beyond
    double altimeter_dropout_rate = 0.0;  ///< probability that a reading is lost, per sample
    std::uint64_t seed = 1;
};

/// One sample of every sensor. NaN marks "no reading".
struct SensorReadings {
    double depth_m = 0.0;           ///< measured depth of the CB
    double range_m = 0.0;           ///< measured slant range along body +z, NaN when none
    double altitude_m = 0.0;        ///< range_m cos(phi) cos(theta): the flat-bottom altitude, NaN when none
    double true_range_m = 0.0;      ///< noise-free slant range, NaN beyond the maximum range
    double true_altitude_m = 0.0;   ///< bottom depth under the CB minus the CB depth
};

/// Depth sensor and downward altimeter with seeded, reproducible noise. Depth noise, range
/// noise and dropouts draw from separate streams, so changing one leaves the others unchanged.
class Sensors {
public:
    explicit Sensors(const SensorOptions& options);
    [[nodiscard]] const SensorOptions& options() const noexcept { return options_; }
    /// Samples the sensors at the vehicle's state (advances the random streams).
    SensorReadings sample(const State& x, const Bottom& bottom);

private:
    SensorOptions options_;
    std::mt19937_64 depth_rng_;
    std::mt19937_64 range_rng_;
    std::mt19937_64 dropout_rng_;
};

} // namespace auv
