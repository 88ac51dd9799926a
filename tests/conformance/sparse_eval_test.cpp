// SPDX-License-Identifier: MIT
// The sparse evaluator (CompileOptions::sparse_evaluation) against the general path of evaluate():
// every engine of the shared corpus and of rules/, compiled both ways, on the same sequence of
// inputs (random, outside the range, at every support end of the input terms and next to them,
// at the range ends, ±inf and NaN), through one Workspace each so that the sparse path's
// incremental state is exercised. Mamdani outputs, memberships, rule degrees and activated terms
// are identical; Takagi-Sugeno outputs agree to 1e-12 (the sums are added in another order).
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/load.hpp>

#include "compile/compiled_data.hpp"
#include "support/corpus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace fuzzy;
namespace fs = std::filesystem;


namespace {

struct File {
    fs::path path;
    std::string name; ///< relative, for messages and the expected list
    model::Dialect dialect;
};

std::vector<File> all_files() {
    std::vector<File> files;
    const fs::path corpus = test::corpus_dir();
    for (const auto& p : test::corpus_files())
        files.push_back({p, fs::relative(p, corpus).string(),
                         test::corpus_dialect(p) == "jfuzzylogic" ? model::Dialect::jfuzzylogic : model::Dialect::fuzzylite});
    const fs::path rules = fs::path(FUZZY_SOURCE_DIR) / "rules";
    for (const auto& p : test::files_under(rules))
        files.push_back({p, "rules/" + fs::relative(p, rules).string(), model::Dialect::iec});
    return files;
}

/// Interesting values of one input: its terms' parameters (the sparse evaluator's breaks are
/// among them), their neighbours, and the range ends.
std::vector<double> special_values(const model::Engine& engine, const model::Variable& var) {
    std::vector<double> v{var.range_low, var.range_high};
    const auto add = [&](double x) {
        if (std::isnan(x)) return;
        v.push_back(x);
        v.push_back(std::nextafter(x, -std::numeric_limits<double>::infinity()));
        v.push_back(std::nextafter(x, std::numeric_limits<double>::infinity()));
    };
    (void)engine;
    for (const auto& t : var.terms) {
        std::visit([&](const auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, model::Points> || std::is_same_v<S, model::Singletons>) {
                for (const double x : s.x) add(x);
            } else if constexpr (std::is_same_v<S, model::Triangle>) {
                add(s.a); add(s.b); add(s.c);
            } else if constexpr (std::is_same_v<S, model::Trapezoid>) {
                add(s.a); add(s.b); add(s.c); add(s.d);
            } else if constexpr (std::is_same_v<S, model::Rectangle> || std::is_same_v<S, model::Ramp> ||
                                 std::is_same_v<S, model::SShape> || std::is_same_v<S, model::ZShape>) {
                add(s.start); add(s.end);
            } else if constexpr (std::is_same_v<S, model::PiShape>) {
                add(s.bottom_left); add(s.top_left); add(s.top_right); add(s.bottom_right);
            } else if constexpr (std::is_same_v<S, model::Cosine>) {
                add(s.center - 0.5 * s.width); add(s.center); add(s.center + 0.5 * s.width);
            } else if constexpr (std::is_same_v<S, model::Singleton>) {
                add(s.x);
            } else if constexpr (std::is_same_v<S, model::Binary>) {
                add(s.start);
            }
        }, t.shape);
    }
    return v;
}

