// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace auv {

/// The sea bottom: depth (m, positive down) as a function of the horizontal distance x (m,
/// the NED north coordinate, the along-track distance of a vertical-plane mission).
class Bottom {
public:
    enum class Kind { flat, polynomial, points };

    /// depth = depth_m everywhere.
    [[nodiscard]] static Bottom flat(double depth_m);
    /// depth = sum c_i x^i (coefficients in metres per metre^i, as the paper gives them).
    [[nodiscard]] static Bottom polynomial(std::vector<double> coefficients);
    /// Piecewise linear through (x, depth) points, constant beyond the ends. Points are sorted by
    /// x (stable); two points at the same x make a vertical cliff.
    [[nodiscard]] static Bottom points(std::vector<std::pair<double, double>> points);

    [[nodiscard]] Kind kind() const noexcept { return kind_; }
    [[nodiscard]] const std::vector<double>& coefficients() const noexcept { return coefficients_; }
    [[nodiscard]] const std::vector<std::pair<double, double>>& vertices() const noexcept { return points_; }

    /// Depth below the surface at x; at a cliff, the shallower side.
    [[nodiscard]] double depth_m(double x_m) const noexcept;
    /// The shallowest depth over [min(x0,x1), max(x0,x1)]: exact for flat and points, sampled every
    /// 5 cm (plus both ends) for polynomials.
    [[nodiscard]] double min_depth_m(double x0_m, double x1_m) const noexcept;
    /// Distance along the unit ray origin_n + s dir_n (NED, vertical plane x-z) to the first bottom
    /// point, if it is within max_range_m.
    [[nodiscard]] std::optional<double> ray_range_m(const Eigen::Vector3d& origin_n, const Eigen::Vector3d& dir_n,
                                                    double max_range_m) const noexcept;

private:
    Kind kind_ = Kind::flat;
    double flat_depth_m_ = 0.0;
    std::vector<double> coefficients_;
    std::vector<std::pair<double, double>> points_;
};

/// Reads a CSV file of "distance_m,depth_m" rows (a header line and '#' comments are allowed).
/// Returns nullopt and fills error (with the file and line) on a bad file.
[[nodiscard]] std::optional<Bottom> load_bottom_csv(const std::filesystem::path& file, std::string& error);

} // namespace auv
