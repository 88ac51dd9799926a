// SPDX-License-Identifier: MIT
// End-to-end tests of the compiled evaluator: FCL text → parse → check → compile → evaluate.
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/load.hpp>

#include "compile/compiled_data.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <initializer_list>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace fuzzy;

// Counts heap allocations, to prove evaluate() makes none.
namespace {
std::atomic<long> allocations{0};
}
void* operator new(std::size_t n) {
    ++allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's buffer): it must come from the malloc that the
// operator delete above frees into (a sanitizer's own would report a mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    ++allocations;
    return std::malloc(n ? n : 1);
}
// GCC 12 takes the pointers these receive for the library's operator new, not the replacements
// above, and warns that free() does not match it (-Wmismatched-new-delete); they do match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace {

CompiledEngine load(const std::string& text, model::Dialect dialect = model::Dialect::iec, std::uint32_t resolution = 0) {
    SourceManager sources;
    DiagnosticBag diags;
    LoadOptions options;
    options.dialect = dialect;
    options.resolution = resolution;
    auto engine = load_string(text, "test.fcl", sources, diags, options);
    if (!engine) {
        std::ostringstream s;
        render_text(s, diags.diagnostics(), sources);
        throw std::runtime_error(s.str());
    }
    return std::move(*engine);
}

std::vector<double> run(const CompiledEngine& engine, std::vector<double> in) {
    Workspace ws(engine);
    std::vector<double> out(engine.output_count());
    evaluate(engine, in, out, ws);
    return out;
}

const char* tipper = R"(
FUNCTION_BLOCK tipper
VAR_INPUT service : REAL; food : REAL; END_VAR
VAR_OUTPUT tip : REAL; END_VAR
FUZZIFY service
  RANGE := (0 .. 10);
  TERM poor := (0, 1) (4, 0);
  TERM good := (1, 0) (4, 1) (6, 1) (9, 0);
  TERM excellent := (6, 0) (9, 1);
END_FUZZIFY
FUZZIFY food
  RANGE := (0 .. 10);
  TERM rancid := (0, 1) (1, 1) (3, 0);
  TERM delicious := (7, 0) (9, 1);
END_FUZZIFY
DEFUZZIFY tip
  RANGE := (0 .. 30);
  TERM cheap := (0, 0) (5, 1) (10, 0);
  TERM average := (10, 0) (15, 1) (20, 0);
  TERM generous := (20, 0) (25, 1) (30, 0);
  METHOD : COG;
  DEFAULT := 0;
END_DEFUZZIFY
RULEBLOCK No1
  AND : MIN; OR : MAX; ACT : MIN; ACCU : MAX;
  RULE 1 : IF service IS poor OR food IS rancid THEN tip IS cheap;
  RULE 2 : IF service IS good THEN tip IS average;
  RULE 3 : IF service IS excellent AND food IS delicious THEN tip IS generous;
END_RULEBLOCK
END_FUNCTION_BLOCK
)";

} // namespace

TEST(Engine, TipperExactCentroid) {
    const auto engine = load(tipper);
    EXPECT_NEAR(run(engine, {3, 7})[0], 11.7015706806, 1e-9);
}

TEST(Engine, TipperFuzzyliteSampling) {
    // fuzzylite 6.0 at its default 100 midpoint samples prints 11.7021031208 (anchors §4.3).
    const auto engine = load(tipper, model::Dialect::iec, 100);
    EXPECT_NEAR(run(engine, {3, 7})[0], 11.7021031208, 1e-9);
}

TEST(Engine, NoRuleFiresGivesDefault) {
    const auto engine = load(tipper);
    // service = 10 is 'excellent' only; food = 5 is neither: rule 3 needs delicious, so nothing fires.
    EXPECT_EQ(run(engine, {10, 5})[0], 0.0);
}

TEST(Engine, NanInputNeverCrashes) {
    const auto engine = load(tipper);
    const auto out = run(engine, {std::nan(""), std::nan("")});
    EXPECT_EQ(out[0], 0.0); // nothing can fire: the DEFAULT
    const auto partly = run(engine, {std::nan(""), 0.0});
    EXPECT_TRUE(std::isfinite(partly[0]));
}