bool same_bits(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool takagi_sugeno(model::Defuzzifier d) {
    return d == model::Defuzzifier::weighted_average || d == model::Defuzzifier::weighted_sum;
}

struct Loaded {
    std::string name;
    model::Engine engine;
};

std::vector<Loaded> load_all() {
    std::vector<Loaded> result;
    for (const auto& f : all_files()) {
        SourceManager sources;
        DiagnosticBag diags;
        const SourceFile* source = sources.load(f.path.string());
        if (source == nullptr) continue;
        LoadOptions options;
        options.dialect = f.dialect;
        options.lint = false;
        auto library = load_model(*source, diags, options);
        if (!library) continue; // the corpus suites check which files are broken
        for (auto& e : library->engines)
            result.push_back({library->engines.size() == 1 ? f.name : f.name + ":" + e.name, std::move(e)});
    }
    return result;
}

/// One row of inputs: mostly inside the range, some outside, many at the special values (term
/// vertices and their neighbours, range ends), a few ±inf, NaN and integers.
void random_row(const model::Engine& model, const std::vector<std::vector<double>>& specials, std::mt19937_64& random,
                std::vector<double>& in) {
    for (std::size_t i = 0; i < in.size(); ++i) {
        const auto& var = model.variable(model.inputs[i]);
        const double lo = std::isfinite(var.range_low) ? var.range_low : -10.0;
        const double hi = std::isfinite(var.range_high) ? var.range_high : 10.0;
        const double span = std::max(hi - lo, 1e-9);
        const int pick = static_cast<int>(random() % 100);
        if (pick < 45) in[i] = std::uniform_real_distribution<double>(lo, hi)(random);
        else if (pick < 55) in[i] = std::uniform_real_distribution<double>(lo - span, hi + span)(random);
        else if (pick < 93) in[i] = specials[i][random() % specials[i].size()];
        else if (pick < 95) in[i] = std::numeric_limits<double>::infinity();
        else if (pick < 97) in[i] = -std::numeric_limits<double>::infinity();
        else if (pick < 98) in[i] = std::numeric_limits<double>::quiet_NaN();
        else in[i] = std::round(std::uniform_real_distribution<double>(lo, hi)(random));
    }
}

TEST(SparseEvaluation, MatchesTheGeneralPath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    const auto engines = load_all();
    ASSERT_GT(engines.size(), 100u);
    std::size_t sparse_engines = 0;
    for (const auto& [name, model] : engines) {
        CompileOptions off, on;
        off.sparse_evaluation = CompileOptions::Sparse::never;
        on.sparse_evaluation = CompileOptions::Sparse::always;
        const CompiledEngine fast = compile(model, on), slow = compile(model, off);
        ASSERT_FALSE(slow.data().sparse) << name;
        if (!fast.data().sparse) continue;
        ++sparse_engines;
        const auto& d = fast.data();
        Workspace ws_fast(fast), ws_slow(slow);
        std::vector<std::vector<double>> specials;
        for (const auto id : model.inputs) specials.push_back(special_values(model, model.variable(id)));
        std::mt19937_64 random(7);
        std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
        int mismatches = 0;
        for (int trial = 0; trial < 2500 && mismatches < 5; ++trial) {
            random_row(model, specials, random, in);
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(slow, in, out_slow, ws_slow);
            std::ostringstream where;
            where << name << " trial " << trial << " inputs";
            for (const double x : in) where << ' ' << x;
            const std::string at = where.str();
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                const auto& var = model.variable(model.outputs[o]);
                bool ok;
                if (takagi_sugeno(var.defuzzifier)) {
                    const double a = out_fast[o], b = out_slow[o];
                    ok = same_bits(a, b) || std::abs(a - b) <= 1e-12 * std::max({std::abs(a), std::abs(b), 1.0});
                } else {
                    ok = same_bits(out_fast[o], out_slow[o]);
                }
                if (!ok) ++mismatches;
                EXPECT_TRUE(ok) << at << ": output " << o << " sparse " << out_fast[o] << " general " << out_slow[o];
                const auto af = activated_terms(fast, ws_fast, o), as = activated_terms(slow, ws_slow, o);
                EXPECT_EQ(af.size(), as.size()) << at << ": output " << o;
                for (std::size_t k = 0; k < std::min(af.size(), as.size()); ++k) {
                    EXPECT_EQ(af[k].term, as[k].term) << at;
                    EXPECT_TRUE(same_bits(af[k].degree, as[k].degree)) << at;
                }
            }
            const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
            ASSERT_EQ(rf.size(), rs.size());
            for (std::size_t r = 0; r < rf.size(); ++r) {
                // -0 and +0 are the same degree
                if (!(rf[r] == rs[r] || same_bits(rf[r], rs[r]))) ++mismatches;
                EXPECT_TRUE(rf[r] == rs[r] || same_bits(rf[r], rs[r])) << at << ": rule " << r << ' ' << rf[r] << " vs " << rs[r];
            }
            for (const auto id : model.inputs) {
                const auto& var = model.variable(id);
                for (std::size_t t = 0; t < var.terms.size(); ++t) {
                    const auto tid = static_cast<model::TermId>(t);
                    const double a = ws_fast.membership(id, tid), b = ws_slow.membership(id, tid);
                    if (!(a == b || same_bits(a, b))) ++mismatches;
                    EXPECT_TRUE(a == b || same_bits(a, b)) << at << ": membership " << var.name << '.' << var.terms[t].name
                                                           << ' ' << a << " vs " << b;
                }
            }
            (void)d;
        }
    }
    EXPECT_GT(sparse_engines, 40u);
}

} // namespace

