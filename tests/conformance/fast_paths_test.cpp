// SPDX-License-Identifier: MIT
// The compiled engine's specialised paths (piecewise-linear defuzzifier from precomputed vertices
// for centroid, bisector and the maxima; flat rules; Takagi-Sugeno sums) against the general defuzzifier on the same activated terms,
// on the rule files of the repository and the piecewise-linear engines of the fuzzylite corpus.
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/load.hpp>

#include "compile/compiled_data.hpp"
#include "eval/defuzzify.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace fuzzy;

namespace {

struct Case {
    std::string path;
    model::Dialect dialect;
    bool expect_piecewise_linear;
};

std::vector<Case> cases() {
    const std::string src = FUZZY_SOURCE_DIR, corpus = std::string(FUZZY_SHARED_DIR) + "/corpus/fuzzylite/";
    return {
        {src + "/rules/auv/pitch.fcl", model::Dialect::iec, true},
        {src + "/rules/tipper.fcl", model::Dialect::iec, true},
        {corpus + "mamdani/SimpleDimmer.fcl", model::Dialect::fuzzylite, true},
        {corpus + "mamdani/ObstacleAvoidance.fcl", model::Dialect::fuzzylite, true},
        {corpus + "mamdani/matlab/tipper.fcl", model::Dialect::fuzzylite, true},
        {corpus + "mamdani/matlab/tipper1.fcl", model::Dialect::fuzzylite, true},
        {corpus + "mamdani/matlab/shower.fcl", model::Dialect::fuzzylite, true},
        {corpus + "mamdani/matlab/tank.fcl", model::Dialect::fuzzylite, true},
        {corpus + "mamdani/matlab/tank2.fcl", model::Dialect::fuzzylite, true},
        {corpus + "mamdani/Laundry.fcl", model::Dialect::fuzzylite, true}, // mean of maximum
        {corpus + "hybrid/tipper.fcl", model::Dialect::fuzzylite, false},
        {corpus + "hybrid/ObstacleAvoidance.fcl", model::Dialect::fuzzylite, false},
    };
}

TEST(FastPaths, PiecewiseLinearOutputsMatchTheGeneralDefuzzifier) {
    for (const Case& c : cases()) {
        if (!std::filesystem::exists(c.path)) {
            GTEST_SKIP() << "corpus not found: " << c.path;
        }
        SourceManager sources;
        DiagnosticBag diags;
        LoadOptions options;
        options.dialect = c.dialect;
        auto engine = load_file(c.path, sources, diags, options);
        ASSERT_TRUE(engine.has_value()) << c.path;
        const auto& d = engine->data();
        bool any_pl = false;
        for (const auto& out : d.outputs) any_pl = any_pl || out.piecewise_linear;
        if (c.expect_piecewise_linear) {
            EXPECT_TRUE(any_pl) << c.path;
        }

        Workspace ws(*engine);
        std::mt19937_64 random(42);
        std::vector<double> in(engine->input_count()), out(engine->output_count());
        int compared = 0;
        for (int trial = 0; trial < 400; ++trial) {
            for (std::size_t i = 0; i < in.size(); ++i) {
                const auto& var = d.model.variable(d.model.inputs[i]);
                in[i] = std::uniform_real_distribution<double>(var.range_low, var.range_high)(random);
            }
            evaluate(*engine, in, out, ws);
            for (std::size_t o = 0; o < d.outputs.size(); ++o) {
                const auto& co = d.outputs[o];
                if (!co.piecewise_linear) continue;
                const auto& var = d.model.variable(co.variable);
                std::vector<eval::Activated> terms;
                for (const auto& a : activated_terms(*engine, ws, o)) {
                    const auto& t = var.terms[model::index(a.term)];
                    terms.push_back({&t.shape, t.height, a.degree});
                }
                eval::Aggregation agg;
                agg.activation = co.activation;
                agg.accumulation = co.accumulation;
                agg.low = co.low;
                agg.high = co.high;
                agg.fast_paths = false;
                std::vector<double> scratch(eval::scratch_size(terms));
                double general = eval::defuzzify(co.defuzzifier, terms, agg, scratch);
                if (std::isnan(general)) continue; // the output's DEFAULT applies either way
                if (co.lock_range) general = std::clamp(general, co.low, co.high);
                const double scale = std::max({std::abs(co.low), std::abs(co.high), 1.0});
                EXPECT_NEAR(out[o], general, 1e-12 * scale) << c.path << " output " << o << " trial " << trial;
                ++compared;
            }
        }
        if (any_pl) {
            EXPECT_GT(compared, 100) << c.path;
        }
    }
}

} // namespace
