// SPDX-License-Identifier: MIT
#include <auv/sensors.hpp>

#include <cmath>
#include <limits>

namespace auv {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double gaussian(std::mt19937_64& rng, double sigma) {
    if (sigma <= 0.0) return 0.0;
    std::normal_distribution<double> n(0.0, sigma);
    return n(rng);
}
} // namespace

Sensors::Sensors(const SensorOptions& options)
    : options_(options), depth_rng_(options.seed), range_rng_(options.seed ^ 0x9e3779b97f4a7c15ULL),
      dropout_rng_(options.seed ^ 0xd1b54a32d192ed03ULL) {}

SensorReadings Sensors::sample(const State& x, const Bottom& bottom) {
    SensorReadings r;
    const double z = x.eta_n(2);
    r.depth_m = z + gaussian(depth_rng_, options_.depth_noise_m);
    r.true_altitude_m = bottom.depth_m(x.eta_n(0)) - z;

    const double phi = x.eta_n(3), theta = x.eta_n(4), psi = x.eta_n(5);
    const Matrix3d R = rotation_n_b(phi, theta, psi);
    const Vector3d beam_n = R.col(2); // body +z in NED
    const std::optional<double> range = bottom.ray_range_m(x.eta_n.head<3>(), beam_n, options_.altimeter_max_range_m);
    r.true_range_m = range.value_or(nan);

    // Always draw, so the noise sequence does not depend on whether a return exists.
    const double noise = gaussian(range_rng_, options_.altimeter_noise_m);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const bool dropped = uniform(dropout_rng_) < options_.altimeter_dropout_rate;
    if (!range || dropped) {
        r.range_m = nan;
    } else {
        const double measured = *range + noise;
        r.range_m = (measured < options_.altimeter_min_range_m || measured > options_.altimeter_max_range_m) ? nan : measured;
    }
    r.altitude_m = std::isnan(r.range_m) ? nan : r.range_m * std::cos(phi) * std::cos(theta);
    return r;
}

} // namespace auv
