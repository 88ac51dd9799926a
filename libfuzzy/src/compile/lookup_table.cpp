// SPDX-License-Identifier: MIT
#include <fuzzy/compile/lookup_table.hpp>
#include <fuzzy/eval/evaluate.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fuzzy {

LookupTable::LookupTable(const CompiledEngine& engine, const LookupTableOptions& options)
    : points_(options.points_per_axis), outputs_(engine.output_count()) {
    const auto& model = engine.model();
    const std::size_t n = engine.input_count();
    if (points_ < 2) throw std::invalid_argument("lookup table: at least 2 points per axis");
    std::size_t cells = 1;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& var = model.variable(model.inputs[i]);
        if (!std::isfinite(var.range_low) || !std::isfinite(var.range_high) || var.range_high <= var.range_low)
            throw std::invalid_argument("lookup table: input '" + var.name + "' has no finite RANGE");
        low_.push_back(var.range_low);
        step_.push_back((var.range_high - var.range_low) / (points_ - 1));
        if (cells > options.max_values / points_) throw std::invalid_argument("lookup table: too many values");
        cells *= points_;
    }
    if (outputs_ != 0 && cells > options.max_values / outputs_) throw std::invalid_argument("lookup table: too many values");
    stride_.assign(n, 1);
    for (std::size_t i = n; i-- > 1;) stride_[i - 1] = stride_[i] * points_;
    values_.resize(cells * outputs_);
    Workspace ws(engine);
    std::vector<double> in(n), out(outputs_);
    for (std::size_t c = 0; c < cells; ++c) {
        for (std::size_t i = 0; i < n; ++i) in[i] = low_[i] + step_[i] * static_cast<double>((c / stride_[i]) % points_);
        ws.reset();
        fuzzy::evaluate(engine, in, out, ws);
        std::copy(out.begin(), out.end(), values_.begin() + static_cast<std::ptrdiff_t>(c * outputs_));
    }
    // Error: at the centre of every cell and the midpoint of every edge along each axis, where
    // interpolation is furthest from the grid points.
    max_error_.assign(outputs_, 0.0);
    std::vector<double> approx(outputs_);
    const std::size_t probes = n == 0 ? 0 : cells;
    for (std::size_t c = 0; c < probes; ++c) {
        bool last = false;
        for (std::size_t i = 0; i < n; ++i) last = last || (c / stride_[i]) % points_ == points_ - 1;
        if (last) continue;
        for (std::size_t axis = 0; axis <= n; ++axis) {
            for (std::size_t i = 0; i < n; ++i) {
                const double half = (axis == n || axis == i) ? 0.5 : 0.0;
                in[i] = low_[i] + step_[i] * (static_cast<double>((c / stride_[i]) % points_) + half);
            }
            ws.reset();
            fuzzy::evaluate(engine, in, out, ws);
            evaluate(in, approx);
            for (std::size_t o = 0; o < outputs_; ++o)
                if (std::isfinite(out[o]) && std::isfinite(approx[o]))
                    max_error_[o] = std::max(max_error_[o], std::abs(out[o] - approx[o]));
        }
    }
}

void LookupTable::evaluate(std::span<const double> inputs, std::span<double> outputs) const noexcept {
    const std::size_t n = low_.size();
    std::fill(outputs.begin(), outputs.end(), 0.0);
    // Cell origin and fractional position per axis (at most 16 inputs are tabulated in practice).
    constexpr std::size_t max_axes = 16;
    std::size_t base = 0;
    double frac[max_axes];
    for (std::size_t i = 0; i < n && i < max_axes; ++i) {
        double t = (inputs[i] - low_[i]) / step_[i];
        if (std::isnan(t)) t = 0;
        t = std::clamp(t, 0.0, static_cast<double>(points_ - 1));
        std::size_t k = static_cast<std::size_t>(t);
        if (k >= points_ - 1) k = points_ - 2;
        frac[i] = t - static_cast<double>(k);
        base += k * stride_[i];
    }
    for (std::size_t corner = 0; corner < (std::size_t{1} << n); ++corner) {
        double weight = 1.0;
        std::size_t index = base;
        for (std::size_t i = 0; i < n; ++i) {
            const bool upper = (corner >> i) & 1u;
            weight *= upper ? frac[i] : 1.0 - frac[i];
            if (upper) index += stride_[i];
        }
        if (weight == 0.0) continue;
        for (std::size_t o = 0; o < outputs_; ++o) outputs[o] += weight * values_[index * outputs_ + o];
    }
}

} // namespace fuzzy
