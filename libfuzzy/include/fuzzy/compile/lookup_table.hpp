// SPDX-License-Identifier: MIT
#pragma once

// Optional lookup-table compilation: trades memory for speed on low-dimensional engines. The
// engine's outputs are tabulated on a regular grid over the inputs' ranges and evaluated by
// multilinear interpolation; the table reports its maximum interpolation error against the exact
// engine, measured at every cell centre and edge midpoint.

#include <fuzzy/compile/compiled_engine.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fuzzy {

struct LookupTableOptions {
    std::uint32_t points_per_axis = 65;
    /// Refuse to build tables larger than this many values (inputs^points × outputs).
    std::size_t max_values = 1u << 26;
};

class LookupTable {
public:
    /// Tabulates `engine`. Inputs without a finite RANGE are refused (std::invalid_argument), as
    /// are tables larger than options.max_values.
    LookupTable(const CompiledEngine& engine, const LookupTableOptions& options = {});

    [[nodiscard]] std::size_t input_count() const noexcept { return low_.size(); }
    [[nodiscard]] std::size_t output_count() const noexcept { return outputs_; }
    [[nodiscard]] std::size_t memory_bytes() const noexcept { return values_.size() * sizeof(double); }
    /// Largest |table − exact| per output, as measured when the table was built.
    [[nodiscard]] const std::vector<double>& max_error() const noexcept { return max_error_; }

    /// Multilinear interpolation; inputs are clamped to the ranges. noexcept, allocation-free.
    /// NaN appears where the engine gives NaN at a grid point of the cell.
    void evaluate(std::span<const double> inputs, std::span<double> outputs) const noexcept;

private:
    std::vector<double> low_, step_;
    std::vector<std::size_t> stride_;
    std::uint32_t points_ = 0;
    std::size_t outputs_ = 0;
    std::vector<double> values_; ///< grid point × output, row-major over the inputs
    std::vector<double> max_error_;
};

} // namespace fuzzy
