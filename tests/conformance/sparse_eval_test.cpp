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
#include "eval/crisp.hpp"
#include "eval/membership.hpp"
#include "eval/workspace_data.hpp"
#include "support/corpus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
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
            } else if constexpr (std::is_same_v<S, model::Bell>) {
                add(s.center - s.width); add(s.center); add(s.center + s.width);
            } else if constexpr (std::is_same_v<S, model::Gaussian>) {
                add(s.mean - s.sd); add(s.mean); add(s.mean + s.sd);
            }
        }, t.shape);
    }
    return v;
}

// special_values of every input, in input order.
std::vector<std::vector<double>> input_specials(const model::Engine& model) {
    std::vector<std::vector<double>> specials;
    for (const auto id : model.inputs) specials.push_back(special_values(model, model.variable(id)));
    return specials;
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

/// Output o's activated terms in two workspaces after the same row: the same terms, degrees bit-identical.
void expect_same_activated(const std::string& at, const CompiledEngine& fa, const Workspace& a, const CompiledEngine& fb,
                           const Workspace& b, std::size_t o) {
    const auto af = activated_terms(fa, a, o), as = activated_terms(fb, b, o);
    EXPECT_EQ(af.size(), as.size()) << at << ": output " << o;
    for (std::size_t k = 0; k < std::min(af.size(), as.size()); ++k) {
        EXPECT_EQ(af[k].term, as[k].term) << at;
        EXPECT_TRUE(same_bits(af[k].degree, as[k].degree)) << at;
    }
}

/// Rule degrees and input memberships in two workspaces after the same row: whether they all
/// agree bit for bit (each disagreement a failure); zeros_alike: −0 and +0 agree.
bool same_degrees_and_memberships(const std::string& at, const model::Engine& model, const Workspace& a, const Workspace& b,
                                  bool zeros_alike = true) {
    const auto alike = [&](double x, double y) { return (zeros_alike && x == y) || same_bits(x, y); };
    bool ok = true;
    const auto rf = a.rule_degrees(), rs = b.rule_degrees();
    EXPECT_EQ(rf.size(), rs.size()) << at;
    for (std::size_t r = 0; r < std::min(rf.size(), rs.size()); ++r) {
        const bool same = alike(rf[r], rs[r]);
        ok &= same;
        EXPECT_TRUE(same) << at << ": rule " << r << ' ' << rf[r] << " vs " << rs[r];
    }
    for (const auto id : model.inputs) {
        const auto& var = model.variable(id);
        for (std::size_t t = 0; t < var.terms.size(); ++t) {
            const auto tid = static_cast<model::TermId>(t);
            const double x = a.membership(id, tid), y = b.membership(id, tid);
            const bool same = alike(x, y);
            ok &= same;
            EXPECT_TRUE(same) << at << ": membership " << var.name << '.' << var.terms[t].name << ' ' << x << " vs " << y;
        }
    }
    return ok;
}

/// Up to `trials` random rows (random_row) through two compilations of `model`, one Workspace
/// each; check(at, out_fast, out_slow, ws_fast, ws_slow) after each row says whether it matched.
/// Stops after five rows that did not.
template <typename Check>
void for_each_row(const std::string& name, const model::Engine& model, const CompiledEngine& fast,
                  const CompiledEngine& slow, std::uint64_t seed, int trials, Check check) {
    Workspace ws_fast(fast), ws_slow(slow);
    const auto specials = input_specials(model);
    std::mt19937_64 random(seed);
    std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
    int mismatches = 0;
    for (int trial = 0; trial < trials && mismatches < 5; ++trial) {
        random_row(model, specials, random, in);
        evaluate(fast, in, out_fast, ws_fast);
        evaluate(slow, in, out_slow, ws_slow);
        std::ostringstream where;
        where << name << " trial " << trial << " inputs";
        for (const double x : in) where << ' ' << x;
        if (!check(where.str(), out_fast, out_slow, ws_fast, ws_slow)) ++mismatches;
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
        // The rule-table evaluator comes first where it applies: off here.
        off.rule_table_evaluation = on.rule_table_evaluation = CompileOptions::RuleTable::never;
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
                expect_same_activated(at, fast, ws_fast, slow, ws_slow, o);
            }
            if (!same_degrees_and_memberships(at, model, ws_fast, ws_slow)) ++mismatches;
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
    // are MAX-accumulated or Takagi-Sugeno, with enough rules that skipping pays (automatic), and
    // that the small Takagi-Sugeno evaluator does not take. The others (small rule bases, several blocks, hedges, rules that read outputs, SUM
    // accumulation, Tsukamoto, Function terms) take the general path.
    const std::set<std::string> expected{
        "fuzzylite/mamdani/AllTerms.fcl",
        "fuzzylite/mamdani/matlab/shower.fcl",
        "jfuzzylogic/fcl/qurat.fcl",
        "jfuzzylogic/tests/junit_shashankrao.fcl",
        "rules/auv/avoidance.fcl",
        "rules/auv/depth_paper.fcl",
        "rules/auv/heading.fcl",
        "rules/auv/pitch_paper.fcl",
    };
    // Without the rule-table evaluator, which is taken first where it applies.
    CompileOptions options;
    options.rule_table_evaluation = CompileOptions::RuleTable::never;
    std::set<std::string> sparse;
    for (const auto& [name, model] : load_all())
        if (compile(model, options).data().sparse) sparse.insert(name);
    for (const auto& name : expected) EXPECT_TRUE(sparse.count(name)) << name << " no longer takes the sparse path";
    for (const auto& name : sparse) EXPECT_TRUE(expected.count(name)) << name << " now takes the sparse path: add it here";
}

} // namespace

namespace {

// Two compilations of one engine on the same rows, one Workspace each: outputs, variables,
// memberships, rule degrees, activated terms and the aggregated set bit-identical (zeros_alike:
// −0 and +0 the same rule degree or membership).
void compare_compilations(const std::string& name, const model::Engine& model, const CompiledEngine& fast,
                          const CompiledEngine& slow, std::uint64_t seed, int trials = 2000, bool zeros_alike = true) {
    for_each_row(name, model, fast, slow, seed, trials,
                 [&](const std::string& at, const std::vector<double>& out_fast, const std::vector<double>& out_slow,
                     const Workspace& ws_fast, const Workspace& ws_slow) {
        bool row_ok = true;
        for (std::size_t o = 0; o < out_fast.size(); ++o) {
            row_ok &= same_bits(out_fast[o], out_slow[o]);
            EXPECT_TRUE(same_bits(out_fast[o], out_slow[o])) << at << ": output " << o << ' ' << out_fast[o] << " vs " << out_slow[o];
            expect_same_activated(at, fast, ws_fast, slow, ws_slow, o);
            const auto& var = model.variable(model.outputs[o]);
            const double lo = std::isfinite(var.range_low) ? var.range_low : -1.0;
            const double hi = std::isfinite(var.range_high) ? var.range_high : 1.0;
            for (const double x : {lo, 0.5 * (lo + hi), 0.3 * lo + 0.7 * hi, hi}) {
                const double a = aggregated_membership(fast, ws_fast, o, x);
                const double b = aggregated_membership(slow, ws_slow, o, x);
                EXPECT_TRUE(same_bits(a, b)) << at << ": aggregated membership at " << x;
            }
        }
        const auto vf = ws_fast.variable_values(), vs = ws_slow.variable_values();
        for (std::size_t v = 0; v < vf.size(); ++v) {
            row_ok &= same_bits(vf[v], vs[v]);
            EXPECT_TRUE(same_bits(vf[v], vs[v])) << at << ": variable " << v;
        }
        return same_degrees_and_memberships(at, model, ws_fast, ws_slow, zeros_alike) && row_ok;
    });
}

// The small Takagi-Sugeno evaluator (CompileOptions::small_takagi_sugeno) against the general
// path: outputs, memberships, rule degrees and activated terms bit-identical. False when the
// engine does not take the path.
bool small_ts_matches_general(const std::string& name, const model::Engine& model, std::uint64_t seed = 11) {
    // The reference is the general path: neither fast path (the sparse one leaves the degrees
    // of the rules it skips +0 where the general path may have −0).
    CompileOptions off;
    off.small_takagi_sugeno = false;
    off.sparse_evaluation = CompileOptions::Sparse::never;
    const CompiledEngine fast = compile(model), slow = compile(model, off);
    EXPECT_FALSE(slow.data().small_ts) << name;
    EXPECT_FALSE(slow.data().sparse) << name;
    if (!fast.data().small_ts) return false;
    EXPECT_FALSE(fast.data().sparse) << name;
    // Bit for bit, zeros too: the general path is the reference, with the signs of its zeros.
    compare_compilations(name, model, fast, slow, seed, 2500, false);
    if (fast.data().small_ts_fixed != 0) {
        // and the evaluator's general version, which the engine does not take by default
        CompileOptions general_version;
        general_version.small_takagi_sugeno_fixed = false;
        const CompiledEngine unfixed = compile(model, general_version);
        EXPECT_TRUE(unfixed.data().small_ts && unfixed.data().small_ts_fixed == 0) << name;
        compare_compilations(name + " (general version)", model, unfixed, slow, seed, 2500, false);
    }
    return true;
}

/// The one engine of FCL text in fuzzylite's dialect, without lint (a failure when it has errors).
model::Engine load_engine_text(const std::string& name, const std::string& text) {
    SourceManager sources;
    DiagnosticBag diags;
    LoadOptions options;
    options.dialect = model::Dialect::fuzzylite;
    options.lint = false;
    auto library = load_model(sources.add(name, text), diags, options);
    std::ostringstream messages;
    render_text(messages, diags.diagnostics(), sources);
    EXPECT_TRUE(library.has_value() && !diags.has_errors() && library->engines.size() == 1) << name << '\n'
                                                                                             << messages.str();
    if (!library || library->engines.empty()) return {};
    return std::move(library->engines[0]);
}

TEST(SmallTakagiSugeno, MatchesTheGeneralPath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    std::size_t small_engines = 0;
    for (const auto& [name, model] : load_all())
        if (small_ts_matches_general(name, model)) ++small_engines;
    EXPECT_GT(small_engines, 10u);
}

// Engines made to reach every input-term kind, antecedent form and z kind of the small
// Takagi-Sugeno evaluator, and their edges: S and Z shapes at ±∞, a Pi shape with one top,
// Gaussians whose 2·sd² underflows or overflows, whole and fractional Bell exponents, heights, LOCK-RANGE inputs, Linear
// terms of all-zero coefficients (±∞ inputs), a Linear that reads the output, single leaves among
// products, MAX, products of three and four, mixed forms.
TEST(SmallTakagiSugeno, EveryKindAndFormMatchesTheGeneralPath) {
    const std::string inputs = R"(
VAR_INPUT a : REAL; b : REAL; c : REAL; d : REAL; END_VAR
VAR_OUTPUT z : REAL; END_VAR
FUZZIFY a
  RANGE := (-2.000 .. 2.000);
  TERM s := SShape -1.000 1.000;
  TERM zz := ZShape -1.000 1.000;
  TERM pi := PiShape -1.500 -0.500 0.500 1.500;
  TERM piinf := PiShape -0.500 0.000 0.000 0.500;
  TERM tri := Triangle -1.000 0.000 1.000 0.500;
END_FUZZIFY
FUZZIFY b
  RANGE := (-3.000 .. 3.000);
  TERM g := Gaussian 0.000 1.000;
  TERM g0 := Gaussian 1.000 1e200;
  TERM gtiny := Gaussian -1.000 1e-170;
  TERM bw := Bell 0.000 1.000 2.000;
  TERM bf := Bell 0.500 1.500 1.300;
END_FUZZIFY
FUZZIFY c
  RANGE := (0.000 .. 1.000);
  TERM up := Ramp 0.000 1.000;
  TERM down := Ramp 1.000 0.000;
  TERM tr := Trapezoid 0.100 0.300 0.600 0.900;
  TERM one := Rectangle 0.200 0.800;
END_FUZZIFY
FUZZIFY d
  RANGE := (-1.000 .. 1.000);
  TERM lo := Triangle -1.000 -1.000 1.000;
  TERM hi := Triangle -1.000 1.000 1.000;
END_FUZZIFY
)";
    const std::string linear = R"(
DEFUZZIFY z
  RANGE := (-10.000 .. 10.000);
  TERM k1 := Linear 1.000 -2.000 0.500 3.000 1.000;
  TERM k2 := Linear 0.000 0.000 0.000 0.000 2.500;
  TERM k3 := Linear -1.000 1.000 -1.000 1.000 -0.500;
  TERM k4 := Constant 0.750;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
)";
    const std::string zeros = R"(
