// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

/// A small SVG line-chart writer: stacked panels with axes, ticks, labels and a legend.
namespace auv_sim::svg {

struct Series {
    std::string label;
    std::vector<double> x;
    std::vector<double> y;              ///< NaN leaves a gap
    std::string color = "#1f77b4";
    double width = 1.6;
    std::string dash;                   ///< SVG stroke-dasharray, empty for solid
    bool fill_to_edge = false;          ///< fill between the line and the bottom edge of the plot
    std::string fill = "#d8c8a8";
};

/// A line series (the common case).
[[nodiscard]] inline Series line(std::string label, std::vector<double> x, std::vector<double> y, std::string color,
                                 double width = 1.6, std::string dash = {}) {
    Series s;
    s.label = std::move(label);
    s.x = std::move(x);
    s.y = std::move(y);
    s.color = std::move(color);
    s.width = width;
    s.dash = std::move(dash);
    return s;
}

struct Guide {                          ///< a horizontal reference line
    double y = 0.0;
    std::string label;
    std::string color = "#888888";
    std::string dash = "4 3";
};

struct Panel {
    std::string title;
    std::string x_label;
    std::string y_label;
    std::vector<Series> series;
    std::vector<Guide> guides;
    bool y_down = false;                ///< values increase downwards (depth)
    std::optional<std::pair<double, double>> y_range;
    std::optional<std::pair<double, double>> x_range;
};

struct Layout {
    double width = 960.0;
    double panel_height = 340.0;
};

/// Renders the panels one above the other into a standalone SVG document.
[[nodiscard]] std::string render(const std::vector<Panel>& panels, const Layout& layout = {});

/// "Nice" tick positions (1, 2, 5 x 10^k steps) covering [lo, hi], about `target` of them.
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int target = 7);

} // namespace auv_sim::svg