namespace {

TEST(SparseEvaluation, WhichEnginesTakeThePath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    // Single-block engines of flat rules whose input terms have known supports and whose outputs
    // are MAX-accumulated or Takagi-Sugeno, with enough rules that skipping pays (automatic). The
    // others (small rule bases, several blocks, hedges, rules that read outputs, SUM
    // accumulation, Tsukamoto, Function terms) take the general path.
    const std::set<std::string> expected{
        "fuzzylite/mamdani/AllTerms.fcl",
        "fuzzylite/mamdani/matlab/shower.fcl",
        "fuzzylite/takagi-sugeno/matlab/slcpp1.fcl",
        "fuzzylite/takagi-sugeno/octave/cubic_approximator.fcl",
        "fuzzylite/takagi-sugeno/octave/heart_disease_risk.fcl",
        "jfuzzylogic/fcl/qurat.fcl",
        "jfuzzylogic/tests/junit_shashankrao.fcl",
        "rules/auv/avoidance.fcl",
        "rules/auv/depth_paper.fcl",
        "rules/auv/heading.fcl",
        "rules/auv/pitch_paper.fcl",
    };
    std::set<std::string> sparse;
    for (const auto& [name, model] : load_all())
        if (compile(model).data().sparse) sparse.insert(name);
    for (const auto& name : expected) EXPECT_TRUE(sparse.count(name)) << name << " no longer takes the sparse path";
    for (const auto& name : sparse) EXPECT_TRUE(expected.count(name)) << name << " now takes the sparse path: add it here";
}

} // namespace

namespace {

// The small Takagi-Sugeno evaluator (CompileOptions::small_takagi_sugeno) against the general
// path: outputs, memberships, rule degrees and activated terms bit-identical.
TEST(SmallTakagiSugeno, MatchesTheGeneralPath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    const auto engines = load_all();
    std::size_t small_engines = 0;
    for (const auto& [name, model] : engines) {
        CompileOptions off;
        off.small_takagi_sugeno = false;
        const CompiledEngine fast = compile(model), slow = compile(model, off);
        ASSERT_FALSE(slow.data().small_ts) << name;
        if (!fast.data().small_ts) continue;
        ASSERT_FALSE(fast.data().sparse) << name;
        ++small_engines;
        Workspace ws_fast(fast), ws_slow(slow);
        std::vector<std::vector<double>> specials;
        for (const auto id : model.inputs) specials.push_back(special_values(model, model.variable(id)));
        std::mt19937_64 random(11);
        std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
        int mismatches = 0;
        for (int trial = 0; trial < 2500 && mismatches < 5; ++trial) {
            random_row(model, specials, random, in);
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(slow, in, out_slow, ws_slow);
            std::ostringstream where;
            where << name << " trial " << trial << " inputs";
            for (const double x : in) where << ' ' << x;
            const std::string at = where.str();
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                const bool ok = same_bits(out_fast[o], out_slow[o]);
                if (!ok) ++mismatches;
                EXPECT_TRUE(ok) << at << ": output " << o << " small " << out_fast[o] << " general " << out_slow[o];
                const auto af = activated_terms(fast, ws_fast, o), as = activated_terms(slow, ws_slow, o);
                EXPECT_EQ(af.size(), as.size()) << at << ": output " << o;
                for (std::size_t k = 0; k < std::min(af.size(), as.size()); ++k) {
                    EXPECT_EQ(af[k].term, as[k].term) << at;
                    EXPECT_TRUE(same_bits(af[k].degree, as[k].degree)) << at;
                }
                const auto& var = model.variable(model.outputs[o]);
                const double lo = std::isfinite(var.range_low) ? var.range_low : -1.0;
                const double hi = std::isfinite(var.range_high) ? var.range_high : 1.0;
                for (const double x : {lo, 0.5 * (lo + hi), hi}) {
                    const double a = aggregated_membership(fast, ws_fast, o, x);
                    const double b = aggregated_membership(slow, ws_slow, o, x);
                    EXPECT_TRUE(same_bits(a, b)) << at << ": aggregated membership at " << x;
                }
            }
            const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
            ASSERT_EQ(rf.size(), rs.size());
            for (std::size_t r = 0; r < rf.size(); ++r) {
                if (!same_bits(rf[r], rs[r])) ++mismatches;
                EXPECT_TRUE(same_bits(rf[r], rs[r])) << at << ": rule " << r << ' ' << rf[r] << " vs " << rs[r];
            }
            for (const auto id : model.inputs) {
                const auto& var = model.variable(id);
                for (std::size_t t = 0; t < var.terms.size(); ++t) {
                    const auto tid = static_cast<model::TermId>(t);
                    const double a = ws_fast.membership(id, tid), b = ws_slow.membership(id, tid);
                    if (!same_bits(a, b)) ++mismatches;
                    EXPECT_TRUE(same_bits(a, b)) << at << ": membership " << var.name << '.' << var.terms[t].name << ' '
                                                 << a << " vs " << b;
                }
            }
        }
    }
    EXPECT_GT(small_engines, 10u);
}