DEFUZZIFY z
  RANGE := (-10.000 .. 10.000);
  TERM k1 := Linear 0.000 0.000 0.000 0.000 1.500;
  TERM k2 := Linear 0.000 0.000 0.000 0.000 -2.500;
  TERM k3 := 0.250;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
)";
    using F = detail::SmallTsForm;
    struct Case {
        const char* name;
        const std::string* output;
        F form;
        const char* rules;
    };
    const Case cases[] = {
        {"leaf", &linear, F::leaf, R"(RULEBLOCK
  RULE 1 : if a is s then z is k1
  RULE 2 : if a is zz then z is k2
  RULE 3 : if a is pi then z is k3
  RULE 4 : if a is piinf then z is k4
  RULE 5 : if b is g then z is k1
  RULE 6 : if b is g0 then z is k2
  RULE 7 : if b is gtiny then z is k3
  RULE 8 : if b is bw then z is k4
  RULE 9 : if b is bf then z is k1
  RULE 10 : if c is up then z is k2
  RULE 11 : if c is down then z is k3
  RULE 12 : if c is tr then z is k4
  RULE 13 : if c is one then z is k1
  RULE 14 : if a is tri then z is k2
END_RULEBLOCK)"},
        {"min2", &linear, F::min2, R"(RULEBLOCK
  AND : MIN;
  RULE 1 : if a is s and b is g then z is k1
  RULE 2 : if a is zz then z is k2
  RULE 3 : if c is tr and d is hi then z is k3
  RULE 4 : if b is bf and a is pi then z is k4
END_RULEBLOCK)"},
        {"max2", &zeros, F::max2, R"(RULEBLOCK
  OR : MAX;
  RULE 1 : if a is s or b is g then z is k1
  RULE 2 : if c is up then z is k2
  RULE 3 : if d is lo or a is piinf then z is k3
END_RULEBLOCK)"},
        {"product2 with leaves", &linear, F::product2, R"(RULEBLOCK
  AND : PROD;
  RULE 1 : if a is s and b is bw then z is k1
  RULE 2 : if c is down then z is k2
  RULE 3 : if d is lo and a is tri then z is k3
  RULE 4 : if b is gtiny then z is k4
END_RULEBLOCK)"},
        {"product3", &zeros, F::product3, R"(RULEBLOCK
  AND : PROD;
  RULE 1 : if a is s and b is g and c is up then z is k1
  RULE 2 : if a is pi and b is bf and d is hi then z is k2
END_RULEBLOCK)"},
        {"product4", &linear, F::product4, R"(RULEBLOCK
  AND : PROD;
  RULE 1 : if a is s and b is g and c is up and d is lo then z is k1
  RULE 2 : if a is zz and b is bw and c is tr and d is hi then z is k3
END_RULEBLOCK)"},
        {"general", &linear, F::general, R"(RULEBLOCK
  AND : PROD;
  RULE 1 : if a is s and b is g and c is up then z is k1
  RULE 2 : if a is pi and b is bf then z is k2
  RULE 3 : if d is hi then z is k4
END_RULEBLOCK)"},
    };
    for (const auto& c : cases) {
        for (const bool lock : {false, true}) {
            const std::string text = "FUNCTION_BLOCK t\n" + inputs + *c.output + c.rules + "\nEND_FUNCTION_BLOCK\n";
            SourceManager sources;
            DiagnosticBag diags;
            LoadOptions options;
            options.dialect = model::Dialect::fuzzylite;
            options.lint = false;
            auto library = load_model(sources.add(std::string(c.name) + ".fcl", text), diags, options);
            std::ostringstream messages;
            render_text(messages, diags.diagnostics(), sources);
            ASSERT_TRUE(library.has_value() && !diags.has_errors()) << c.name << '\n' << messages.str();
            ASSERT_EQ(library->engines.size(), 1u);
            // LOCK-RANGE on input c (the store_inputs path): set on the model, FCL has no input lock
            if (lock) library->engines[0].variables[model::index(library->engines[0].inputs[2])].lock_range = true;
            const std::string name = std::string(c.name) + (lock ? " (LOCK-RANGE)" : "");
            const CompiledEngine compiled = compile(library->engines[0]);
            EXPECT_TRUE(compiled.data().small_ts && compiled.data().small_ts_form == c.form) << name;
            // all-zero coefficients: the Constant-z loop when the inputs are finite
            EXPECT_EQ(compiled.data().small_ts_finite_kernel != compiled.data().small_ts_kernel, c.output == &zeros && !lock)
                << name;
            EXPECT_TRUE(small_ts_matches_general(name, library->engines[0], 3)) << name << " does not take the path";
        }
    }
    // Triangle and Trapezoid shoulders at ±∞ (a model, not FCL, can have them): the general
    // formula as `other`, the finite ones without its tests for ∞.
    {
        const std::string text = "FUNCTION_BLOCK t\n" + inputs + linear + R"(RULEBLOCK
  AND : PROD;
  RULE 1 : if d is lo and c is tr then z is k1
  RULE 2 : if d is hi then z is k2
  RULE 3 : if a is tri then z is k3
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
        model::Engine engine = load_engine_text("shoulders.fcl", text);
        ASSERT_FALSE(engine.inputs.empty());
        const double inf = std::numeric_limits<double>::infinity();
        auto& d_terms = engine.variables[model::index(engine.inputs[3])].terms;
        d_terms[0].shape = model::Triangle{-inf, -1.0, 1.0};
        d_terms[1].shape = model::Triangle{-1.0, 1.0, inf};
        engine.variables[model::index(engine.inputs[2])].terms[2].shape = model::Trapezoid{-inf, 0.3, 0.6, inf};
        const CompiledEngine compiled = compile(engine);
        ASSERT_TRUE(compiled.data().small_ts);
        EXPECT_EQ(compiled.data().small_ts_form, F::product2) << "bounded: no NaN test needed";
        std::size_t others = 0, finite = 0;
        for (const auto& t : compiled.data().small_ts_terms) {
            others += t.kind == detail::SmallTsTerm::Kind::other ? 1 : 0;
            finite += t.kind == detail::SmallTsTerm::Kind::triangle || t.kind == detail::SmallTsTerm::Kind::trapezoid ? 1 : 0;
        }
        EXPECT_EQ(others, 6u); // the three, c.one (Rectangle), b.g0 and b.gtiny (2·sd² not finite or 0)
        std::size_t s_z = 0;
        for (const auto& t : compiled.data().small_ts_terms) s_z += t.kind == detail::SmallTsTerm::Kind::s_z ? 1 : 0;
        EXPECT_EQ(s_z, 2u); // a.s and a.zz: s_or_z, not Pi shapes
        EXPECT_EQ(finite, 1u); // a.tri
        EXPECT_TRUE(small_ts_matches_general("shoulders", engine, 7)) << "shoulders does not take the path";
    }
    // An input term that reads the output variable (NaN while the rules run, on both paths).
    const std::string reads_output = R"(FUNCTION_BLOCK t
VAR_INPUT a : REAL; END_VAR
VAR_OUTPUT z : REAL; END_VAR
FUZZIFY a
  RANGE := (0.000 .. 1.000);
  TERM f := Function a*0.5+z;
  TERM up := Ramp 0.000 1.000;
END_FUZZIFY
DEFUZZIFY z
  RANGE := (-10.000 .. 10.000);
  TERM k1 := Linear 0.000 1.000;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK
  RULE 1 : if a is f then z is k1
  RULE 2 : if a is up then z is k1
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
    const model::Engine engine = load_engine_text("reads_output.fcl", reads_output);
    ASSERT_FALSE(engine.inputs.empty());
    EXPECT_TRUE(compile(engine).data().small_ts_reads_output);
    EXPECT_TRUE(small_ts_matches_general("reads_output", engine, 5)) << "reads_output does not take the path";
}

