// SPDX-License-Identifier: MIT
// The compiled engine's specialised paths (piecewise-linear defuzzifier from precomputed vertices
// for centroid, bisector and the maxima; flat rules; Takagi-Sugeno sums) against the general defuzzifier on the same activated terms,
// on the rule files of the repository and the piecewise-linear engines of the fuzzylite corpus.
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/io/load_any.hpp>
#include <fuzzy/load.hpp>

#include "compile/compiled_data.hpp"
#include "eval/defuzzify.hpp"
#include "support/corpus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <random>
#include <set>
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

TEST(FastPaths, PreparedCurvedOutputsMatchUnprepared) {
    // CompileOptions::prepare_curved_outputs: what the curved exact defuzzifier computes without
    // the degrees, prepared at compile time, gives the same outputs to the bit, except where the
    // smooth sums fold the prepared quadrature nodes: there the breakpoints are those of all the
    // output's terms, and the outputs agree within 1e-9 of the range (the error bound); and where
    // Bells of a whole 2·slope take their prepared antiderivatives, within 1e-12 of the range.
    const auto corpus = test::corpus_dir("fuzzylite");
    if (!std::filesystem::exists(corpus)) GTEST_SKIP() << "corpus not found: " << corpus;
    const auto same_bits = [](double a, double b) {
        return (std::isnan(a) && std::isnan(b)) || std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
    };
    std::set<std::string> with_nodes, with_bell_table;
    int prepared_outputs = 0;
    for (const auto& path : test::corpus_files("fuzzylite")) {
        const std::string name = std::filesystem::relative(path, corpus).string();
        SourceManager sources;
        DiagnosticBag diags;
        const SourceFile* source = sources.load(path.string());
        ASSERT_NE(source, nullptr) << name;
        LoadOptions options;
        options.dialect = model::Dialect::fuzzylite;
        options.lint = false;
        auto library = load_model(*source, diags, options);
        if (!library || library->engines.empty()) continue;
        const model::Engine& model = library->engines.front();
        CompileOptions on, off;
        off.prepare_curved_outputs = false;
        const CompiledEngine fast = compile(model, on), slow = compile(model, off);
        std::vector<double> tolerance(fast.output_count(), -1.0); // < 0: the same bits
        bool any = false;
        for (std::size_t o = 0; o < fast.output_count(); ++o) {
            const auto& out = fast.data().outputs[o];
            EXPECT_TRUE(slow.data().outputs[o].curved.own.empty()) << name;
            if (out.curved.own.empty()) continue;
            any = true;
            ++prepared_outputs;
            if (!out.curved.sums_mu.empty()) {
                with_nodes.insert(name);
                tolerance[o] = 1e-9 * (out.high - out.low);
            } else if (out.curved.bell_power != 0) {
                // the Bells' prepared antiderivatives interpolate the partial fractions to 1e-12
                with_bell_table.insert(name);
                tolerance[o] = 1e-12 * (out.high - out.low);
            }
        }
        if (!any) continue;
        Workspace ws_fast(fast), ws_slow(slow);
        std::mt19937_64 random(11);
        std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
        for (int trial = 0; trial < 2000; ++trial) {
            for (std::size_t i = 0; i < in.size(); ++i) {
                const auto& var = model.variable(model.inputs[i]);
                const double lo = std::isfinite(var.range_low) ? var.range_low : -10.0;
                const double hi = std::isfinite(var.range_high) ? var.range_high : 10.0;
                in[i] = std::uniform_real_distribution<double>(lo, hi)(random);
            }
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(slow, in, out_slow, ws_slow);
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                const double a = out_fast[o], b = out_slow[o];
                if (tolerance[o] < 0.0) {
                    EXPECT_TRUE(same_bits(a, b)) << name << " output " << o << " trial " << trial << ": " << a << " vs " << b;
                } else {
                    EXPECT_TRUE(same_bits(a, b) || std::abs(a - b) <= tolerance[o])
                        << name << " output " << o << " trial " << trial << ": " << a << " vs " << b;
                }
            }
        }
    }
    EXPECT_GE(prepared_outputs, 9); // the curved Mamdani outputs of the corpus
    // The outputs whose smooth sums fold prepared nodes: sums without a clip (PROD, EPROD, HPROD)
    const std::set<std::string> expected{"mamdani/octave/investment_portfolio.fcl"};
    EXPECT_EQ(with_nodes, expected);
    // The outputs with Bells of a whole 2·slope under MAX
    const std::set<std::string> bells{"mamdani/AllTerms.fcl", "mamdani/matlab/mam21.fcl", "mamdani/matlab/mam22.fcl"};
    EXPECT_EQ(with_bell_table, bells);
}

/// The engine of the review's case: an input term of height 2 (t4) feeding EPROD/ESUM.
void load_height_two(model::Engine& engine) {
    const std::string fll = R"(Engine: e15
InputVariable: x0
  range: -1.000 1.000
  term: t0 Triangle -0.9662386915840475 -0.5 -0.5
  term: t1 Triangle -0.5 -0.5 -0.0
  term: t2 Triangle -0.0 -0.0 0.5
  term: t3 Triangle -0.0 -0.0 0.5537775585587916
  term: t4 Triangle -1.0 -0.0 0.5 2.0
  term: t5 Triangle -0.0 0.5 0.5
OutputVariable: y0
  range: -1.000 1.000
  aggregation: EinsteinSum
  defuzzifier: Centroid
  default: nan
  term: c0 Triangle -0.7914676874091315 -0.4914676874091315 -0.1914676874091315
  term: c1 Triangle 0.5454872237339827 0.8454872237339828 1.1454872237339828
  term: c2 Sigmoid -0.0766595868285822 -10.0
  term: c3 Triangle -0.6306389366951219 -0.3306389366951219 -0.03063893669512191
RuleBlock: rb
  conjunction: Minimum
  disjunction: Maximum
  implication: EinsteinProduct
  rule: if x0 is t4 then y0 is very c2
  rule: if x0 is not t2 then y0 is c2
  rule: if x0 is any t3 then y0 is c2
)";
    SourceManager sources;
    DiagnosticBag diags;
    const SourceFile& file = sources.add("height2.fll", fll);
    LoadOptions options;
    options.dialect = model::Dialect::fuzzylite;
    options.lint = false;
    auto library = io::load_any(file, diags, io::Format::fll, options);
    ASSERT_TRUE(library && !library->engines.empty()) << render_json(diags.diagnostics(), sources);
    engine = library->engines.front();
}


