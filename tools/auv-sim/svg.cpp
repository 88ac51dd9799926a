// SPDX-License-Identifier: MIT
#include "svg.hpp"

#include "svgplot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace auv_sim::svg {

namespace {

using svgplot::escape;

std::string format_tick(double v, double step) {
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    if (std::abs(v) < step * 1e-9) v = 0.0;
    return fmt::format("{:.{}f}", v, decimals);
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    void finish(bool pad) {
        if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
        if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
        if (pad) {
            const double m = 0.05 * (hi - lo);
            lo -= m;
            hi += m;
        }
    }
};

} // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
    std::vector<double> ticks;
    if (!(hi > lo)) return ticks;
    const double raw = (hi - lo) / std::max(target, 2);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        step = f * mag;
        if (step >= raw) break;
    }
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) ticks.push_back(t);
    return ticks;
}

std::string render(const std::vector<Panel>& panels, const Layout& layout) {
    const double left = 78, right = 24, top = 40, bottom = 52;
    const double W = layout.width, H = layout.panel_height;
    std::string out = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
        "font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\">\n"
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
        W, H * static_cast<double>(panels.size()));

    for (std::size_t k = 0; k < panels.size(); ++k) {
        const Panel& panel = panels[k];
        const double y0 = H * static_cast<double>(k);
        const double px0 = left, px1 = W - right, py0 = y0 + top, py1 = y0 + H - bottom;

        Range xr, yr;
        for (const Series& s : panel.series) {
            for (double v : s.x) xr.add(v);
            for (double v : s.y) yr.add(v);
        }
        for (const Guide& g : panel.guides) yr.add(g.y);
        xr.finish(false);
        yr.finish(true);
        if (panel.x_range) xr.lo = panel.x_range->first, xr.hi = panel.x_range->second;
        if (panel.y_range) yr.lo = panel.y_range->first, yr.hi = panel.y_range->second;

        const auto X = [&](double v) { return px0 + (v - xr.lo) / (xr.hi - xr.lo) * (px1 - px0); };
        const auto Y = [&](double v) {
            const double f = (v - yr.lo) / (yr.hi - yr.lo);
            return panel.y_down ? py0 + f * (py1 - py0) : py1 - f * (py1 - py0);
        };

        out += fmt::format("<clipPath id=\"clip{}\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/></clipPath>\n",
                           k, px0, py0, px1 - px0, py1 - py0);
        out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"15\" font-weight=\"bold\">{}</text>\n", px0, y0 + 24,
                           escape(panel.title));

        // Grid and ticks.
        for (double t : nice_ticks(xr.lo, xr.hi, 10)) {
            const double x = X(t);
            const std::vector<double> xt = nice_ticks(xr.lo, xr.hi, 10);
            const double step = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
            out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#e6e6e6\"/>\n", x, py0, py1);
            out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"black\"/>\n", x, py1, py1 + 5);
            out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", x, py1 + 19, format_tick(t, step));
        }
        const std::vector<double> yt = nice_ticks(yr.lo, yr.hi, 7);
        const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
        for (double t : yt) {
            const double y = Y(t);
            out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#e6e6e6\"/>\n", px0, y, px1);
            out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\"/>\n", px0 - 5, y, px0);
            out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", px0 - 8, y + 4, format_tick(t, ystep));
        }

        // Data.
        out += fmt::format("<g clip-path=\"url(#clip{})\">\n", k);
        for (const Series& s : panel.series) {
            const std::size_t n = std::min(s.x.size(), s.y.size());
            const std::size_t stride = std::max<std::size_t>(1, n / 4000);
            std::vector<std::string> runs;
            std::string current;
            std::pair<double, double> first{0, 0}, last{0, 0};
            std::vector<std::size_t> indices;
            for (std::size_t i = 0; i < n; i += stride) indices.push_back(i);
            if (n > 0 && indices.back() != n - 1) indices.push_back(n - 1);
            for (const std::size_t i : indices) {
                if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
                    if (!current.empty()) runs.push_back(current);
                    current.clear();
                } else {
                    const double x = X(s.x[i]), y = Y(s.y[i]);
                    if (current.empty()) first = {x, y};
                    current += fmt::format("{:.1f},{:.1f} ", x, y);
                    last = {x, y};
                }
            }
            if (!current.empty()) runs.push_back(current);
            if (s.fill_to_edge && !runs.empty()) {
                std::string poly;
                for (const std::string& r : runs) poly += r;
                out += fmt::format("<polygon points=\"{:.1f},{:.1f} {}{:.1f},{:.1f}\" fill=\"{}\" stroke=\"none\"/>\n", first.first,
                                   py1 + 1, poly, last.first, py1 + 1, s.fill);
            }
            for (const std::string& r : runs) {
                out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{} stroke-linejoin=\"round\"/>\n",
                                   r, s.color, s.width, s.dash.empty() ? "" : fmt::format(" stroke-dasharray=\"{}\"", s.dash));
            }
        }
        for (const Guide& g : panel.guides) {
            out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{2:.1f}\" x2=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"{3}\" stroke-dasharray=\"{4}\"/>\n",
                               px0, px1, Y(g.y), g.color, g.dash);
        }
        out += "</g>\n";

        // Frame and axis labels.
        out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"black\"/>\n", px0, py0,
                           px1 - px0, py1 - py0);
        out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", 0.5 * (px0 + px1), py1 + 40,
                           escape(panel.x_label));
        out += fmt::format("<text transform=\"translate({:.1f},{:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n", 20.0,
                           0.5 * (py0 + py1), escape(panel.y_label));

        // Legend (top right, inside the plot).
        double lx = px1 - 12, ly = py0 + 12;
        std::size_t items = 0;
        std::size_t longest = 0;
        for (const Series& s : panel.series)
            if (!s.label.empty()) ++items, longest = std::max(longest, s.label.size());
        for (const Guide& g : panel.guides)
            if (!g.label.empty()) ++items, longest = std::max(longest, g.label.size());
        if (items > 0) {
            const double box_w = 44 + 7.2 * static_cast<double>(longest);
            const double box_h = 8 + 18 * static_cast<double>(items);
            lx -= box_w;
            out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"/>\n",
                               lx, ly, box_w, box_h);
            double row = ly + 17;
            const auto entry = [&](const std::string& label, const std::string& color, const std::string& dash, double width) {
                out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"{}\"{}/>\n", lx + 8,
                                   row - 4, lx + 36, row - 4, color, std::max(width, 2.0),
                                   dash.empty() ? "" : fmt::format(" stroke-dasharray=\"{}\"", dash));
                out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx + 42, row, escape(label));
                row += 18;
            };
            for (const Series& s : panel.series)
                if (!s.label.empty()) entry(s.label, s.color, s.dash, s.width);
            for (const Guide& g : panel.guides)
                if (!g.label.empty()) entry(g.label, g.color, g.dash, 1.0);
        }
    }
    out += "</svg>\n";
    return out;
}

} // namespace auv_sim::svg
