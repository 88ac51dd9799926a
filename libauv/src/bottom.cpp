// SPDX-License-Identifier: MIT
#include <auv/bottom.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace auv {

Bottom Bottom::flat(double depth_m) {
    Bottom b;
    b.kind_ = Kind::flat;
    b.flat_depth_m_ = depth_m;
    return b;
}

Bottom Bottom::polynomial(std::vector<double> coefficients) {
    Bottom b;
    b.kind_ = Kind::polynomial;
    b.coefficients_ = std::move(coefficients);
    return b;
}

Bottom Bottom::points(std::vector<std::pair<double, double>> points) {
    Bottom b;
    b.kind_ = Kind::points;
    std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& c) { return a.first < c.first; });
    b.points_ = std::move(points);
    return b;
}

double Bottom::depth_m(double x) const noexcept {
    switch (kind_) {
    case Kind::flat:
        return flat_depth_m_;
    case Kind::polynomial: {
        double d = 0.0;
        for (auto c = coefficients_.rbegin(); c != coefficients_.rend(); ++c) d = d * x + *c; // Horner
        return d;
    }
    case Kind::points: {
        if (points_.empty()) return std::numeric_limits<double>::infinity();
        if (x <= points_.front().first) {
            // At the first x several points may coincide: the shallowest wins.
            double d = points_.front().second;
            for (const auto& p : points_) {
                if (p.first != points_.front().first) break;
                d = std::min(d, p.second);
            }
            return d;
        }
        if (x >= points_.back().first) {
            double d = points_.back().second;
            for (auto p = points_.rbegin(); p != points_.rend() && p->first == points_.back().first; ++p)
                d = std::min(d, p->second);
            return d;
        }
        const auto hi = std::upper_bound(points_.begin(), points_.end(), x,
                                         [](double v, const auto& p) { return v < p.first; });
        const auto lo = hi - 1;
        if (lo->first == x) {
            double d = lo->second;
            for (auto p = lo; p->first == x; --p) {
                d = std::min(d, p->second);
                if (p == points_.begin()) break;
            }
            return d;
        }
        const double s = (x - lo->first) / (hi->first - lo->first);
        return lo->second + s * (hi->second - lo->second);
    }
    }
    return 0.0;
}

double Bottom::min_depth_m(double x0, double x1) const noexcept {
    if (x1 < x0) std::swap(x0, x1);
    double d = std::min(depth_m(x0), depth_m(x1));
    switch (kind_) {
    case Kind::flat:
        break;
    case Kind::polynomial: {
        constexpr double spacing = 0.05;
        const int n = static_cast<int>(std::ceil((x1 - x0) / spacing));
        for (int i = 1; i < n; ++i) d = std::min(d, depth_m(x0 + (x1 - x0) * i / n));
        break;
    }
    case Kind::points: {
        const auto first = std::lower_bound(points_.begin(), points_.end(), x0,
                                            [](const auto& p, double v) { return p.first < v; });
        for (auto p = first; p != points_.end() && p->first <= x1; ++p) d = std::min(d, p->second);
        break;
    }
    }
    return d;
}

std::optional<double> Bottom::ray_range_m(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                          double max_range) const noexcept {
    const auto below = [&](double s) {
        const double x = origin.x() + s * dir.x();
        return origin.z() + s * dir.z() - depth_m(x);
    };
    double s_prev = 0.0;
    double g_prev = below(0.0);
    if (g_prev >= 0.0) return 0.0;
    // March with steps proportional to the vertical gap (never below 5 cm), then bisect.
    while (s_prev < max_range) {
        const double step = std::clamp(-0.25 * g_prev, 0.05, 2.0);
        const double s = std::min(s_prev + step, max_range);
        const double g = below(s);
        if (g >= 0.0) {
            double lo = s_prev, hi = s;
            for (int i = 0; i < 40 && hi - lo > 1e-6; ++i) {
                const double mid = 0.5 * (lo + hi);
                (below(mid) >= 0.0 ? hi : lo) = mid;
            }
            return hi;
        }
        s_prev = s;
        g_prev = g;
    }
    return std::nullopt;
}

std::optional<Bottom> load_bottom_csv(const std::filesystem::path& file, std::string& error) {
    std::ifstream in(file);
    if (!in) {
        error = fmt::format("{}: cannot open bottom file", file.string());
        return std::nullopt;
    }
    std::vector<std::pair<double, double>> pts;
    std::string line;
    int line_no = 0;
    bool header_seen = false;
    while (std::getline(in, line)) {
        ++line_no;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ss(line);
        double x = 0, d = 0;
        if (!(ss >> x >> d)) {
            if (pts.empty() && !header_seen) { // one header line before the data
                header_seen = true;
                continue;
            }
            error = fmt::format("{}:{}: expected 'distance_m,depth_m'", file.string(), line_no);
            return std::nullopt;
        }
        if (!std::isfinite(x) || !std::isfinite(d)) {
            error = fmt::format("{}:{}: distance and depth must be finite", file.string(), line_no);
            return std::nullopt;
        }
        pts.emplace_back(x, d);
    }
    if (pts.empty()) {
        error = fmt::format("{}: no bottom points", file.string());
        return std::nullopt;
    }
    return Bottom::points(std::move(pts));
}

} // namespace auv
