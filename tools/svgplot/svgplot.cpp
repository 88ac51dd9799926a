// SPDX-License-Identifier: MIT
#include "svgplot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace svgplot {

std::string escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string palette(std::size_t i) {
    static const std::array<const char*, 10> colors = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                                       "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
    return colors[i % colors.size()];
}

std::vector<double> nice_ticks(double low, double high, int target) {
    std::vector<double> ticks;
    if (!std::isfinite(low) || !std::isfinite(high)) return ticks;
    if (high < low) std::swap(low, high);
    if (high - low < 1e-300) {
        ticks.push_back(low);
        return ticks;
    }
    const double raw = (high - low) / std::max(1, target);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        step = m * magnitude;
        if (step >= raw) break;
    }
    const double first = std::ceil(low / step - 1e-9) * step;
    for (double t = first; t <= high + step * 1e-9; t += step) ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

namespace {

std::string number(double v) {
    if (std::abs(v) >= 1e5 || (std::abs(v) < 1e-3 && v != 0)) return fmt::format("{:.3g}", v);
    std::string s = fmt::format("{:.4f}", v);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

struct Frame {
    double left, top, width, height;
    double x0, x1, y0, y1;
    bool y_inverted;
    [[nodiscard]] double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
    [[nodiscard]] double py(double y) const {
        const double t = (y - y0) / (y1 - y0);
        return y_inverted ? top + t * height : top + height - t * height;
    }
};

std::pair<double, double> extent(const std::vector<double>& values) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double v : values)
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    return {lo, hi};
}

void widen(double& lo, double& hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0;
        hi = 1;
    }
    if (hi - lo < 1e-12) {
        lo -= 0.5;
        hi += 0.5;
    }
}

void axes(std::string& svg, const Frame& f, const std::string& x_label, const std::string& y_label,
          bool opaque_background = true) {
    svg += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="{}" stroke="#444" stroke-width="1"/>)"
                       "\n",
                       f.left, f.top, f.width, f.height, opaque_background ? "white" : "none");
    // Grid lines only on plain plots; over a colour map they would hide the colours.
    const char* grid = opaque_background ? "#e5e5e5" : "none";
    for (const double t : nice_ticks(f.x0, f.x1, 8)) {
        const double x = f.px(t);
        svg += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}" stroke="{6}"/>)"
                           R"(<line x1="{0:.1f}" y1="{2:.1f}" x2="{0:.1f}" y2="{3:.1f}" stroke="#444"/>)"
                           R"(<text x="{0:.1f}" y="{4:.1f}" font-size="11" text-anchor="middle">{5}</text>)"
                           "\n",
                           x, f.top, f.top + f.height, f.top + f.height + 4, f.top + f.height + 16, number(t), grid);
    }
    for (const double t : nice_ticks(f.y0, f.y1, 6)) {
        const double y = f.py(t);
        svg += fmt::format(R"(<line x1="{0:.1f}" y1="{2:.1f}" x2="{1:.1f}" y2="{2:.1f}" stroke="{7}"/>)"
                           R"(<line x1="{3:.1f}" y1="{2:.1f}" x2="{0:.1f}" y2="{2:.1f}" stroke="#444"/>)"
                           R"(<text x="{4:.1f}" y="{5:.1f}" font-size="11" text-anchor="end">{6}</text>)"
                           "\n",
                           f.left, f.left + f.width, y, f.left - 4, f.left - 6, y + 4, number(t), grid);
    }
    svg += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="12" text-anchor="middle">{}</text>)"
                       "\n",
                       f.left + f.width / 2, f.top + f.height + 34, escape(x_label));
    svg += fmt::format(R"svg(<text x="{0:.1f}" y="{1:.1f}" font-size="12" text-anchor="middle" transform="rotate(-90 {0:.1f} {1:.1f})">{2}</text>)svg"
                       "\n",
                       f.left - 46, f.top + f.height / 2, escape(y_label));
}

std::string path_of(const Frame& f, const std::vector<double>& xs, const std::vector<double>& ys) {
    std::string d;
    bool pen_down = false;
    for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
        if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
            pen_down = false;
            continue;
        }
        d += fmt::format("{}{:.2f},{:.2f} ", pen_down ? "L" : "M", f.px(xs[i]), f.py(ys[i]));
        pen_down = true;
    }
    return d;
}

/// The XML declaration, the <svg> element and a white background.
std::string document_start(int width, int height) {
    return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>)"
                       "\n"
                       R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" font-family="DejaVu Sans, Arial, sans-serif">)"
                       "\n"
                       R"(<rect width="100%" height="100%" fill="white"/>)"
                       "\n",
                       width, height);
}

} // namespace