TEST(SmallTakagiSugeno, WhichEnginesTakeThePath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    // One block of flat rules and one weighted output over Constant, Singleton or Linear terms
    // (it goes before the sparse evaluator, which then takes none of these). The others (several
    // outputs or blocks, hedges, weights, rules that read outputs, Tsukamoto, Function terms)
    // take the general path.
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
        "fuzzylite/takagi-sugeno/matlab/slcpp1.fcl",
        "fuzzylite/takagi-sugeno/matlab/sltbu_fl.fcl",
        "fuzzylite/takagi-sugeno/matlab/sugeno1.fcl",
        "fuzzylite/takagi-sugeno/matlab/tanksg.fcl",
        "fuzzylite/takagi-sugeno/matlab/tippersg.fcl",
        "fuzzylite/takagi-sugeno/octave/cubic_approximator.fcl",
        "fuzzylite/takagi-sugeno/octave/heart_disease_risk.fcl",
        "fuzzylite/takagi-sugeno/octave/linear_tip_calculator.fcl",
        "rules/auv/arbiter.fcl",
    };
    std::set<std::string> small;
    for (const auto& [name, model] : load_all())
        if (compile(model).data().small_ts) small.insert(name);
    for (const auto& name : expected) EXPECT_TRUE(small.count(name)) << name << " no longer takes the small Takagi-Sugeno path";
    for (const auto& name : small) EXPECT_TRUE(expected.count(name)) << name << " now takes the small Takagi-Sugeno path: add it here";
}

// Which engines take an evaluator made for their combination (detail::small_ts_fixed_kernels,
// by 1 + index), which the general version: every combination is taken by one engine at least.
TEST(SmallTakagiSugeno, WhichEnginesTakeAFixedEvaluator) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    const std::map<std::string, unsigned> expected{
        {"fuzzylite/takagi-sugeno/SimpleDimmer.fcl", 1},           // Triangle, one leaf, Constant
        {"fuzzylite/takagi-sugeno/octave/cubic_approximator.fcl", 2}, // Triangle, one leaf, Linear of 1
        {"fuzzylite/takagi-sugeno/octave/heart_disease_risk.fcl", 3}, // Trapezoid, MIN, Constant
        {"fuzzylite/takagi-sugeno/octave/linear_tip_calculator.fcl", 4}, // Trapezoid, MIN, zero Linear of 2
        {"fuzzylite/takagi-sugeno/ObstacleAvoidance.fcl", 5},      // Ramp, one leaf, Constant
        {"fuzzylite/takagi-sugeno/matlab/sltbu_fl.fcl", 6},        // S and Z, one leaf, Linear of 3
        {"fuzzylite/takagi-sugeno/matlab/slcpp1.fcl", 7},          // Pi, S and Z, one leaf, Linear of 7
        {"fuzzylite/takagi-sugeno/matlab/sugeno1.fcl", 8},         // Gaussian, one leaf, Linear of 1
        {"fuzzylite/takagi-sugeno/matlab/slcp1.fcl", 9},           // Gaussian, one leaf, Linear of 5
        {"fuzzylite/takagi-sugeno/matlab/tanksg.fcl", 10},         // Gaussian, PROD of 2, Constant
        {"fuzzylite/takagi-sugeno/matlab/fpeaks.fcl", 11},         // fractional Bell, PROD of 2, Linear of 2
        {"fuzzylite/takagi-sugeno/matlab/invkine1.fcl", 11},
        {"fuzzylite/takagi-sugeno/matlab/invkine2.fcl", 11},
        {"fuzzylite/takagi-sugeno/matlab/membrn1.fcl", 11},
        {"fuzzylite/takagi-sugeno/matlab/membrn2.fcl", 11},
        {"fuzzylite/takagi-sugeno/matlab/juggler.fcl", 12},        // whole Bell, PROD of 2, Linear of 2
        {"fuzzylite/takagi-sugeno/matlab/slbb.fcl", 13},           // whole Bell, PROD of 4, Linear of 4
        {"fuzzylite/takagi-sugeno/matlab/slcp.fcl", 13},
        {"fuzzylite/takagi-sugeno/matlab/tippersg.fcl", 14},       // Trapezoid and Gaussian, MAX, zero Linear of 2
    };
    std::map<std::string, unsigned> fixed;
    std::set<unsigned> taken;
    for (const auto& [name, model] : load_all()) {
        const CompiledEngine compiled = compile(model);
        if (!compiled.data().small_ts || compiled.data().small_ts_fixed == 0) continue;
        fixed[name] = compiled.data().small_ts_fixed;
        taken.insert(compiled.data().small_ts_fixed);
    }
    for (const auto& [name, index] : expected) {
        const auto it = fixed.find(name);
        EXPECT_TRUE(it != fixed.end() && it->second == index) << name << " no longer takes fixed evaluator " << index;
    }
    for (const auto& [name, index] : fixed) EXPECT_TRUE(expected.count(name)) << name << " now takes fixed evaluator " << index << ": add it here";
    EXPECT_EQ(taken.size(), std::size(detail::small_ts_fixed_kernels));
}

} // namespace

namespace {

// The rule-table evaluator (CompileOptions::rule_table_evaluation) against the general path (every
// other evaluator off) and against the sparse path: outputs, memberships, rule degrees, activated
// terms and the aggregated set bit-identical, on the same rows through one Workspace each.
TEST(RuleTableEvaluation, MatchesTheGeneralAndSparsePaths) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    const auto engines = load_all();
    std::size_t table_engines = 0;
    for (const auto& [name, model] : engines) {
        CompileOptions on, general, sparse;
        on.rule_table_evaluation = CompileOptions::RuleTable::always;
        general.rule_table_evaluation = sparse.rule_table_evaluation = CompileOptions::RuleTable::never;
        general.sparse_evaluation = CompileOptions::Sparse::never;
        general.small_takagi_sugeno = false;
        sparse.sparse_evaluation = CompileOptions::Sparse::always;
        const CompiledEngine fast = compile(model, on), slow = compile(model, general), other = compile(model, sparse);
        ASSERT_FALSE(slow.data().table) << name;
        ASSERT_FALSE(other.data().table) << name;
        if (!fast.data().table) continue;
        ASSERT_FALSE(fast.data().sparse || fast.data().small_ts) << name;
        ++table_engines;
        Workspace ws_fast(fast), ws_slow(slow), ws_other(other);
        std::vector<std::vector<double>> specials;
        for (const auto id : model.inputs) specials.push_back(special_values(model, model.variable(id)));
        std::mt19937_64 random(13);
        std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count()),
            out_other(fast.output_count());
        int mismatches = 0;
        for (int trial = 0; trial < 3000 && mismatches < 5; ++trial) {
            random_row(model, specials, random, in);
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(slow, in, out_slow, ws_slow);
            evaluate(other, in, out_other, ws_other);
            std::ostringstream where;
            where << name << " trial " << trial << " inputs";
            for (const double x : in) where << ' ' << x;
            const std::string at = where.str();
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                // The sparse path adds Takagi-Sugeno sums in another order.
                const bool ts = takagi_sugeno(model.variable(model.outputs[o]).defuzzifier);
                const bool ok = same_bits(out_fast[o], out_slow[o]) && (ts || same_bits(out_fast[o], out_other[o]));
                if (!ok) ++mismatches;
                EXPECT_TRUE(ok) << at << ": output " << o << " table " << out_fast[o] << " general " << out_slow[o]
                                << " sparse " << out_other[o];
                expect_same_activated(at, fast, ws_fast, slow, ws_slow, o);
                const auto& var = model.variable(model.outputs[o]);
                const double lo = std::isfinite(var.range_low) ? var.range_low : -1.0;
                const double hi = std::isfinite(var.range_high) ? var.range_high : 1.0;
                for (const double x : {lo, 0.3 * lo + 0.7 * hi, hi}) {
                    const double a = aggregated_membership(fast, ws_fast, o, x);
                    const double b = aggregated_membership(slow, ws_slow, o, x);
                    EXPECT_TRUE(same_bits(a, b)) << at << ": aggregated membership at " << x;
                }
            }
            if (!same_degrees_and_memberships(at, model, ws_fast, ws_slow)) ++mismatches;
        }
    }
    EXPECT_GT(table_engines, 20u);
}

TEST(RuleTableEvaluation, WhichEnginesTakeThePath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    // Enabled blocks of flat MIN, PROD or MAX rules with plain conclusions over the inputs, input
    // terms with known supports, exact piecewise-linear Mamdani outputs (MAX; MIN or PROD; COG,
    // COA or a maximum) of at most 64 terms. The others (NOT, hedges, weights, rules that read
    // outputs, other accumulations, Takagi-Sugeno, curved output terms, sampled defuzzifiers)
    // take the other paths.
    const std::set<std::string> expected{
        "fuzzylite/hybrid/ObstacleAvoidance.fcl",
        "fuzzylite/mamdani/ObstacleAvoidance.fcl",
        "fuzzylite/mamdani/SimpleDimmer.fcl",
        "fuzzylite/mamdani/matlab/shower.fcl",
        "fuzzylite/mamdani/matlab/tank.fcl",
        "fuzzylite/mamdani/matlab/tank2.fcl",
        "fuzzylite/mamdani/matlab/tipper.fcl",
        "fuzzylite/mamdani/matlab/tipper1.fcl",
        "jfuzzylogic/fcl/ip.fcl",
        "jfuzzylogic/fcl/qurat.fcl",
        "jfuzzylogic/fcl/s2.fcl",
        "jfuzzylogic/fcl/tipper.fcl",
        "jfuzzylogic/fcl/z.fcl",
        "jfuzzylogic/html/fcl/tipper.fcl",
        "jfuzzylogic/src/net/sourceforge/jFuzzyLogic/demo/dynamics/tipper.fcl",
        "jfuzzylogic/tests/junit_shashankrao.fcl",
        "jfuzzylogic/tests/junit_tipper.fcl",
        "jfuzzylogic/tests/tipper.fcl",
        "rules/auv/avoidance.fcl",
        "rules/auv/depth_paper.fcl",
        "rules/auv/heading.fcl",
        "rules/auv/pitch_paper.fcl",
        "rules/tipper.fcl",
    };
    std::set<std::string> table;
    for (const auto& [name, model] : load_all())
        if (compile(model).data().table) table.insert(name);
    for (const auto& name : expected) EXPECT_TRUE(table.count(name)) << name << " no longer takes the rule-table path";
    for (const auto& name : table) EXPECT_TRUE(expected.count(name)) << name << " now takes the rule-table path: add it here";
}

} // namespace

