// SPDX-License-Identifier: MIT
#pragma once

// A small SVG plot writer: line and area series on axes with ticks, labels and a legend; panels
// stacked vertically; a heat map with a colour bar and contour lines. Dependency-free output
// that any browser or rsvg-convert renders.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace svgplot {

struct Series {
    std::string label;          ///< empty: not in the legend
    std::vector<double> x, y;
    std::string color;          ///< empty: the next palette colour
    double width = 1.8;
    bool dashed = false;
    bool fill = false;          ///< shade the area between the curve and y = 0
    double fill_opacity = 0.25;
};

/// A vertical (or horizontal) marker line across the panel.
struct Marker {
    double value = 0.0;
    std::string label;
    std::string color = "#333333";
    bool dashed = true;
    bool horizontal = false;
};

struct Panel {
    std::string title, x_label, y_label;
    std::vector<Series> series;
    std::vector<Marker> markers;
    std::optional<std::pair<double, double>> x_limits, y_limits;
    bool y_inverted = false;    ///< y grows downwards (depth plots)
    bool legend = true;
};

/// Renders panels stacked vertically, each `panel_height` pixels high.
[[nodiscard]] std::string render(const std::vector<Panel>& panels, int width = 820, int panel_height = 300);

struct Heatmap {
    std::string title, x_label, y_label, z_label;
    std::vector<double> x, y;   ///< grid coordinates, ascending
    std::vector<double> z;      ///< y.size() rows of x.size() values (row-major, row = y index)
    int contour_levels = 8;
};

[[nodiscard]] std::string render_heatmap(const Heatmap& map, int width = 720, int height = 560);

/// Round tick values covering [low, high], about `target` of them.
[[nodiscard]] std::vector<double> nice_ticks(double low, double high, int target = 6);
[[nodiscard]] std::string palette(std::size_t i);
/// Escapes &, <, >, " for SVG text.
[[nodiscard]] std::string escape(const std::string& text);

} // namespace svgplot
