// SPDX-License-Identifier: MIT
// Eight threads evaluating one CompiledEngine, each with its own Workspace, get the single-thread
// results bit for bit, for every rule file in rules/ (stateless engines: NC outputs depend on order).
#include "support/corpus.hpp"

#include <fuzzy/fuzzy.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

std::vector<fs::path> rule_files() { return fuzzy::test::files_under(fs::path(FUZZY_SOURCE_DIR) / "rules"); }

// Inputs spread over each input's range, beyond it, and the special values.
std::vector<std::vector<double>> input_rows(const CompiledEngine& engine, std::size_t count) {
    std::mt19937_64 random(12345);
    const model::Engine& model = engine.model();
    std::vector<std::vector<double>> rows(count, std::vector<double>(engine.input_count()));
    for (std::size_t i = 0; i < engine.input_count(); ++i) {
        const auto id = model.find_variable(engine.input_name(i));
        double low = 0, high = 1;
        if (id) {
            const model::Variable& v = model.variable(*id);
            if (std::isfinite(v.range_low) && std::isfinite(v.range_high) && v.range_low < v.range_high) {
                low = v.range_low;
                high = v.range_high;
            }
        }
        const double span = high - low;
        std::uniform_real_distribution<double> dist(low - 0.1 * span, high + 0.1 * span);
        for (std::size_t r = 0; r < count; ++r) {
            double x = dist(random);
            if (r % 97 == 13) x = std::numeric_limits<double>::quiet_NaN();
            if (r % 89 == 7) x = std::numeric_limits<double>::infinity();
            if (r % 83 == 5) x = -std::numeric_limits<double>::infinity();
            if (r % 79 == 3) x = low;
            if (r % 73 == 2) x = high;
            rows[r][i] = x;
        }
    }
    return rows;
}

void expect_threads_match(const CompiledEngine& engine, const std::string& label) {
    const auto rows = input_rows(engine, 500);
    const std::size_t n_out = engine.output_count();
    std::vector<double> expected(rows.size() * n_out);
    {
        Workspace ws(engine);
        for (std::size_t r = 0; r < rows.size(); ++r)
            evaluate(engine, rows[r], std::span<double>(expected.data() + r * n_out, n_out), ws);
    }
    std::atomic<long> mismatches{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t) {
        threads.emplace_back([&, t] {
            Workspace ws(engine);
            std::vector<double> out(n_out);
            for (int rep = 0; rep < 10; ++rep)
                for (std::size_t k = 0; k < rows.size(); ++k) {
                    // Each thread walks the rows from a different start, so threads interleave differently.
                    const std::size_t r = (k + static_cast<std::size_t>(t) * 61) % rows.size();
                    evaluate(engine, rows[r], out, ws);
                    if (std::memcmp(out.data(), expected.data() + r * n_out, n_out * sizeof(double)) != 0)
                        ++mismatches;
                }
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(mismatches.load(), 0) << label;
}

bool has_state(const CompiledEngine& engine) {
    for (const auto& v : engine.model().variables)
        if (v.kind == model::VariableKind::output && v.no_change) return true;
    return false;
}

} // namespace

TEST(Threads, EightThreadsBitForBitOnEveryRuleFile) {
    const auto files = rule_files();
    ASSERT_FALSE(files.empty());
    for (const auto& file : files) {
        SourceManager sources;
        DiagnosticBag diags;
        LoadOptions options;
        auto engine = load_file(file.string(), sources, diags, options);
        if (!engine) {
            // rules/ may hold files of other dialects; only report, the golden tests own them.
            ADD_FAILURE() << file << " does not load";
            continue;
        }
        if (has_state(*engine)) continue; // order-dependent by design
        expect_threads_match(*engine, file.string());
    }
}