namespace {

// Engines written for the corners of the rule-table evaluator: three and four inputs (the
// odometer), PROD, rules with a subset of the inputs, two rules of one combination, OR rules,
// Ramp and Gaussian inputs (evaluated terms), several blocks, three outputs (one Takagi-Sugeno),
// NC and LOCK-RANGE, Points with vertical segments.
TEST(RuleTableEvaluation, MatchesTheGeneralPathOnItsCorners) {
    const std::vector<std::string> sources{
        R"(FUNCTION_BLOCK three
VAR_INPUT a : REAL; b : REAL; c : REAL; END_VAR
VAR_OUTPUT y : REAL; z : REAL; w : REAL; END_VAR
FUZZIFY a RANGE := (0 .. 10); TERM lo := (0, 1) (5, 0); TERM mid := (2, 0) (5, 1) (8, 0); TERM hi := (5, 0) (10, 1); END_FUZZIFY
FUZZIFY b RANGE := (-1 .. 1); TERM n := (-1, 1) (0, 1) (0, 0.5) (0.5, 0); TERM p := (0, 0) (0, 0.25) (1, 1); END_FUZZIFY
FUZZIFY c RANGE := (0 .. 4); TERM s := (0, 1) (2, 0); TERM l := (1, 0) (4, 1); END_FUZZIFY
DEFUZZIFY y RANGE := (0 .. 20); TERM t1 := (0, 0) (5, 1) (10, 0); TERM t2 := (5, 0) (10, 1) (15, 0); TERM t3 := (10, 0) (20, 1);
  METHOD : COG; DEFAULT := NC; LOCK : RANGE; END_DEFUZZIFY
DEFUZZIFY z RANGE := (0 .. 1); TERM u := (0, 1) (1, 0); TERM v := (0, 0) (1, 1); METHOD : MM; DEFAULT := 0.5; END_DEFUZZIFY
DEFUZZIFY w RANGE := (0 .. 10); TERM k1 := 2; TERM k2 := 7; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK r AND : PROD; OR : MAX; ACT : PROD; ACCU : MAX;
  RULE 1 : IF a IS lo AND b IS n AND c IS s THEN y IS t1, w IS k1;
  RULE 2 : IF a IS mid AND b IS n AND c IS l THEN y IS t2, z IS u;
  RULE 3 : IF a IS hi AND b IS p AND c IS l THEN y IS t3;
  RULE 4 : IF a IS hi AND b IS p AND c IS l THEN z IS v;
  RULE 5 : IF a IS mid THEN y IS t2, w IS k2;
  RULE 6 : IF b IS p AND a IS lo THEN z IS v;
  RULE 7 : IF a IS lo OR c IS l THEN z IS u, w IS k2;
  RULE 8 : IF a IS mid AND a IS hi THEN y IS t3;
END_RULEBLOCK
END_FUNCTION_BLOCK
)",
        R"(FUNCTION_BLOCK four
VAR_INPUT a : REAL; b : REAL; c : REAL; d : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY a RANGE := (0 .. 1); TERM l := RAMP 1 0; TERM r := RAMP 0 1; END_FUZZIFY
FUZZIFY b RANGE := (0 .. 1); TERM l := TRIAN 0 0 0.6; TERM r := TRAPE 0.3 0.7 1 1; END_FUZZIFY
FUZZIFY c RANGE := (0 .. 1); TERM g := GAUSS 0.5 0.2; TERM h := TRIAN 0.2 0.5 0.8; END_FUZZIFY
FUZZIFY d RANGE := (0 .. 1); TERM l := TRAPE -1 0 0.2 0.5; TERM r := TRIAN 0.4 1 1; END_FUZZIFY
DEFUZZIFY y RANGE := (0 .. 1); TERM a := TRIAN 0 0.25 0.5; TERM b := TRIAN 0.25 0.5 0.75; TERM c := TRAPE 0.5 0.75 1 1;
  METHOD : COA; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK one AND : MIN; ACT : MIN; ACCU : MAX;
  RULE 1 : IF a IS l AND b IS l AND c IS g AND d IS l THEN y IS a;
  RULE 2 : IF a IS r AND b IS r AND c IS h AND d IS r THEN y IS c;
  RULE 3 : IF a IS r AND b IS l AND c IS g AND d IS r THEN y IS b;
END_RULEBLOCK
RULEBLOCK two AND : MIN; ACT : MIN; ACCU : MAX;
  RULE 1 : IF c IS h THEN y IS b;
  RULE 2 : IF d IS l AND a IS r THEN y IS a;
END_RULEBLOCK
END_FUNCTION_BLOCK
)",
    };
    for (const auto& text : sources) {
        SourceManager sources_manager;
        DiagnosticBag diags;
        const SourceFile& file = sources_manager.add("corner.fcl", text);
        LoadOptions options;
        options.lint = false;
        auto library = load_model(file, diags, options);
        std::ostringstream rendered;
        render_text(rendered, diags.diagnostics(), sources_manager);
        ASSERT_TRUE(library.has_value()) << rendered.str();
        const model::Engine& model = library->engines.front();
        CompileOptions on, general;
        on.rule_table_evaluation = CompileOptions::RuleTable::always;
        general.rule_table_evaluation = CompileOptions::RuleTable::never;
        general.sparse_evaluation = CompileOptions::Sparse::never;
        general.small_takagi_sugeno = false;
        const CompiledEngine fast = compile(model, on), slow = compile(model, general);
        ASSERT_TRUE(fast.data().table) << model.name;
        std::uint32_t widest = 0;
        for (const auto& g : fast.data().table_groups) widest = std::max(widest, g.dim_count);
        EXPECT_GE(widest, 3u) << model.name;
        int taken = 0, finite = 0;
        Workspace ws_fast(fast), ws_slow(slow);
        std::vector<std::vector<double>> specials;
        for (const auto id : model.inputs) specials.push_back(special_values(model, model.variable(id)));
        std::mt19937_64 random(17);
        std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
        int mismatches = 0;
        for (int trial = 0; trial < 20000 && mismatches < 5; ++trial) {
            random_row(model, specials, random, in);
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(slow, in, out_slow, ws_slow);
            taken += ws_fast.data().sparse_last ? 1 : 0;
            finite += std::isfinite(out_fast[0]) && out_fast[0] != 0.0 ? 1 : 0;
            std::ostringstream where;
            where << model.name << " trial " << trial << " inputs";
            for (const double x : in) where << ' ' << x;
            const std::string at = where.str();
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                const bool ok = same_bits(out_fast[o], out_slow[o]);
                if (!ok) ++mismatches;
                EXPECT_TRUE(ok) << at << ": output " << o << " table " << out_fast[o] << " general " << out_slow[o];
                expect_same_activated(at, fast, ws_fast, slow, ws_slow, o);
            }
            if (!same_degrees_and_memberships(at, model, ws_fast, ws_slow)) ++mismatches;
        }
        // The path runs (NaN inputs leave it), and rules fire.
        EXPECT_GT(taken, 15000) << model.name;
        EXPECT_GT(finite, 5000) << model.name;
    }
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

// FCL text in a dialect, without lint; a failure (with the diagnostics) when it does
// not load.
std::optional<CompiledEngine> load_in(const std::string& text, const std::string& name, model::Dialect dialect) {
    SourceManager sources;
    DiagnosticBag diags;
    LoadOptions options;
    options.dialect = dialect;
    options.lint = false;
    auto loaded = load_string(text, name, sources, diags, options);
    if (!loaded) {
        std::ostringstream why;
        render_text(why, diags.diagnostics(), sources);
        ADD_FAILURE() << why.str();
    }
    return loaded;
}

std::optional<CompiledEngine> load_fuzzylite(const std::string& text, const std::string& name) {
    return load_in(text, name, model::Dialect::fuzzylite);
}

// `trials` random rows through the weighted evaluator (fast) and the general path (slow):
// outputs, activated terms and rule degrees bit-identical; then row_check(at, ws_fast, ws_slow)
// for each row.
template <typename RowCheck>
void expect_weighted_rows_match(const model::Engine& model, std::uint64_t seed, int trials, RowCheck row_check) {
    CompileOptions off;
    off.weighted_outputs = false;
    const CompiledEngine fast = compile(model), slow = compile(model, off);
    ASSERT_TRUE(fast.data().weighted);
    ASSERT_FALSE(slow.data().weighted);
    Workspace ws_fast(fast), ws_slow(slow);
    const auto specials = input_specials(model);
    std::mt19937_64 random(seed);
    std::vector<double> in(fast.input_count()), out_fast(fast.output_count()), out_slow(fast.output_count());
    for (int trial = 0; trial < trials; ++trial) {
        random_row(model, specials, random, in);
        evaluate(fast, in, out_fast, ws_fast);
        evaluate(slow, in, out_slow, ws_slow);
        std::ostringstream where;
        where << "trial " << trial << " inputs";
        for (const double x : in) where << ' ' << x;
        const std::string at = where.str();
        for (std::size_t o = 0; o < out_fast.size(); ++o) {
            ASSERT_TRUE(same_bits(out_fast[o], out_slow[o]))
                << at << ": output " << o << ' ' << out_fast[o] << " vs " << out_slow[o];
            const auto af = activated_terms(fast, ws_fast, o), as = activated_terms(slow, ws_slow, o);
            ASSERT_EQ(af.size(), as.size()) << at;
            for (std::size_t k = 0; k < af.size(); ++k) {
                EXPECT_EQ(af[k].term, as[k].term) << at;
                EXPECT_TRUE(same_bits(af[k].degree, as[k].degree)) << at;
            }
        }
        const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
        for (std::size_t r = 0; r < rf.size(); ++r) ASSERT_TRUE(same_bits(rf[r], rs[r])) << at << ": rule " << r;
        row_check(at, ws_fast, ws_slow);
    }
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
        const auto loaded = load_fuzzylite(std::string(head) + block, "weighted.fcl");
        ASSERT_TRUE(loaded.has_value());
        expect_weighted_rows_match(loaded->model(), 17, 3000, [](const std::string&, const Workspace&, const Workspace&) {});
    }
}