/// load_height_two's engine evaluated exactly and sampled at `resolution` midpoints, at each x:
/// check(x, exact value, sampled value).
template <typename Check>
void evaluate_height_two(std::uint32_t resolution, std::initializer_list<double> xs, Check check) {
    model::Engine model_engine;
    ASSERT_NO_FATAL_FAILURE(load_height_two(model_engine));
    model::Engine sampled_model = model_engine;
    for (auto& v : sampled_model.variables) v.resolution = resolution;
    const CompiledEngine exact = compile(model_engine), sampled = compile(sampled_model);
    Workspace ws_exact(exact), ws_sampled(sampled);
    for (const double x : xs) {
        const double in[] = {x};
        double a[1], b[1];
        evaluate(exact, in, a, ws_exact);
        evaluate(sampled, in, b, ws_sampled);
        check(x, a[0], b[0]);
    }
}
} // namespace

// Found in review: an input term of height 2 gives a degree of 2, and Einstein's product
// ab / (1 + (1 − a)(1 − b)) of 2 and μ has its pole where μ = 0, inside the range. The smooth sums
// integrated it and, from the prepared nodes, answered −1.03 on the range [−1, 1]. Such terms
// now go to the general method (inside the range, prepared or not the same within 1e-9).
TEST(FastPaths, EinsteinProductOfADegreeAboveOneStaysInRange) {
    model::Engine model_engine;
    ASSERT_NO_FATAL_FAILURE(load_height_two(model_engine));
    CompileOptions off;
    off.prepare_curved_outputs = false;
    const CompiledEngine on_engine = compile(model_engine), off_engine = compile(model_engine, off);
    Workspace ws_on(on_engine), ws_off(off_engine);
    int compared = 0;
    for (const double x : {-0.18006693468278967, -0.5, -0.1, 0.1, 0.3}) {
        const double in[] = {x};
        double a[1], b[1];
        evaluate(on_engine, in, a, ws_on);
        evaluate(off_engine, in, b, ws_off);
        ASSERT_EQ(std::isnan(a[0]), std::isnan(b[0])) << "x = " << x;
        if (std::isnan(a[0])) continue;
        EXPECT_NEAR(a[0], b[0], 2e-9) << "x = " << x; // 1e-9 of the range
        EXPECT_GE(a[0], -1.0) << "x = " << x;
        EXPECT_LE(a[0], 1.0) << "x = " << x;
        ++compared;
    }
    EXPECT_GT(compared, 0);
}

// The same engine where its aggregate is integrable: "very" squares the degree of t4 (height 2),
// which stays in (1, 2) for x in (−0.5, −0.29), and there EPROD(d, v) = dv/((2 − d) + (d − 1)v) has
// no pole for v ≥ 0. The general method (which such degrees take) must then agree with a fine
// sampling (fuzzylite's midpoint rule at 400 000 points, error O(1/N²)). Beyond, at degrees above 2
// (x = −0.25, −0.18, −0.1: 2.25, 2.69, 3.24), the pole at v = (d − 2)/(d − 1) lies inside the
// range: the aggregate is not integrable, so no reference exists (the midpoint rule at 2·10⁵ and
// 2·10⁶ points gives −0.56 and −0.59 at x = −0.18, −0.53 and −0.92 at x = −0.1).
TEST(FastPaths, EinsteinProductOfADegreeBetweenOneAndTwoMatchesSampling) {
    evaluate_height_two(400000, {-0.45, -0.4, -0.35, -0.3}, [](double x, double exact, double sampled) {
        EXPECT_NEAR(exact, sampled, 1e-9) << "x = " << x; // the midpoint rule's error is about 1e-12
    });
}

// Where the degree reaches 2 or more the aggregate has no integral (above), so exact evaluation
// answers the output's DEFAULT (NaN here) instead of whatever its panels gave (−0.44 at
// x = −0.18, NaN at −0.25; at x = 0.1 "very" takes t4's 1.6 to 2.56 too); below 2 it still
// answers. Sampling, fuzzylite's way, is unchanged: it gives its own arbitrary but finite numbers
// there, as fuzzylite does.
TEST(FastPaths, EinsteinProductOfADegreeOfTwoOrMoreTakesTheDefault) {
    evaluate_height_two(100, {-0.25, -0.18006693468278967, -0.1}, [](double x, double exact, double sampled) {
        EXPECT_TRUE(std::isnan(exact)) << "x = " << x << ": " << exact;
        EXPECT_TRUE(std::isfinite(sampled)) << "x = " << x << ": " << sampled;
    });
    evaluate_height_two(100, {-0.45, -0.3, 0.3, 0.45}, [](double x, double exact, double) {
        EXPECT_TRUE(std::isfinite(exact)) << "x = " << x;
    });
}