TEST(SmallTakagiSugeno, WhichEnginesTakeThePath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    // One block of flat rules and one weighted output over Constant, Singleton or Linear terms,
    // on engines the sparse evaluator does not take. The others (several outputs or blocks,
    // hedges, weights, rules that read outputs, Tsukamoto, Function terms) take the general path.
    const std::set<std::string> expected{
        "fuzzylite/takagi-sugeno/ObstacleAvoidance.fcl",
        "fuzzylite/takagi-sugeno/SimpleDimmer.fcl",
        "fuzzylite/takagi-sugeno/matlab/fpeaks.fcl",
        "fuzzylite/takagi-sugeno/matlab/invkine1.fcl",
        "fuzzylite/takagi-sugeno/matlab/invkine2.fcl",
        "fuzzylite/takagi-sugeno/matlab/juggler.fcl",
        "fuzzylite/takagi-sugeno/matlab/membrn1.fcl",
        "fuzzylite/takagi-sugeno/matlab/membrn2.fcl",
        "fuzzylite/takagi-sugeno/matlab/slbb.fcl",
        "fuzzylite/takagi-sugeno/matlab/slcp.fcl",
        "fuzzylite/takagi-sugeno/matlab/slcp1.fcl",
        "fuzzylite/takagi-sugeno/matlab/sltbu_fl.fcl",
        "fuzzylite/takagi-sugeno/matlab/sugeno1.fcl",
        "fuzzylite/takagi-sugeno/matlab/tanksg.fcl",
        "fuzzylite/takagi-sugeno/matlab/tippersg.fcl",
        "fuzzylite/takagi-sugeno/octave/linear_tip_calculator.fcl",
        "rules/auv/arbiter.fcl",
    };
    std::set<std::string> small;
    for (const auto& [name, model] : load_all())
        if (compile(model).data().small_ts) small.insert(name);
    for (const auto& name : expected) EXPECT_TRUE(small.count(name)) << name << " no longer takes the small Takagi-Sugeno path";
    for (const auto& name : small) EXPECT_TRUE(expected.count(name)) << name << " now takes the small Takagi-Sugeno path: add it here";
}

} // namespace