// Bells and Gaussians, which slot_membership and the weighted evaluator compute from the
// parameters copied into detail::Term (Term::Kind::bell, gaussian) instead of through
// shapes::evaluate: height·eval::membership's bits on every path, at the degenerate parameters
// too (a denormal width, an sd whose square underflows, a denormal or huge sd, zero, negative,
// fractional and large slopes).
// Tsukamoto rules of several plain conclusions (WeightedRule::inverses) next to hedged and
// weighted ones: the weighted evaluator gives the general path's bits.
TEST(WeightedOutputs, CurvedTermsAndTsukamotoConclusionsMatchTheGeneralPath) {
    const std::string text = R"(
FUNCTION_BLOCK curved
VAR_INPUT b : REAL; g : REAL; m : REAL; END_VAR
VAR_OUTPUT t : REAL; s : REAL; END_VAR
FUZZIFY b
  RANGE := (-10.000 .. 10.000);
  TERM b1 := Bell -10.000 5.000 3.000;
  TERM b2 := Bell 0.000 5.000 0.250 0.500;
  TERM b3 := Bell 10.000 5.000 40.000;
  TERM b4 := Bell 2.000 1e-310 1.000;
  TERM b5 := Bell -3.000 2.000 0.000;
  TERM b6 := Bell 1.000 3.000 -1.000;
  TERM b7 := Bell 4.000 1.500 1.700;
END_FUZZIFY
FUZZIFY g
  RANGE := (-10.000 .. 10.000);
  TERM g1 := Gaussian -5.000 3.000;
  TERM g2 := Gaussian 0.000 1e-300;
  TERM g3 := Gaussian 1.000 1e-310 0.750;
  TERM g4 := Gaussian 2.000 1e300;
END_FUZZIFY
FUZZIFY m
  RANGE := (0.000 .. 10.000);
  TERM lo := Triangle 0.000 0.000 10.000;
  TERM mid := Bell 5.000 2.000 2.000;
  TERM hi := Gaussian 10.000 3.000;
END_FUZZIFY
DEFUZZIFY t
  RANGE := (0.000 .. 1.000);
  TERM up := Sigmoid 0.500 20.000;
  TERM fall := Sigmoid 0.500 -20.000;
  TERM flat := Sigmoid 0.500 0.000;
  TERM ramp := Ramp 0.900 0.100;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
DEFUZZIFY s
  RANGE := (0.000 .. 1.000);
  TERM rise := SShape 0.100 0.700;
  TERM drop := ZShape 0.200 0.800;
  TERM bend := Concave 0.400 0.600;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK
  AND : PROD;
  OR : MAX;
  RULE 1 : if b is b1 and g is g1 then t is up and s is rise
  RULE 2 : if b is b2 or m is mid then t is fall and s is drop and t is ramp
  RULE 3 : if b is b3 and g is g2 then t is flat and s is bend with 0.500
  RULE 4 : if b is b4 and g is g3 then t is ramp and s is very rise
  RULE 5 : if b is b5 and m is hi then t is up
  RULE 6 : if b is b6 and g is g4 then s is bend and t is fall
  RULE 7 : if b is b7 or m is lo then s is drop and t is up
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
    const auto loaded = load_fuzzylite(text, "curved.fcl");
    ASSERT_TRUE(loaded.has_value());
    const model::Engine& model = loaded->model();
    const CompiledEngine fast = compile(model);
    using Kind = detail::Term::Kind;
    // b and g take the weighted evaluator's one-kind loops, m slot_membership.
    EXPECT_EQ(fast.data().weighted_input_kinds, (std::vector<Kind>{Kind::bell, Kind::gaussian, Kind::other}));
    const auto inverses = std::count_if(fast.data().weighted_rules.begin(), fast.data().weighted_rules.end(),
                                        [](const detail::WeightedRule& r) { return r.inverses; });
    EXPECT_EQ(inverses, 5); // rules 1, 2, 3 (at its weight), 6 and 7; 4 is hedged, 5 simple
    expect_weighted_rows_match(model, 23, 4000, [&](const std::string& at, const Workspace& ws_fast, const Workspace& ws_slow) {
        const auto values = ws_slow.variable_values();
        for (const auto id : model.inputs) {
            const auto& var = model.variable(id);
            const double x = values[model::index(id)];
            for (std::size_t k = 0; k < var.terms.size(); ++k) {
                const auto tid = static_cast<model::TermId>(k);
                const double expected = var.terms[k].height * eval::membership(var.terms[k].shape, x);
                EXPECT_TRUE(same_bits(ws_slow.membership(id, tid), expected))
                    << at << ": " << var.name << '.' << var.terms[k].name << " general " << ws_slow.membership(id, tid)
                    << " vs " << expected;
                EXPECT_TRUE(same_bits(ws_fast.membership(id, tid), expected))
                    << at << ": " << var.name << '.' << var.terms[k].name << " weighted " << ws_fast.membership(id, tid)
                    << " vs " << expected;
            }
        }
    });
}

// Rules whose conclusions are all plain Tsukamoto ones (CompileOptions::weighted_inverses): the
// conclusions fired output by output after the rules, by runs of one inverse kind, give the general
// path's bits. Several outputs, one concluded twice by a rule, kinds alternating within an output
// (runs), rules a zero Triangle membership skips, an output no rule writes, NC and LOCK defaults,
// in fuzzylite's dialect (threshold 1e-6: Sigmoids without the test at 0) and in IEC's
// (threshold 0).
TEST(WeightedOutputs, InverseFormMatchesTheGeneralPath) {
    const std::string text = R"(
FUNCTION_BLOCK inverses
VAR_INPUT u : REAL; v : REAL; END_VAR
VAR_OUTPUT a : REAL; b : REAL; c : REAL; e : REAL; END_VAR
FUZZIFY u
  RANGE := (0.000 .. 10.000);
  TERM low := Triangle 0.000 0.000 6.000;
  TERM mid := Triangle 2.000 5.000 8.000;
  TERM high := Triangle 4.000 10.000 10.000;
END_FUZZIFY
FUZZIFY v
  RANGE := (-10.000 .. 10.000);
  TERM small := Bell -10.000 5.000 3.000;
  TERM large := Bell 10.000 5.000 2.000;
END_FUZZIFY
DEFUZZIFY a
  RANGE := (0.000 .. 1.000);
  TERM r1 := Ramp 0.100 0.900;
  TERM s1 := Sigmoid 0.500 20.000;
  TERM s2 := Sigmoid 0.400 -15.000;
  TERM r2 := Ramp 0.800 0.200;
  METHOD : COGS;
  DEFAULT := nan | NC;
END_DEFUZZIFY
DEFUZZIFY b
  RANGE := (0.000 .. 1.000);
  TERM z := ZShape 0.200 0.800;
  TERM s := SShape 0.100 0.700;
  TERM k := Concave 0.400 0.600;
  TERM k2 := Concave 0.700 0.500;
  TERM back := SShape 0.500 0.500;
  TERM zback := ZShape 0.400 0.400;
  METHOD : COGS;
  DEFAULT := 0.250;
  LOCK : RANGE;
END_DEFUZZIFY
DEFUZZIFY c
  RANGE := (0.000 .. 1.000);
  TERM s := Sigmoid 0.300 10.000;
  METHOD : COGS;
  DEFAULT := nan;
END_DEFUZZIFY
DEFUZZIFY e
  RANGE := (0.000 .. 1.000);
  TERM r := Ramp 0.000 1.000;
  METHOD : COGS;
  DEFAULT := 0.500;
END_DEFUZZIFY
RULEBLOCK
  AND : MIN;
  OR : MAX;
  RULE 1 : if u is low then a is r1 and b is z and a is s1
  RULE 2 : if u is mid and v is small then b is s and a is s2 and c is s
  RULE 3 : if u is high or v is large then a is r2 and b is k and b is z
  RULE 4 : if u is mid and u is high then b is back and b is k2 and a is s1
  RULE 5 : if v is small then c is s and b is s and b is zback and a is r1
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
    for (const auto dialect : {model::Dialect::fuzzylite, model::Dialect::iec}) {
        const auto loaded = load_in(text, "inverses.fcl", dialect);
        ASSERT_TRUE(loaded.has_value());
        const model::Engine& model = loaded->model();
        const CompiledEngine fast = compile(model);
        ASSERT_TRUE(fast.data().weighted_inverse);
        CompileOptions rule_by_rule;
        rule_by_rule.weighted_inverses = false;
        EXPECT_FALSE(compile(model, rule_by_rule).data().weighted_inverse);
        EXPECT_TRUE(compile(model, rule_by_rule).data().weighted);
        using Kind = detail::WeightedInverseRun::Kind;
        const Kind sigmoid = dialect == model::Dialect::fuzzylite ? Kind::sigmoid_above : Kind::sigmoid;
        std::vector<Kind> kinds;
        for (const auto& run : fast.data().weighted_inverse_runs) kinds.push_back(run.kind);
        // a: r1 | s1 s2 | r2 | s1 | r1; b: z s | k | z | back | k2 | s | zback; c: s s; e: nothing. The
        // shapes with start < end have their second root past the shape (one run for Z and S), back
        // and zback (start = end) not.
        EXPECT_EQ(kinds, (std::vector<Kind>{Kind::ramp, sigmoid, Kind::ramp, sigmoid, Kind::ramp, Kind::shape_past,
                                            Kind::concave, Kind::shape_past, Kind::s_shape, Kind::concave,
                                            Kind::shape_past, Kind::z_shape, sigmoid}));
        EXPECT_EQ(fast.data().weighted_inverses.size(), 16u);
        EXPECT_NE(fast.data().weighted_rules[0].guard, 0u); // rule 1 is skipped where u is not low
        expect_weighted_rows_match(model, 29, 6000, [](const std::string&, const Workspace&, const Workspace&) {});
    }
}