namespace {

// Heap allocations made by 1000 evaluations after a first one, the inputs of evaluation i set
// by fill(i, inputs).
template <class Fill>
long allocations_in_evaluations(const CompiledEngine& engine, Fill fill) {
    Workspace ws(engine);
    std::vector<double> in(engine.input_count(), 0.5), out(engine.output_count());
    evaluate(engine, in, out, ws);
    const long before = allocations.load();
    for (int i = 0; i < 1000; ++i) {
        fill(i, in);
        evaluate(engine, in, out, ws);
    }
    return allocations.load() - before;
}

CompiledEngine load_rules(const std::string& relative, const CompileOptions& options = {}) {
    SourceManager sources;
    DiagnosticBag diags;
    auto loaded = load_file(std::string(FUZZY_SOURCE_DIR) + "/" + relative, sources, diags);
    EXPECT_TRUE(loaded.has_value()) << relative;
    return compile(loaded->model(), options);
}

// The pitch controller's rows: now and then a NaN input that sends an evaluation to the general
// path and back, and inputs on the breaks of the rule-table intervals.
void pitch_row(int i, std::vector<double>& in) {
    in[0] = (i % 91) - 45.0 + (i % 3 == 0 ? 0.0 : 0.37);
    in[1] = i % 100 == 0 ? std::nan("") : ((i * 7) % 61) - 30.0;
}

} // namespace

TEST(Engine, EvaluateAllocatesNothing) {
    const auto engine = load(tipper);
    EXPECT_EQ(allocations_in_evaluations(engine, [](int i, std::vector<double>& in) {
                  in[0] = i % 11;
                  in[1] = (i * 7) % 11;
              }),
              0);
}

TEST(Engine, SparseEvaluateAllocatesNothing) {
    // The sparse evaluator (docs/architecture.md); the rule-table evaluator would be taken first.
    CompileOptions options;
    options.rule_table_evaluation = CompileOptions::RuleTable::never;
    const auto engine = load_rules("rules/auv/pitch_paper.fcl", options);
    ASSERT_TRUE(engine.data().sparse);
    EXPECT_EQ(allocations_in_evaluations(engine, pitch_row), 0);
}

TEST(Engine, RuleTableEvaluateAllocatesNothing) {
    // The rule-table evaluator (docs/architecture.md).
    const auto engine = load_rules("rules/auv/pitch_paper.fcl");
    ASSERT_TRUE(engine.data().table);
    EXPECT_EQ(allocations_in_evaluations(engine, pitch_row), 0);
}

// The inputs of expect_corpus_allocates_nothing unless a test gives its own: spread over 0..10.
void corpus_row(int i, std::vector<double>& in) {
    for (std::size_t k = 0; k < in.size(); ++k) in[k] = ((i * (3 + 2 * static_cast<int>(k))) % 41) / 4.0;
}

// No allocations in the evaluations of corpus files (fuzzylite dialect, relative to the
// fuzzylite corpus) for which takes(engine) holds (the path under test), on the rows fill writes.
template <typename Takes, typename Fill = decltype(&corpus_row)>
void expect_corpus_allocates_nothing(std::initializer_list<const char*> files, Takes takes, Fill fill = &corpus_row) {
    const std::string corpus = std::string(FUZZY_SHARED_DIR) + "/corpus/fuzzylite/";
    if (!std::filesystem::exists(corpus)) GTEST_SKIP() << "corpus not found: " << corpus;
    for (const char* file : files) {
        SourceManager sources;
        DiagnosticBag diags;
        LoadOptions options;
        options.dialect = model::Dialect::fuzzylite;
        const auto engine = load_file(corpus + file, sources, diags, options);
        ASSERT_TRUE(engine.has_value()) << file;
        ASSERT_TRUE(takes(*engine)) << file;
        EXPECT_EQ(allocations_in_evaluations(*engine, fill), 0) << file;
    }
}

TEST(Engine, PreparedCurvedEvaluateAllocatesNothing) {
    // Curved Mamdani outputs with what compile() prepared (eval::prepare_curved): the envelope
    // method (AllTerms) and the smooth sums on prepared nodes (investment_portfolio).
    expect_corpus_allocates_nothing({"mamdani/AllTerms.fcl", "mamdani/octave/investment_portfolio.fcl"},
                                    [](const CompiledEngine& e) { return !e.data().outputs[0].curved.own.empty(); });
}

