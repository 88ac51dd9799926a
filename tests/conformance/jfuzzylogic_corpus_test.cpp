// SPDX-License-Identifier: MIT
// Conformance against the jFuzzyLogic corpus: every file parses, checks and evaluates in the
// jfuzzylogic dialect, except files that really are broken, which get located diagnostics.
#include "support/corpus.hpp"
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/load.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

fs::path corpus_dir() { return fuzzy::test::corpus_dir("jfuzzylogic"); }

std::vector<std::string> corpus_files() {
    std::vector<std::string> files;
    for (const auto& path : fuzzy::test::corpus_files("jfuzzylogic")) files.push_back(fs::relative(path, corpus_dir()).string());
    return files;
}

/// Files that really are broken, with the diagnostic each must get (its stable name).
const std::map<std::string, std::string>& broken_files() {
    static const std::map<std::string, std::string> files = {
        // Singleton output terms with the default METHOD COG: jFuzzyLogic itself throws at run time
        // ("neither both discrete nor both continuous"); we still evaluate (weighted average) but warn.
    };
    return files;
}

} // namespace

class JfuzzylogicCorpus : public ::testing::TestWithParam<std::string> {};

TEST(JfuzzylogicCorpusPresence, CorpusIsThere) {
    if (!fs::exists(corpus_dir())) GTEST_SKIP() << "shared corpus not found at " << corpus_dir();
    EXPECT_EQ(corpus_files().size(), 64u);
}

TEST_P(JfuzzylogicCorpus, LoadsAndEvaluates) {
    const std::string file = GetParam();
    SourceManager sources;
    DiagnosticBag diags;
    const SourceFile* source = sources.load((corpus_dir() / file).string());
    ASSERT_NE(source, nullptr);
    LoadOptions options;
    options.dialect = model::Dialect::jfuzzylogic;
    auto library = load_model(*source, diags, options);
    std::ostringstream rendered;
    render_text(rendered, diags.diagnostics(), sources);
    if (const auto it = broken_files().find(file); it != broken_files().end()) {
        EXPECT_FALSE(library.has_value());
        const auto& all = diags.diagnostics();
        EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const Diagnostic& d) {
            return diag_name(d.id) == it->second && d.span.is_valid();
        })) << rendered.str();
        return;
    }
    ASSERT_TRUE(library.has_value()) << rendered.str();
    ASSERT_FALSE(library->engines.empty());
    std::mt19937_64 random(42);
    for (const auto& engine : library->engines) {
        const CompiledEngine compiled = compile(engine);
        Workspace ws(compiled);
        std::vector<double> in(compiled.input_count()), out(compiled.output_count());
        std::size_t fired = 0;
        for (int row = 0; row < 50; ++row) {
            for (std::size_t i = 0; i < in.size(); ++i) {
                // The RANGE, or without one the span of the variable's terms.
                const auto [lo, hi] = display_range(engine.variable(engine.inputs[i]));
                in[i] = std::uniform_real_distribution<double>(lo, hi)(random);
            }
            evaluate(compiled, in, out, ws);
            for (std::size_t o = 0; o < out.size(); ++o) {
                // Each output is a number or its DEFAULT (NaN when there is none); never ±inf.
                EXPECT_FALSE(std::isinf(out[o])) << file << " output " << compiled.output_name(o);
                if (!std::isnan(out[o])) ++fired;
            }
        }
        if (compiled.output_count() > 0 && !engine.blocks.empty()) {
            EXPECT_GT(fired, 0u) << file << ": no output was ever a number on 50 random inputs";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(All, JfuzzylogicCorpus, ::testing::ValuesIn(corpus_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             for (auto& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(JfuzzylogicCorpus);

TEST(JfuzzylogicCorpusValues, TipperExactCentroid) {
    // Anchors §4.3: the exact centroid at service = 3, food = 7 (jFuzzyLogic prints 11.7016037889
    // from its 1000-point grid; fuzzylite's 100 samples give 11.7021031208).
    const fs::path path = corpus_dir() / "fcl" / "tipper.fcl";
    if (!fs::exists(path)) GTEST_SKIP() << "shared corpus not found";
    LoadOptions options;
    options.dialect = model::Dialect::jfuzzylogic;
    const CompiledEngine engine = load_or_throw(path.string(), options);
    Workspace ws(engine);
    const double in[] = {3.0, 7.0};
    double out[1];
    evaluate(engine, in, out, ws);
    EXPECT_NEAR(out[0], 11.7015706806, 1e-9);
}