namespace {

// The weighted evaluator (CompileOptions::weighted_outputs) against the general path: outputs,
// memberships, rule degrees, activated terms and aggregated memberships bit-identical.
TEST(WeightedOutputs, MatchesTheGeneralPath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    const auto engines = load_all();
    std::size_t weighted_engines = 0;
    for (const auto& [name, model] : engines) {
        CompileOptions off;
        off.weighted_outputs = false;
        const CompiledEngine fast = compile(model), slow = compile(model, off);
        ASSERT_FALSE(slow.data().weighted) << name;
        if (!fast.data().weighted) continue;
        ASSERT_FALSE(fast.data().sparse || fast.data().small_ts) << name;
        ++weighted_engines;
        Workspace ws_fast(fast), ws_slow(slow);
        std::vector<std::vector<double>> specials;
        for (const auto id : model.inputs) specials.push_back(special_values(model, model.variable(id)));
        std::mt19937_64 random(13);
        std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
        int mismatches = 0;
        for (int trial = 0; trial < 2500 && mismatches < 5; ++trial) {
            random_row(model, specials, random, in);
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(slow, in, out_slow, ws_slow);
            std::ostringstream where;
            where << name << " trial " << trial << " inputs";
            for (const double x : in) where << ' ' << x;
            const std::string at = where.str();
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                const bool ok = same_bits(out_fast[o], out_slow[o]);
                if (!ok) ++mismatches;
                EXPECT_TRUE(ok) << at << ": output " << o << " weighted " << out_fast[o] << " general " << out_slow[o];
                const auto af = activated_terms(fast, ws_fast, o), as = activated_terms(slow, ws_slow, o);
                EXPECT_EQ(af.size(), as.size()) << at << ": output " << o;
                for (std::size_t k = 0; k < std::min(af.size(), as.size()); ++k) {
                    EXPECT_EQ(af[k].term, as[k].term) << at;
                    EXPECT_TRUE(same_bits(af[k].degree, as[k].degree)) << at;
                }
                const auto& var = model.variable(model.outputs[o]);
                const double lo = std::isfinite(var.range_low) ? var.range_low : -1.0;
                const double hi = std::isfinite(var.range_high) ? var.range_high : 1.0;
                for (const double x : {lo, 0.5 * (lo + hi), hi}) {
                    const double a = aggregated_membership(fast, ws_fast, o, x);
                    const double b = aggregated_membership(slow, ws_slow, o, x);
                    EXPECT_TRUE(same_bits(a, b)) << at << ": aggregated membership at " << x;
                }
            }
            const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
            ASSERT_EQ(rf.size(), rs.size());
            for (std::size_t r = 0; r < rf.size(); ++r) {
                if (!same_bits(rf[r], rs[r])) ++mismatches;
                EXPECT_TRUE(same_bits(rf[r], rs[r])) << at << ": rule " << r << ' ' << rf[r] << " vs " << rs[r];
            }
            const auto vf = ws_fast.variable_values(), vs = ws_slow.variable_values();
            for (std::size_t v = 0; v < vf.size(); ++v) EXPECT_TRUE(same_bits(vf[v], vs[v])) << at << ": variable " << v;
            for (const auto id : model.inputs) {
                const auto& var = model.variable(id);
                for (std::size_t t = 0; t < var.terms.size(); ++t) {
                    const auto tid = static_cast<model::TermId>(t);
                    const double a = ws_fast.membership(id, tid), b = ws_slow.membership(id, tid);
                    if (!same_bits(a, b)) ++mismatches;
                    EXPECT_TRUE(same_bits(a, b)) << at << ": membership " << var.name << '.' << var.terms[t].name << ' '
                                                 << a << " vs " << b;
                }
            }
        }
    }
    EXPECT_GE(weighted_engines, 3u);
}