// The inverse form's own evaluator for one-leaf rules (CompileOptions::weighted_inverse_leaves):
// Bells sharing the whole exponents 2, 4, 6 and 8 (the constant cases); inputs of Bells with mixed
// exponents, a fractional one and a zero width (weighted_bell_memberships); Gaussian and Triangle
// inputs (weighted_other_memberships); a weighted sum, NC, DEFAULT, an output no rule writes, a
// disabled one and one that LOCK-RANGE clamps: the general path's bits, in fuzzylite's and IEC's
// dialects.
TEST(WeightedOutputs, InverseLeavesMatchTheGeneralPath) {
    const std::string text = R"(
FUNCTION_BLOCK leaves
VAR_INPUT a : REAL; b : REAL; c : REAL; d : REAL; e : REAL; g : REAL; t : REAL; h : REAL; END_VAR
VAR_OUTPUT r : REAL; s : REAL; z : REAL; lk : REAL; k : REAL; n : REAL; off : REAL; END_VAR
FUZZIFY a RANGE := (-10 .. 10); TERM small := Bell -10 5 3; TERM medium := Bell 0 5 3; TERM large := Bell 10 5 3; END_FUZZIFY
FUZZIFY b RANGE := (-10 .. 10); TERM small := Bell -5 4 1; TERM large := Bell 5 4 1; END_FUZZIFY
FUZZIFY c RANGE := (-10 .. 10); TERM small := Bell -5 4 2; TERM large := Bell 5 1e-300 2; END_FUZZIFY
FUZZIFY d RANGE := (-10 .. 10); TERM small := Bell -5 3 4; TERM large := Bell 5 3 4 0.5; END_FUZZIFY
FUZZIFY e RANGE := (-10 .. 10); TERM mixed := Bell -5 3 1; TERM other := Bell 5 3 3; TERM frac := Bell 0 3 0.75; END_FUZZIFY
FUZZIFY g RANGE := (0 .. 10); TERM low := Gaussian 0 3; TERM high := Gaussian 10 3; END_FUZZIFY
FUZZIFY t RANGE := (0 .. 10); TERM low := Triangle 0 0 6; TERM high := Triangle 4 10 10; END_FUZZIFY
FUZZIFY h RANGE := (-1 .. 1); TERM zero := Bell 0 1 3; TERM one := Bell 1 1 3; END_FUZZIFY
DEFUZZIFY r RANGE := (0 .. 1); TERM up := Ramp 0.1 0.9; TERM down := Ramp 0.8 0.2; METHOD : COGS; DEFAULT := nan | NC; END_DEFUZZIFY
DEFUZZIFY s RANGE := (0.02 .. 1); TERM up := Sigmoid 0.5 30; TERM down := Sigmoid 0.4 -30; METHOD : COGSS; DEFAULT := nan;
  END_DEFUZZIFY
DEFUZZIFY z RANGE := (0 .. 1); TERM z := ZShape 0.3 0.6; TERM s := SShape 0 0.25; TERM back := SShape 0.5 0.5; METHOD : COGS;
  DEFAULT := 0.25; LOCK : RANGE; END_DEFUZZIFY
DEFUZZIFY lk RANGE := (0 .. 1); TERM c := SShape 0.7 1; METHOD : COGS; DEFAULT := nan; LOCK : RANGE; END_DEFUZZIFY
DEFUZZIFY k RANGE := (0 .. 1); TERM k := Concave 0.5 0.4; TERM k2 := Concave 0.24 0.25; METHOD : COGS; DEFAULT := nan; END_DEFUZZIFY
DEFUZZIFY n RANGE := (0 .. 1); TERM r := Ramp 0 1; METHOD : COGS; DEFAULT := 0.5; END_DEFUZZIFY
DEFUZZIFY off RANGE := (0 .. 1); TERM r := Ramp 0 1; METHOD : COGS; DEFAULT := 0.75; END_DEFUZZIFY
RULEBLOCK
  RULE 1 : if a is small then r is up and s is up and z is s and k is k and off is r
  RULE 2 : if a is medium then r is down and s is down and z is z and k is k2
  RULE 3 : if a is large then r is up and s is up and z is back and k is k and lk is c
  RULE 4 : if b is small then s is down and z is z
  RULE 5 : if b is large then r is down and k is k2
  RULE 6 : if c is small then s is up and z is s
  RULE 7 : if c is large then k is k and r is up
  RULE 8 : if d is small then z is back and s is down
  RULE 9 : if d is large then r is up and s is down
  RULE 10 : if e is mixed then s is up and k is k2
  RULE 11 : if e is frac then z is z and r is down
  RULE 12 : if g is low then r is down and s is down
  RULE 13 : if g is high then k is k and z is s
  RULE 14 : if t is low then lk is c and off is r
  RULE 15 : if t is high then s is up and r is up
  RULE 16 : if h is zero then k is k2 and r is down
  RULE 17 : if h is one then z is z and s is down
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
    for (const auto dialect : {model::Dialect::fuzzylite, model::Dialect::iec}) {
        const auto loaded = load_in(text, "leaves.fcl", dialect);
        ASSERT_TRUE(loaded.has_value());
        model::Engine model = loaded->model();
        for (model::Variable& v : model.variables) {
            if (v.name == "off") v.enabled = false;
            // A width of 0, which check rejects: NaN at its center.
            if (v.name == "h") std::get<model::Bell>(v.terms[0].shape).width = 0.0;
        }
        const CompiledEngine fast = compile(model);
        ASSERT_TRUE(fast.data().weighted_inverse);
        // a: exponent 6; b: 2; c: 4 (with a tiny width); d: 8 (the second Bell's height 0.5);
        // e: mixed; g, t: not Bells; h: a zero width.
        EXPECT_EQ(fast.data().weighted_inverse_bell_whole, (std::vector<std::uint8_t>{6, 2, 4, 8, 0, 0, 0, 0}));
        EXPECT_EQ(fast.data().weighted_inverse_leaves.size(), 17u);
        CompileOptions without;
        without.weighted_inverse_leaves = false;
        const CompiledEngine other = compile(model, without);
        EXPECT_TRUE(other.data().weighted_inverse);
        EXPECT_TRUE(other.data().weighted_inverse_leaves.empty());
        expect_weighted_rows_match(model, 37, 8000, [](const std::string&, const Workspace&, const Workspace&) {});
    }
}

// The Sigmoid inverse above 1e-6 with its test written without is_eq
// (eval::inverse::sigmoid_above_macheps) gives sigmoid_prepared's results bit for bit, at the
// boundaries too.
TEST(WeightedOutputs, SigmoidInverseTestsAreIsEq) {
    namespace inv = eval::inverse;
    const auto reference = [](double w) {
        if (inv::is_eq(w, 1.0)) return 0.75;
        if (inv::is_eq(w, 0.0)) return 0.25;
        return 0.5 + eval::fast_log(1.0 / w - 1.0) / -20.0;
    };
    const double eps = inv::macheps, inf = std::numeric_limits<double>::infinity();
    std::vector<double> ws{0.0, -0.0, 1.0, eps, -eps, 1.0 + eps, 1.0 - eps, std::nextafter(eps, 0.0),
                           std::nextafter(eps, 1.0), std::nextafter(1.0 - eps, 0.0), std::nextafter(1.0 - eps, 1.0),
                           std::nextafter(1.0 + eps, 2.0), std::nextafter(1.0 + eps, 0.0), 4.9e-324, 0.5, 2.0, -1.0, inf,
                           -inf, std::numeric_limits<double>::quiet_NaN()};
    std::mt19937_64 random(31);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 20000; ++k) ws.push_back(k % 2 == 0 ? unit(random) : std::ldexp(unit(random), -static_cast<int>(k % 40)));
    int above = 0;
    for (const double w : ws) {
        EXPECT_TRUE(same_bits(inv::sigmoid_prepared(0.5, -20.0, 0.25, 0.75, w), reference(w))) << w;
        if (!(w > eps)) continue;
        ++above;
        EXPECT_TRUE(same_bits(inv::sigmoid_above_macheps(0.5, -20.0, 0.75, w), reference(w))) << w;
    }
    EXPECT_GT(above, 10000);
}

// Rules skipped at a zero membership (CompileOptions::skip_zero_rules): every T-norm over hedged
// Triangle and Trapezoid leaves, a `not` and an `any` leaf (which do not keep 0), fuzzylite's
// carried conclusion hedges. Skipping on, off and the general path give the same bits.
TEST(WeightedOutputs, SkippedRulesMatchTheGeneralPath) {
    // Compact, one statement group per line.
    const char* head = R"(
FUNCTION_BLOCK skipping
VAR_INPUT u : REAL; v : REAL; END_VAR VAR_OUTPUT z : REAL; y : REAL; END_VAR
FUZZIFY u RANGE := (0 .. 10); TERM low := Trapezoid 0 0 2 6; TERM mid := Triangle 0 5 8;
  TERM high := Trapezoid 4 8 10 10 0.75; END_FUZZIFY
FUZZIFY v RANGE := (0 .. 10); TERM low := Triangle 0 0 6; TERM high := Triangle 4 10 10; END_FUZZIFY
DEFUZZIFY z RANGE := (0 .. 20); TERM small := 5; TERM big := 15; METHOD : COGS; DEFAULT := nan; END_DEFUZZIFY
DEFUZZIFY y RANGE := (0 .. 20); TERM small := 2; TERM big := Linear 1 1 0; METHOD : COGSS; DEFAULT := nan; END_DEFUZZIFY
RULEBLOCK
)";
    const char* rules = R"(
  RULE 1 : if u is extremely low and v is very low then z is extremely small and y is very small
  RULE 2 : if u is mid and v is somewhat high then z is big and y is big
  RULE 3 : if u is very very high and v is seldom low and u is mid then z is small and y is very big
  RULE 4 : if u is not low and v is high then z is big
  RULE 5 : if u is any and v is very high then y is small
  RULE 6 : if u is seldom mid then z is very big with 0.500
  RULE 7 : if u is high and v is low then z is small and y is small
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
    for (const char* norm : {"MIN", "PROD", "BDIF", "DPROD", "EPROD", "HPROD", "NMIN"}) {
        SourceManager sources;
        DiagnosticBag diags;
        LoadOptions options;
        options.dialect = model::Dialect::fuzzylite;
        options.lint = false;
        const auto loaded = load_string(std::string(head) + "  AND : " + norm + ";" + rules, "skipping.fcl", sources,
                                        diags, options);
        ASSERT_TRUE(loaded.has_value()) << norm << ": " << diags.diagnostics().size() << " diagnostics";
        const model::Engine& model = loaded->model();
        CompileOptions general, unskipped;
        general.weighted_outputs = false;
        unskipped.skip_zero_rules = false;
        const CompiledEngine fast = compile(model), plain = compile(model, unskipped), slow = compile(model, general);
        ASSERT_TRUE(fast.data().weighted && plain.data().weighted) << norm;
        const auto guarded = [](const CompiledEngine& e) {
            return std::count_if(e.data().weighted_rules.begin(), e.data().weighted_rules.end(),
                                 [](const detail::WeightedRule& r) { return r.guard != 0; });
        };
        // Rules 1, 2, 3, 6 and 7 have leaves that keep 0; 4 (a `not` beside a plain leaf) and 5 too.
        EXPECT_EQ(guarded(fast), 7) << norm;
        EXPECT_EQ(guarded(plain), 0) << norm;
        const std::vector<std::vector<double>> specials = input_specials(model);
        std::mt19937_64 random(19);
        Workspace ws_fast(fast), ws_plain(plain), ws_slow(slow);
        std::vector<double> in(fast.input_count());
        std::vector<double> out_fast(fast.output_count()), out_plain(out_fast), out_slow(out_fast);
        int skipped = 0;
        for (int trial = 0; trial < 3000; ++trial) {
            random_row(model, specials, random, in);
            // ±0 inputs: u is mid at −0 is (−0 − 0)/5 = −0, a zero the guards do not cover.
            if (trial % 7 == 0) in[trial % 2] = (trial % 3 == 0) ? -0.0 : 0.0;
            evaluate(fast, in, out_fast, ws_fast);
            evaluate(plain, in, out_plain, ws_plain);
            evaluate(slow, in, out_slow, ws_slow);
            for (std::size_t o = 0; o < out_fast.size(); ++o) {
                ASSERT_TRUE(same_bits(out_fast[o], out_slow[o]))
                    << norm << " trial " << trial << " inputs " << in[0] << ' ' << in[1] << ": output " << o << ' '
                    << out_fast[o] << " vs " << out_slow[o];
                ASSERT_TRUE(same_bits(out_plain[o], out_slow[o])) << norm << " trial " << trial << ": output " << o;
                const auto af = activated_terms(fast, ws_fast, o), as = activated_terms(slow, ws_slow, o);
                ASSERT_EQ(af.size(), as.size()) << norm << " trial " << trial;
                for (std::size_t k = 0; k < af.size(); ++k) {
                    EXPECT_EQ(af[k].term, as[k].term);
                    EXPECT_TRUE(same_bits(af[k].degree, as[k].degree));
                }
            }
            const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
            for (std::size_t r = 0; r < rf.size(); ++r) {
                ASSERT_TRUE(same_bits(rf[r], rs[r])) << norm << " trial " << trial << " rule " << r << ' ' << rf[r] << " vs " << rs[r];
                skipped += rf[r] == 0.0 ? 1 : 0;
            }
        }
        // Zeros are common on these supports: the skipping is exercised.
        EXPECT_GT(skipped, 3000) << norm;
    }
}

