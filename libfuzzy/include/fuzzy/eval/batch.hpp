// SPDX-License-Identifier: MIT
#pragma once

// Batch evaluation over an Eigen matrix of inputs (rows = samples, columns = inputs in the
// engine's order). Header-only, so libfuzzy itself does not depend on Eigen; include this only
// where Eigen is available. Every row goes through the same evaluate() as the single-row path,
// so results are bit-identical to it, whatever the thread count.

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/workspace.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <stdexcept>
#include <thread>
#include <vector>

namespace fuzzy {

struct BatchOptions {
    /// Worker threads; 0 = std::thread::hardware_concurrency(), 1 = the calling thread only.
    unsigned threads = 1;
};

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Evaluates every row of `inputs` into the same row of `outputs` (resized to rows × outputs).
/// Throws std::invalid_argument when the column count is not the engine's input count.
/// Rows are independent: an output whose DEFAULT is NC starts from its DEFAULT on every row.
inline void evaluate_batch(const CompiledEngine& engine, const RowMatrix& inputs, RowMatrix& outputs,
                           const BatchOptions& options = {}) {
    if (static_cast<std::size_t>(inputs.cols()) != engine.input_count())
        throw std::invalid_argument("evaluate_batch: the input matrix needs one column per engine input");
    const Eigen::Index rows = inputs.rows();
    const auto n_out = static_cast<Eigen::Index>(engine.output_count());
    outputs.resize(rows, n_out);
    unsigned threads = options.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : options.threads;
    threads = static_cast<unsigned>(std::min<Eigen::Index>(threads, std::max<Eigen::Index>(rows, 1)));
    auto work = [&](Eigen::Index begin, Eigen::Index end) {
        Workspace ws(engine);
        for (Eigen::Index r = begin; r < end; ++r) {
            ws.reset();
            evaluate(engine, std::span<const double>(inputs.row(r).data(), engine.input_count()),
                     std::span<double>(outputs.row(r).data(), engine.output_count()), ws);
        }
    };
    if (threads <= 1) {
        work(0, rows);
        return;
    }
    std::vector<std::thread> pool;
    const Eigen::Index chunk = (rows + threads - 1) / threads;
    for (unsigned t = 0; t < threads; ++t) {
        const Eigen::Index begin = t * chunk, end = std::min(rows, begin + chunk);
        if (begin < end) pool.emplace_back(work, begin, end);
    }
    for (auto& t : pool) t.join();
}

} // namespace fuzzy