// Engines of the shapes the corpus has few of: conclusion weights, OR chains, NOT, Function
// terms reading outputs, Tsukamoto outputs next to Takagi-Sugeno ones.
TEST(WeightedOutputs, InlineEnginesMatchTheGeneralPath) {
    const char* head = R"(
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
  DEFAULT := nan | NC;
END_DEFUZZIFY
DEFUZZIFY t
  RANGE := (0.000 .. 1.000);
  TERM up := Sigmoid 0.500 20.000;
  TERM down := ZShape 0.200 0.800;
  TERM flat := Ramp 0.100 0.900;
  TERM bend := Concave 0.400 0.600;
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
  TERM half := 0.500;
  METHOD : COGSS;
  DEFAULT := nan;
END_DEFUZZIFY
)";
    const std::vector<std::string> blocks{
        R"(RULEBLOCK
  AND : EPROD;
  RULE 1 : if u is very low and v is low then z is small and t is extremely up and f is sine
  RULE 2 : if u is high and v is somewhat high then z is big and t is down and g is diff
  RULE 3 : if u is any then f is sine and t is bend
END_RULEBLOCK
END_FUNCTION_BLOCK
)",
        R"(RULEBLOCK
  AND : MIN;
  OR : ASUM;
  RULE 1 : if u is somewhat low or v is not high or u is very high then z is small with 0.500
  RULE 2 : if u is not low and v is high then t is flat and g is half and g is diff with 0.250
  RULE 3 : if v is seldom low then t is very up and t is bend and z is big
  RULE 4 : if u is high then f is sine
END_RULEBLOCK
END_FUNCTION_BLOCK
)",
    };
    for (const auto& block : blocks) {
        SourceManager sources;
        DiagnosticBag diags;
        LoadOptions options;
        options.dialect = model::Dialect::fuzzylite;
        options.lint = false;
        const auto loaded = load_string(std::string(head) + block, "weighted.fcl", sources, diags, options);
        std::ostringstream why;
        render_text(why, diags.diagnostics(), sources);
        ASSERT_TRUE(loaded.has_value()) << why.str();
        const model::Engine& model = loaded->model();
        CompileOptions off;
        off.weighted_outputs = false;
        const CompiledEngine fast = compile(model), slow = compile(model, off);
        ASSERT_TRUE(fast.data().weighted);
        ASSERT_FALSE(slow.data().weighted);
        Workspace ws_fast(fast), ws_slow(slow);
        std::vector<std::vector<double>> specials;
        for (const auto id : model.inputs) specials.push_back(special_values(model, model.variable(id)));
        std::mt19937_64 random(17);
        std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
        for (int trial = 0; trial < 3000; ++trial) {
            random_row(model, specials, random, in);
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(slow, in, out_slow, ws_slow);
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                ASSERT_TRUE(same_bits(out_fast[o], out_slow[o]))
                    << "trial " << trial << " inputs " << in[0] << ' ' << in[1] << ": output " << o << ' ' << out_fast[o]
                    << " vs " << out_slow[o];
                const auto af = activated_terms(fast, ws_fast, o), as = activated_terms(slow, ws_slow, o);
                ASSERT_EQ(af.size(), as.size());
                for (std::size_t k = 0; k < af.size(); ++k) {
                    EXPECT_EQ(af[k].term, as[k].term);
                    EXPECT_TRUE(same_bits(af[k].degree, as[k].degree));
                }
            }
            const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
            for (std::size_t r = 0; r < rf.size(); ++r) ASSERT_TRUE(same_bits(rf[r], rs[r])) << "trial " << trial << " rule " << r;
        }
    }
}

TEST(WeightedOutputs, WhichEnginesTakeThePath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    // One enabled block, every output weighted (Takagi-Sugeno or Tsukamoto), no bound parameters,
    // no rule reading an output, on engines the sparse and small Takagi-Sugeno evaluators do not
    // take (several outputs, hedges, weights, non-flat antecedents, Function terms, Tsukamoto).
    const std::set<std::string> expected{
        "fuzzylite/takagi-sugeno/approximation.fcl",
        "fuzzylite/takagi-sugeno/octave/sugeno_tip_calculator.fcl",
        "fuzzylite/tsukamoto/tsukamoto.fcl",
    };
    std::set<std::string> weighted;
    for (const auto& [name, model] : load_all())
        if (compile(model).data().weighted) weighted.insert(name);
    for (const auto& name : expected) EXPECT_TRUE(weighted.count(name)) << name << " no longer takes the weighted path";
    for (const auto& name : weighted) EXPECT_TRUE(expected.count(name)) << name << " now takes the weighted path: add it here";
}

} // namespace