TEST(Engine, PartitionCentroidEvaluateAllocatesNothing) {
    // The partition centroid (CompileOptions::partition_centroid) on the rule-table path with
    // Gaussian inputs computed from their parameters (tank) and on the general path with flat
    // OR : ASUM rules and a Takagi-Sugeno output beside (hybrid/tipper).
    expect_corpus_allocates_nothing({"mamdani/matlab/tank.fcl", "hybrid/tipper.fcl"},
                                    [](const CompiledEngine& e) { return e.data().outputs[0].pl_partition; });
}

TEST(Engine, WeightedInverseEvaluateAllocatesNothing) {
    // The weighted evaluator's inverse form (CompiledData::weighted_inverse): Tsukamoto rules of
    // plain conclusions, with now and then a NaN input that sends an evaluation to the general path.
    expect_corpus_allocates_nothing(
        {"tsukamoto/tsukamoto.fcl"}, [](const CompiledEngine& e) { return e.data().weighted_inverse; },
        [](int i, std::vector<double>& in) {
            in[0] = (i % 41) / 2.0 - 10.0;
            if (i % 100 == 0) in[0] = std::nan("");
        });
}

TEST(Engine, SmallTakagiSugenoEvaluateAllocatesNothing) {
    // The small Takagi-Sugeno evaluator (docs/architecture.md), with now and then a NaN input that
    // sends an evaluation to the general path and back.
    const auto engine = load_rules("rules/auv/arbiter.fcl");
    ASSERT_TRUE(engine.data().small_ts);
    EXPECT_EQ(allocations_in_evaluations(engine, [](int i, std::vector<double>& in) {
                  for (std::size_t k = 0; k < in.size(); ++k) in[k] = ((i * (3 + 2 * static_cast<int>(k))) % 23) / 11.0 - 0.5;
                  if (i % 100 == 0) in[0] = std::nan("");
              }),
              0);
}

TEST(Engine, WeightedEvaluateAllocatesNothing) {
    // The weighted evaluator (docs/architecture.md): Takagi-Sugeno and Tsukamoto outputs, hedges,
    // EPROD, Function terms (one reading another output), with now and then a NaN input that
    // sends an evaluation to the general path and back.
    const auto engine = load(R"(
FUNCTION_BLOCK weighted
VAR_INPUT u : REAL; v : REAL; END_VAR
VAR_OUTPUT z : REAL; t : REAL; f : REAL; g : REAL; END_VAR
FUZZIFY u
  RANGE := (0.000 .. 10.000);
  TERM low := Triangle 0.000 0.000 10.000;
  TERM high := Triangle 0.000 10.000 10.000;
END_FUZZIFY
FUZZIFY v
  RANGE := (0.000 .. 10.000);
  TERM low := Gaussian 0.000 4.000;
  TERM high := Gaussian 10.000 4.000;
END_FUZZIFY
DEFUZZIFY z
  RANGE := (0.000 .. 20.000);
  TERM small := 5.000;
  TERM big := Linear 1.000 1.000 0.000;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
DEFUZZIFY t
  RANGE := (0.000 .. 1.000);
  TERM up := Sigmoid 0.500 20.000;
  TERM down := ZShape 0.200 0.800;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
DEFUZZIFY f
  RANGE := (-1.000 .. 1.000);
  TERM sine := Function sin(u) * v;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
DEFUZZIFY g
  RANGE := (-100.000 .. 100.000);
  TERM diff := Function z - f;
  METHOD : COGSS;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK
  AND : EPROD;
  RULE 1 : if u is very low and v is low then z is small and t is extremely up and f is sine
  RULE 2 : if u is high and v is somewhat high then z is big and t is down and g is diff
  RULE 3 : if u is any then f is sine
END_RULEBLOCK
END_FUNCTION_BLOCK
)", model::Dialect::fuzzylite);
    ASSERT_TRUE(engine.data().weighted);
    {
        Workspace ws(engine);
        std::vector<double> in{1, 2}, out(engine.output_count());
        evaluate(engine, in, out, ws);
        EXPECT_TRUE(std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]) && std::isfinite(out[3]));
    }
    EXPECT_EQ(allocations_in_evaluations(engine, [](int i, std::vector<double>& in) {
                  in[0] = i % 11;
                  in[1] = i % 100 == 0 ? std::nan("") : (i * 7) % 11;
              }),
              0);
}