// Inputs of one kind each (Triangles, one with a height below 1; Trapezoids) and one of two kinds
// that no guarded rule reads: the zero-rule masks are ORed while those inputs are fuzzified
// (weighted_fused_guards), a unit input's terms outside their supports are +0 without their
// formula, a skipped rule's degree is cleared only when the last evaluation may have left another
// value (weighted_written; NaN inputs between, which take the general path), and `any` leaves
// whose hedges give 1 read the constant-1 slot. Bit-identical to the general path, memberships too.
TEST(WeightedOutputs, FusedZeroMasksAndAnyLeavesMatchTheGeneralPath) {
    const char* text = R"(
FUNCTION_BLOCK fused
VAR_INPUT u : REAL; v : REAL; s : REAL; END_VAR VAR_OUTPUT z : REAL; y : REAL; END_VAR
FUZZIFY u RANGE := (-4 .. 10); TERM low := Triangle -4 0 4; TERM mid := Triangle 0 5 8 0.75; TERM high := Triangle 4 8 10; END_FUZZIFY
FUZZIFY v RANGE := (-2 .. 10); TERM low := Trapezoid -2 0 2 6; TERM high := Trapezoid 0 8 10 10; END_FUZZIFY
FUZZIFY s RANGE := (0 .. 10); TERM a := Triangle 0 2 6; TERM b := Trapezoid 4 6 8 10; END_FUZZIFY
DEFUZZIFY z RANGE := (0 .. 20); TERM small := 5; TERM big := 15; METHOD : COGS; DEFAULT := nan | NC; END_DEFUZZIFY
DEFUZZIFY y RANGE := (0 .. 20); TERM small := 2; TERM big := Function u + v; METHOD : COGS; DEFAULT := nan; END_DEFUZZIFY
RULEBLOCK
  AND : PROD;
  RULE 1 : if u is low then z is small
  RULE 2 : if u is mid and v is high then z is big
  RULE 3 : if u is very high and v is low then y is big
  RULE 4 : if u is any then y is small and z is small
  RULE 5 : if v is any and u is high then z is big
  RULE 6 : if u is not any then y is big
  RULE 7 : if u is high then y is small
  RULE 8 : if v is low then z is small
  RULE 9 : if s is not a then z is big
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
    const auto loaded = load_fuzzylite(text, "fused.fcl");
    const model::Engine& model = loaded->model();
    const CompiledEngine fast = compile(model);
    ASSERT_TRUE(fast.data().weighted);
    EXPECT_TRUE(fast.data().weighted_fused_guards);
    EXPECT_EQ(fast.data().weighted_unit_inputs, (std::vector<std::uint8_t>{1, 1, 0}));
    // `u is any` and `v is any` read the constant-1 slot; `u is not any` is computed.
    const auto one_slot = static_cast<std::uint32_t>(fast.data().terms.size());
    EXPECT_EQ(std::count(fast.data().weighted_slots.begin(), fast.data().weighted_slots.end(), one_slot), 2);
    EXPECT_EQ(fast.data().weighted_hedged.size(), 3u); // not any, very high, not a
    expect_weighted_rows_match(model, 29, 6000, [&](const std::string& at, const Workspace& ws_fast, const Workspace& ws_slow) {
        for (const auto id : model.inputs) {
            const auto& var = model.variable(id);
            for (std::size_t k = 0; k < var.terms.size(); ++k) {
                const auto tid = static_cast<model::TermId>(k);
                EXPECT_TRUE(same_bits(ws_fast.membership(id, tid), ws_slow.membership(id, tid)))
                    << at << ": " << var.name << '.' << var.terms[k].name;
            }
        }
    });
    // ±0 inputs (a −0 membership, (−0 − 0)/5 for u is mid, which no mask may skip) between
    // others, in one workspace, so that the degrees left by the rows before them matter.
    CompileOptions off;
    off.weighted_outputs = false;
    const CompiledEngine slow = compile(model, off);
    Workspace ws_fast(fast), ws_slow(slow);
    std::vector<double> out_fast(2), out_slow(2);
    const double xs[] = {-0.0, 0.0, 1.0, 5.0, 7.5, -3.0, std::numeric_limits<double>::quiet_NaN(), 9.0};
    for (const double u : xs)
        for (const double v : xs)
            for (const double w : {0.0, 3.0, 5.0}) {
                const std::vector<double> in = {u, v, w};
                evaluate(fast, in, out_fast, ws_fast);
                evaluate(slow, in, out_slow, ws_slow);
                for (std::size_t o = 0; o < 2; ++o)
                    EXPECT_TRUE(same_bits(out_fast[o], out_slow[o])) << u << ' ' << v << ' ' << w << ": output " << o;
                const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
                for (std::size_t r = 0; r < rf.size(); ++r)
                    EXPECT_TRUE(same_bits(rf[r], rs[r])) << u << ' ' << v << ' ' << w << ": rule " << r << ' ' << rf[r] << " vs " << rs[r];
            }
}

// More than 64 rules: the skipped rules are found 64 at a time (two chunks here).
TEST(WeightedOutputs, SkippedRulesBeyondSixtyFourMatchTheGeneralPath) {
    const char* terms[] = {"low", "mid", "high"};
    const char* hedges[] = {"", "very ", "extremely ", "somewhat ", "not "};
    std::ostringstream text;
    text << R"(
FUNCTION_BLOCK many
VAR_INPUT u : REAL; v : REAL; END_VAR VAR_OUTPUT z : REAL; END_VAR
FUZZIFY u RANGE := (0 .. 10); TERM low := Trapezoid 0 0 2 6; TERM mid := Triangle 2 5 8;
  TERM high := Trapezoid 4 8 10 10; END_FUZZIFY
FUZZIFY v RANGE := (0 .. 10); TERM low := Triangle 0 0 6; TERM mid := Triangle 2 5 8; TERM high := Triangle 4 10 10; END_FUZZIFY
DEFUZZIFY z RANGE := (0 .. 20); TERM small := 5; TERM big := 15; METHOD : COGS; DEFAULT := nan; END_DEFUZZIFY
RULEBLOCK
  AND : EPROD;
)";
    for (int r = 0; r < 90; ++r)
        text << "  RULE " << r + 1 << " : if u is " << hedges[r % 5] << terms[r % 3] << " and v is " << hedges[(r / 5) % 5]
             << terms[(r / 3) % 3] << " then z is " << (r % 2 == 0 ? "very small" : "big") << "\n";
    text << "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    SourceManager sources;
    DiagnosticBag diags;
    LoadOptions options;
    options.dialect = model::Dialect::fuzzylite;
    options.lint = false;
    const auto loaded = load_string(text.str(), "many.fcl", sources, diags, options);
    ASSERT_TRUE(loaded.has_value()) << diags.diagnostics().size() << " diagnostics";
    const model::Engine& model = loaded->model();
    CompileOptions general;
    general.weighted_outputs = false;
    const CompiledEngine fast = compile(model), slow = compile(model, general);
    ASSERT_TRUE(fast.data().weighted);
    ASSERT_EQ(fast.data().weighted_all_rules.size(), 2u);
    Workspace ws_fast(fast), ws_slow(slow);
    const std::vector<std::vector<double>> specials = input_specials(model);
    std::mt19937_64 random(23);
    std::vector<double> in(2), out_fast(1), out_slow(1);
    int skipped = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        random_row(model, specials, random, in);
        evaluate(fast, in, out_fast, ws_fast);
        evaluate(slow, in, out_slow, ws_slow);
        ASSERT_TRUE(same_bits(out_fast[0], out_slow[0])) << "trial " << trial << ' ' << out_fast[0] << " vs " << out_slow[0];
        const auto af = activated_terms(fast, ws_fast, 0), as = activated_terms(slow, ws_slow, 0);
        ASSERT_EQ(af.size(), as.size()) << "trial " << trial;
        for (std::size_t k = 0; k < af.size(); ++k) EXPECT_TRUE(same_bits(af[k].degree, as[k].degree));
        const auto rf = ws_fast.rule_degrees(), rs = ws_slow.rule_degrees();
        for (std::size_t r = 0; r < rf.size(); ++r) {
            ASSERT_TRUE(same_bits(rf[r], rs[r])) << "trial " << trial << " rule " << r;
            skipped += rf[r] == 0.0 ? 1 : 0;
        }
    }
    EXPECT_GT(skipped, 2000 * 20);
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
    // Of those, every rule concluding plain Tsukamoto terms only (CompiledData::weighted_inverse).
    // And of those, every rule one membership (weighted_inverse_leaves).
    std::set<std::string> inverse, leaves;
    for (const auto& [name, model] : load_all()) {
        const CompiledEngine engine = compile(model);
        if (engine.data().weighted_inverse) inverse.insert(name);
        if (!engine.data().weighted_inverse_leaves.empty()) leaves.insert(name);
    }
    EXPECT_EQ(inverse, (std::set<std::string>{"fuzzylite/tsukamoto/tsukamoto.fcl"}));
    EXPECT_EQ(leaves, (std::set<std::string>{"fuzzylite/tsukamoto/tsukamoto.fcl"}));
}

} // namespace