std::string render(const std::vector<Panel>& panels, int width, int panel_height) {
    const double margin_left = 70, margin_right = 170, margin_top = 34, margin_bottom = 48;
    const int height = static_cast<int>(panels.size()) * panel_height;
    std::string svg = document_start(width, height);
    for (std::size_t p = 0; p < panels.size(); ++p) {
        const Panel& panel = panels[p];
        std::vector<double> all_x, all_y{0.0};
        for (const auto& s : panel.series) {
            all_x.insert(all_x.end(), s.x.begin(), s.x.end());
            all_y.insert(all_y.end(), s.y.begin(), s.y.end());
        }
        for (const auto& m : panel.markers) (m.horizontal ? all_y : all_x).push_back(m.value);
        auto [x0, x1] = panel.x_limits.value_or(extent(all_x));
        auto [y0, y1] = panel.y_limits.value_or(extent(all_y));
        widen(x0, x1);
        widen(y0, y1);
        if (!panel.y_limits) {
            const double pad = (y1 - y0) * 0.05;
            y1 += pad;
            if (y0 < 0) y0 -= pad;
        }
        Frame f{margin_left, p * panel_height + margin_top, width - margin_left - margin_right,
                panel_height - margin_top - margin_bottom, x0, x1, y0, y1, panel.y_inverted};
        svg += fmt::format(R"(<g class="panel"><text x="{:.1f}" y="{:.1f}" font-size="14" font-weight="bold">{}</text>)"
                           "\n",
                           f.left, f.top - 10, escape(panel.title));
        axes(svg, f, panel.x_label, panel.y_label);
        svg += fmt::format(R"svg(<clipPath id="clip{0}"><rect x="{1:.1f}" y="{2:.1f}" width="{3:.1f}" height="{4:.1f}"/></clipPath><g clip-path="url(#clip{0})">)svg"
                           "\n",
                           p, f.left, f.top, f.width, f.height);
        std::size_t legend_row = 0;
        std::string legend;
        for (std::size_t i = 0; i < panel.series.size(); ++i) {
            const Series& s = panel.series[i];
            const std::string color = s.color.empty() ? palette(i) : s.color;
            const std::string d = path_of(f, s.x, s.y);
            if (d.empty()) continue;
            if (s.fill && !s.x.empty()) {
                const double base = f.py(std::clamp(0.0, y0, y1));
                svg += fmt::format(R"(<path class="area" d="{}L{:.2f},{:.2f} L{:.2f},{:.2f} Z" fill="{}" fill-opacity="{}" stroke="none"/>)"
                                   "\n",
                                   d, f.px(s.x.back()), base, f.px(s.x.front()), base, color, s.fill_opacity);
            }
            svg += fmt::format(R"(<path class="series" d="{}" fill="none" stroke="{}" stroke-width="{}"{}/>)"
                               "\n",
                               d, color, s.width, s.dashed ? R"( stroke-dasharray="6,4")" : "");
            if (!s.label.empty() && panel.legend) {
                const double ly = f.top + 14 + 18 * legend_row++;
                const double lx = f.left + f.width + 12;
                legend += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="2.5"{}/>)"
                                      R"(<text x="{:.1f}" y="{:.1f}" font-size="12">{}</text>)"
                                      "\n",
                                      lx, ly, lx + 22, ly, color, s.dashed ? R"( stroke-dasharray="6,4")" : "", lx + 28,
                                      ly + 4, escape(s.label));
            }
        }
        for (const auto& m : panel.markers) {
            const std::string dash = m.dashed ? R"( stroke-dasharray="4,3")" : "";
            if (m.horizontal) {
                const double y = f.py(m.value);
                svg += fmt::format(R"(<line class="marker" x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="1.5"{}/>)"
                                   R"(<text x="{:.1f}" y="{:.1f}" font-size="11" fill="{}">{}</text>)"
                                   "\n",
                                   f.left, y, f.left + f.width, y, m.color, dash, f.left + 4, y - 4, m.color, escape(m.label));
            } else {
                const double x = f.px(m.value);
                svg += fmt::format(R"(<line class="marker" x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="1.5"{}/>)"
                                   R"(<text x="{:.1f}" y="{:.1f}" font-size="11" fill="{}">{}</text>)"
                                   "\n",
                                   x, f.top, x, f.top + f.height, m.color, dash, x + 4, f.top + 12, m.color, escape(m.label));
            }
        }
        svg += "</g>\n";
        svg += legend;
        svg += "</g>\n";
    }
    svg += "</svg>\n";
    return svg;
}

namespace {

// A perceptually ordered blue → yellow colour ramp (viridis-like control points).
std::string ramp(double t) {
    static const std::array<std::array<double, 3>, 6> stops = {{{68, 1, 84},
                                                                {59, 82, 139},
                                                                {33, 145, 140},
                                                                {94, 201, 98},
                                                                {190, 223, 38},
                                                                {253, 231, 37}}};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (stops.size() - 1);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
    const double u = t - i;
    int rgb[3];
    for (int k = 0; k < 3; ++k) rgb[k] = static_cast<int>(std::lround(stops[i][k] * (1 - u) + stops[i + 1][k] * u));
    return fmt::format("#{:02x}{:02x}{:02x}", rgb[0], rgb[1], rgb[2]);
}

} // namespace