TEST(Engine, ThreadsShareOneEngine) {
    const auto engine = load(tipper);
    std::vector<double> expected(121);
    {
        Workspace ws(engine);
        for (int i = 0; i < 121; ++i) {
            double in[] = {i / 11 * 1.0, i % 11 * 1.0}, out[1];
            evaluate(engine, in, out, ws);
            expected[i] = out[0];
        }
    }
    std::atomic<int> mismatches{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t) {
        threads.emplace_back([&] {
            Workspace ws(engine);
            for (int rep = 0; rep < 50; ++rep)
                for (int i = 0; i < 121; ++i) {
                    double in[] = {i / 11 * 1.0, i % 11 * 1.0}, out[1];
                    evaluate(engine, in, out, ws);
                    if (std::memcmp(&out[0], &expected[i], sizeof(double)) != 0) ++mismatches;
                }
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(mismatches.load(), 0);
}

TEST(Engine, NoChangeKeepsPreviousValue) {
    const std::string text = std::string(tipper).replace(std::string(tipper).find("DEFAULT := 0;"), 13, "DEFAULT := NC;");
    const auto engine = load(text);
    Workspace ws(engine);
    double out[1];
    const double fire[] = {3, 7}, none[] = {10, 5};
    evaluate(engine, fire, out, ws);
    const double first = out[0];
    evaluate(engine, none, out, ws);
    EXPECT_EQ(out[0], first);
    ws.reset();
    evaluate(engine, none, out, ws);
    EXPECT_TRUE(std::isnan(out[0]));
}

TEST(Engine, RuleWeightScalesActivation) {
    const char* text = R"(
FUNCTION_BLOCK w
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x RANGE := (0 .. 1); TERM hi := (0, 0) (1, 1); END_FUZZIFY
DEFUZZIFY y RANGE := (0 .. 10); TERM a := 2; TERM b := 8; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK r
  RULE 1 : IF x IS hi THEN y IS a;
  RULE 2 : IF x IS NOT hi THEN y IS b WITH 0.5;
END_RULEBLOCK
END_FUNCTION_BLOCK)";
    const auto engine = load(text);
    // x = 0.5: degrees 0.5 (a) and 0.5·0.5 (b): (0.5·2 + 0.25·8) / 0.75 = 4
    EXPECT_NEAR(run(engine, {0.5})[0], 4.0, 1e-12);
}

TEST(Engine, ChainedBlocksReadCrispOutput) {
    const char* text = R"(
FUNCTION_BLOCK chain
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT mid : REAL; y : REAL; END_VAR
FUZZIFY x RANGE := (0 .. 1); TERM hi := (0, 0) (1, 1); END_FUZZIFY
DEFUZZIFY mid RANGE := (0 .. 1); TERM high := (0, 0) (1, 1); METHOD : COG; DEFAULT := 0; END_DEFUZZIFY
DEFUZZIFY y RANGE := (0 .. 10); TERM a := 10; TERM z := 0; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK first RULE 1 : IF x IS hi THEN mid IS high; END_RULEBLOCK
RULEBLOCK second
  RULE 1 : IF mid IS high THEN y IS a;
  RULE 2 : IF mid IS NOT high THEN y IS z;
END_RULEBLOCK
END_FUNCTION_BLOCK)";
    const auto engine = load(text);
    const auto out = run(engine, {1.0});
    // mid: the ramp 0→1 over [0, 1] (unclipped at x = 1): centroid ∫x·x / ∫x = 2/3.
    EXPECT_NEAR(out[0], 2.0 / 3.0, 1e-12);
    // y: 'high' to degree 2/3 → 10, 'not high' to 1/3 → 0: weighted average 20/3.
    EXPECT_NEAR(out[1], 20.0 / 3.0, 1e-12);
}