namespace {

bool has_partition_output(const CompiledEngine& e) {
    const auto& outs = e.data().outputs;
    return std::any_of(outs.begin(), outs.end(), [](const detail::Output& o) { return o.pl_partition; });
}

bool has_flat_algebraic_sum(const CompiledEngine& e) {
    const auto& rules = e.data().rules;
    return std::any_of(rules.begin(), rules.end(),
                       [](const detail::Rule& r) { return r.form == detail::Rule::Form::algebraic_sum; });
}

bool has_ramp_table_piece(const CompiledEngine& e) {
    const auto& d = e.data();
    return std::any_of(d.table_pieces.begin(), d.table_pieces.end(), [&](const detail::TablePiece& p) {
        return p.kind == detail::TablePiece::Kind::linear && std::holds_alternative<model::Ramp>(d.terms[p.slot].shape);
    });
}

bool has_curved_table_piece(const CompiledEngine& e) {
    using Kind = detail::TablePiece::Kind;
    const auto& pieces = e.data().table_pieces;
    return std::any_of(pieces.begin(), pieces.end(), [](const detail::TablePiece& p) {
        return p.kind == Kind::gaussian || p.kind == Kind::bell || p.kind == Kind::bell_whole;
    });
}

// CompileOptions::partition_centroid, table_curved_terms, table_ramp_terms and flat_algebraic_sum against the same
// engine without them, on the default evaluators and on the general path alone: every observable
// value bit-identical.
TEST(PartitionCentroid, MatchesTheDefuzzifiersList) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    std::size_t partition_engines = 0, curved_engines = 0, sum_engines = 0, ramp_engines = 0;
    for (const auto& [name, model] : load_all()) {
        for (const bool general : {false, true}) {
            CompileOptions on, off;
            off.partition_centroid = false;
            off.table_curved_terms = false;
            off.table_ramp_terms = false;
            off.flat_algebraic_sum = false;
            if (general) {
                for (CompileOptions* o : {&on, &off}) {
                    o->rule_table_evaluation = CompileOptions::RuleTable::never;
                    o->sparse_evaluation = CompileOptions::Sparse::never;
                    o->small_takagi_sugeno = false;
                    o->weighted_outputs = false;
                }
            }
            const CompiledEngine fast = compile(model, on), slow = compile(model, off);
            ASSERT_FALSE(has_partition_output(slow) || has_curved_table_piece(slow) || has_ramp_table_piece(slow) ||
                         has_flat_algebraic_sum(slow))
                << name;
            const bool partition = has_partition_output(fast), curved = has_curved_table_piece(fast),
                       sum = has_flat_algebraic_sum(fast), ramp = has_ramp_table_piece(fast);
            if (!partition && !curved && !sum && !ramp) continue;
            ramp_engines += ramp;
            partition_engines += partition && !general;
            curved_engines += curved;
            sum_engines += sum && !general;
            compare_compilations(name + (general ? " (general)" : ""), model, fast, slow, general ? 17 : 19);
        }
    }
    EXPECT_GT(partition_engines, 20u);
    EXPECT_GT(curved_engines, 2u);
    EXPECT_GT(sum_engines, 0u);
    EXPECT_GE(ramp_engines, 2u); // fuzzylite's mamdani/ and hybrid/ObstacleAvoidance
}

// Flat OR : ASUM rules in a block of simple rules (the general path's flat block loop) and in a
// block with a weighted rule (run_rule), chains of two and three leaves, a Mamdani output and a
// Takagi-Sugeno one, NaN and infinite inputs (random_row): the same bits as through the nodes.
TEST(PartitionCentroid, FlatAlgebraicSumsMatchTheNodes) {
    const model::Engine engine = load_engine_text("asum.fcl", R"(
FUNCTION_BLOCK asum
VAR_INPUT a: REAL; b: REAL; c: REAL; END_VAR
VAR_OUTPUT m: REAL; t: REAL; END_VAR
FUZZIFY a RANGE := (0.000 .. 1.000); TERM lo := Triangle 0.0 0.0 0.6; TERM hi := Triangle 0.4 1.0 1.0; END_FUZZIFY
FUZZIFY b RANGE := (0.000 .. 1.000); TERM lo := Trapezoid 0.0 0.0 0.3 0.7; TERM hi := Ramp 0.2 0.9; END_FUZZIFY
FUZZIFY c RANGE := (0.000 .. 1.000); TERM lo := Gaussian 0.2 0.2; TERM hi := Bell 0.8 0.3 2.5; END_FUZZIFY
DEFUZZIFY m RANGE := (0.000 .. 10.000);
  TERM low := Triangle 0.0 2.5 5.0; TERM mid := Triangle 2.5 5.0 7.5; TERM high := Triangle 5.0 7.5 10.0;
  METHOD : COG; ACCU : MAX; DEFAULT := nan; END_DEFUZZIFY
DEFUZZIFY t RANGE := (0.000 .. 10.000);
  TERM low := 2.0; TERM high := 8.0; METHOD : COGS; DEFAULT := nan; END_DEFUZZIFY
RULEBLOCK plain
  AND : MIN; OR : ASUM; ACT : MIN;
  RULE 1 : if a is lo or b is lo then m is low
  RULE 2 : if a is hi or b is hi or c is hi then m is high
  RULE 3 : if b is hi or c is lo then m is mid
END_RULEBLOCK
RULEBLOCK weighted
  AND : PROD; OR : ASUM;
  RULE 1 : if a is lo or c is lo then t is low with 0.5
  RULE 2 : if a is hi or b is hi or c is hi then t is high
END_RULEBLOCK
END_FUNCTION_BLOCK
)");
    CompileOptions off;
    off.flat_algebraic_sum = false;
    const CompiledEngine fast = compile(engine), slow = compile(engine, off);
    ASSERT_TRUE(has_flat_algebraic_sum(fast));
    ASSERT_FALSE(has_flat_algebraic_sum(slow));
    ASSERT_EQ(fast.data().blocks.size(), 2u);
    EXPECT_TRUE(fast.data().blocks[0].flat);
    EXPECT_FALSE(fast.data().blocks[1].flat);
    EXPECT_FALSE(fast.data().table || fast.data().sparse || fast.data().small_ts || fast.data().weighted);
    compare_compilations("asum.fcl", engine, fast, slow, 23);
}

TEST(PartitionCentroid, WhichEnginesTakeThePath) {
    if (!fs::exists(test::corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    // Exact piecewise-linear centroid outputs whose triangles and trapezoids, in term order, each
    // overlap only their neighbours (at least one such output).
    const std::set<std::string> expected{
        "fuzzylite/hybrid/ObstacleAvoidance.fcl",
        "fuzzylite/hybrid/tipper.fcl",
        "fuzzylite/mamdani/ObstacleAvoidance.fcl",
        "fuzzylite/mamdani/SimpleDimmer.fcl",
        "fuzzylite/mamdani/SimpleDimmerChained.fcl",
        "fuzzylite/mamdani/SimpleDimmerInverse.fcl",
        "fuzzylite/mamdani/matlab/shower.fcl",
        "fuzzylite/mamdani/matlab/tank.fcl",
        "fuzzylite/mamdani/matlab/tank2.fcl",
        "fuzzylite/mamdani/matlab/tipper.fcl",
        "fuzzylite/mamdani/matlab/tipper1.fcl",
        "jfuzzylogic/fcl/membershipFunctionsDemo.fcl",
        "jfuzzylogic/fcl/qurat.fcl",
        "jfuzzylogic/fcl/robot.fcl",
        "jfuzzylogic/fcl/s2.fcl",
        "jfuzzylogic/fcl/tipper.fcl",
        "jfuzzylogic/fcl/tipper_with.fcl",
        "jfuzzylogic/fcl/z.fcl",
        "jfuzzylogic/html/fcl/tipper.fcl",
        "jfuzzylogic/paper/caseStudy/robot.fcl",
        "jfuzzylogic/src/net/sourceforge/jFuzzyLogic/demo/dynamics/tipper.fcl",
        "jfuzzylogic/tests/junit4.fcl",
        "jfuzzylogic/tests/junit_tipper.fcl",
        "jfuzzylogic/tests/noRules.fcl",
        "jfuzzylogic/tests/tipper.fcl",
        "rules/auv/avoidance.fcl",
        "rules/auv/depth.fcl",
        "rules/auv/depth_paper.fcl",
        "rules/auv/heading.fcl",
        "rules/auv/pitch.fcl",
        "rules/auv/pitch_paper.fcl",
        "rules/tipper.fcl",
    };
    std::set<std::string> partition, curved, sums;
    for (const auto& [name, model] : load_all()) {
        const CompiledEngine e = compile(model);
        if (has_partition_output(e)) partition.insert(name);
        if (has_curved_table_piece(e)) curved.insert(name);
        if (has_flat_algebraic_sum(e)) sums.insert(name);
    }
    for (const auto& name : expected) EXPECT_TRUE(partition.count(name)) << name << " no longer takes the partition centroid";
    for (const auto& name : partition) EXPECT_TRUE(expected.count(name)) << name << " now takes the partition centroid: add it here";
    // Rule-table engines with Gaussian or Bell input terms.
    const std::set<std::string> expected_curved{
        "fuzzylite/mamdani/matlab/tank.fcl",
        "fuzzylite/mamdani/matlab/tipper.fcl",
        "fuzzylite/mamdani/matlab/tipper1.fcl",
    };
    for (const auto& name : expected_curved) EXPECT_TRUE(curved.count(name)) << name << " no longer computes its curved terms";
    for (const auto& name : curved) EXPECT_TRUE(expected_curved.count(name)) << name << " now computes curved terms: add it here";
    // Rules of memberships joined by OR : ASUM, computed flat.
    const std::set<std::string> expected_sums{"fuzzylite/hybrid/tipper.fcl"};
    for (const auto& name : expected_sums) EXPECT_TRUE(sums.count(name)) << name << " no longer has flat algebraic sums";
    for (const auto& name : sums) EXPECT_TRUE(expected_sums.count(name)) << name << " now has flat algebraic sums: add it here";
}

} // namespace