std::string render_heatmap(const Heatmap& map, int width, int height) {
    const double left = 70, right = 120, top = 40, bottom = 52;
    const std::size_t nx = map.x.size(), ny = map.y.size();
    std::string svg = document_start(width, height);
    if (nx < 2 || ny < 2 || map.z.size() != nx * ny) return svg + "</svg>\n";
    auto [z0, z1] = extent(map.z);
    widen(z0, z1);
    Frame f{left, top, width - left - right, height - top - bottom, map.x.front(), map.x.back(), map.y.front(),
            map.y.back(), false};
    svg += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="14" font-weight="bold">{}</text>)"
                       "\n",
                       left, top - 14, escape(map.title));
    svg += "<g class=\"cells\">\n";
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            // Cell around grid point (i, j): halfway to its neighbours.
            const double xa = i == 0 ? map.x[0] : (map.x[i - 1] + map.x[i]) / 2;
            const double xb = i + 1 == nx ? map.x[i] : (map.x[i] + map.x[i + 1]) / 2;
            const double ya = j == 0 ? map.y[0] : (map.y[j - 1] + map.y[j]) / 2;
            const double yb = j + 1 == ny ? map.y[j] : (map.y[j] + map.y[j + 1]) / 2;
            const double z = map.z[j * nx + i];
            svg += fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="{}"/>)", f.px(xa),
                               f.py(yb), f.px(xb) - f.px(xa) + 0.3, f.py(ya) - f.py(yb) + 0.3,
                               std::isfinite(z) ? ramp((z - z0) / (z1 - z0)) : std::string("#cccccc"));
        }
        svg += "\n";
    }
    svg += "</g>\n";
    // Contour lines by marching squares on each level.
    svg += "<g class=\"contours\" fill=\"none\" stroke=\"white\" stroke-width=\"1\" stroke-opacity=\"0.85\">\n";
    // Contours halfway between round values: control surfaces often have plateaus exactly at a
    // round value (a term's centre), where a contour would trace the plateau's ragged edge.
    const auto ticks = nice_ticks(z0, z1, map.contour_levels);
    std::vector<double> levels;
    for (std::size_t k = 0; k + 1 < ticks.size(); ++k) levels.push_back((ticks[k] + ticks[k + 1]) / 2);
    for (const double level : levels) {
        if (level <= z0 || level >= z1) continue;
        std::string d;
        for (std::size_t j = 0; j + 1 < ny; ++j) {
            for (std::size_t i = 0; i + 1 < nx; ++i) {
                const double c[4] = {map.z[j * nx + i], map.z[j * nx + i + 1], map.z[(j + 1) * nx + i + 1],
                                     map.z[(j + 1) * nx + i]};
                const double px[4] = {map.x[i], map.x[i + 1], map.x[i + 1], map.x[i]};
                const double py[4] = {map.y[j], map.y[j], map.y[j + 1], map.y[j + 1]};
                if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]) || !std::isfinite(c[3])) continue;
                std::vector<std::pair<double, double>> cuts;
                for (int e = 0; e < 4; ++e) {
                    const int a = e, b = (e + 1) % 4;
                    if ((c[a] < level) != (c[b] < level)) {
                        const double t = (level - c[a]) / (c[b] - c[a]);
                        cuts.emplace_back(px[a] + t * (px[b] - px[a]), py[a] + t * (py[b] - py[a]));
                    }
                }
                for (std::size_t k = 0; k + 1 < cuts.size(); k += 2)
                    d += fmt::format("M{:.2f},{:.2f} L{:.2f},{:.2f} ", f.px(cuts[k].first), f.py(cuts[k].second),
                                     f.px(cuts[k + 1].first), f.py(cuts[k + 1].second));
            }
        }
        if (!d.empty()) svg += fmt::format(R"(<path class="contour" data-level="{}" d="{}"/>)" "\n", number(level), d);
    }
    svg += "</g>\n";
    axes(svg, f, map.x_label, map.y_label, /*opaque_background=*/false);
    // Colour bar.
    const double bx = left + f.width + 24, bw = 18;
    svg += "<g class=\"colorbar\">\n";
    for (int k = 0; k < 100; ++k) {
        const double t0 = k / 100.0;
        svg += fmt::format(R"(<rect x="{:.1f}" y="{:.2f}" width="{:.1f}" height="{:.2f}" fill="{}"/>)", bx,
                           top + f.height * (1 - t0 - 0.01), bw, f.height * 0.0101, ramp(t0 + 0.005));
    }
    svg += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="none" stroke="#444"/>)" "\n", bx,
                       top, bw, f.height);
    for (const double t : nice_ticks(z0, z1, 6)) {
        const double y = top + f.height * (1 - (t - z0) / (z1 - z0));
        svg += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="#444"/><text x="{:.1f}" y="{:.1f}" font-size="11">{}</text>)" "\n",
                           bx + bw, y, bx + bw + 4, y, bx + bw + 6, y + 4, number(t));
    }
    svg += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="12">{}</text>)" "\n", bx - 4, top - 8, escape(map.z_label));
    svg += "</g>\n</svg>\n";
    return svg;
}

} // namespace svgplot
