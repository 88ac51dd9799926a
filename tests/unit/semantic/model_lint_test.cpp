// SPDX-License-Identifier: MIT
// semantic::lint on models read without a syntax tree: every corpus file, written as JSON and read
// back, gets the same model-level warnings as its FCL (same codes, same messages), and FLL and FIS
// round trips lint without trouble.

#include "support/corpus.hpp"

#include <fuzzy/io/fis.hpp>
#include <fuzzy/io/fll.hpp>
#include <fuzzy/io/json.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/semantic/check.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace fuzzy {
namespace {

/// The codes semantic::lint reports, except the two whose trigger differs by design: a model
/// always names both AND and OR (non-dual-operators), and a reader may estimate a range where FCL
/// had none (missing-range).
bool compared(DiagId id) {
    switch (id) {
    case DiagId::unused_term:
    case DiagId::unused_variable:
    case DiagId::unassigned_output:
    case DiagId::coverage_gap:
    case DiagId::no_rule_fires:
    case DiagId::dead_rule:
    case DiagId::duplicate_rule:
    case DiagId::conflicting_rules:
    case DiagId::term_outside_range:
    case DiagId::singleton_with_cog:
    case DiagId::case_only_difference: return true;
    default: return false;
    }
}

/// The compared warnings as `code: message`. An output with no terms is one FCL gave no DEFUZZIFY
/// block: FCL says so with missing-defuzzify, the model (which has no blocks) with unassigned-output.
std::multiset<std::string> model_warnings(const std::vector<Diagnostic>& diagnostics, const model::Engine& engine) {
    std::multiset<std::string> out;
    for (const auto& d : diagnostics) {
        if (!compared(d.id)) continue;
        const bool termless = d.id == DiagId::unassigned_output &&
                              std::any_of(engine.variables.begin(), engine.variables.end(), [&](const model::Variable& v) {
                                  return v.terms.empty() && d.message == "no rule assigns output '" + v.name + "'";
                              });
        if (!termless) out.insert(std::string(diag_name(d.id)) + ": " + d.message);
    }
    return out;
}

TEST(ModelLint, JsonOfEveryCorpusFileLintsLikeItsFcl) {
    const auto files = test::corpus_files();
    if (files.empty()) GTEST_SKIP() << "shared corpus not found at " << test::corpus_dir();
    std::size_t compared_files = 0, with_warnings = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.string());
        SourceManager sources;
        DiagnosticBag fcl;
        LoadOptions options;
        options.dialect = test::corpus_dialect(path) == "jfuzzylogic" ? model::Dialect::jfuzzylogic
                                                                       : model::Dialect::fuzzylite;
        const SourceFile* file = sources.load(path.string());
        ASSERT_NE(file, nullptr);
        const auto library = load_model(*file, fcl, options);
        if (!library || library->engines.size() != 1) continue; // several blocks: FCL lints all, JSON holds one
        const auto& engine = library->engines.front();
        DiagnosticBag read;
        const auto back = io::from_json(sources.add(path.string() + ".json", io::to_json_text(engine)), read);
        ASSERT_TRUE(back.has_value());
        DiagnosticBag linted;
        semantic::lint(*back, linted);
        // Rule names: FCL rules have labels; the JSON keeps them, so the messages match.
        EXPECT_EQ(model_warnings(linted.diagnostics(), engine), model_warnings(fcl.diagnostics(), engine));
        for (const auto& d : linted.diagnostics()) EXPECT_TRUE(d.span.is_valid()) << d.message; // located
        ++compared_files;
        if (!model_warnings(fcl.diagnostics(), engine).empty()) ++with_warnings;

        // FLL and FIS, where they can express the engine: the lints run without trouble.
        DiagnosticBag w1, w2;
        const std::string fll = io::to_fll(engine, w1);
        if (!w1.has_errors()) {
            DiagnosticBag r1;
            if (const auto e = io::from_fll(sources.add(path.string() + ".fll", fll), r1)) semantic::lint(*e, r1);
        }
        const std::string fis = io::to_fis(engine, w2);
        if (!w2.has_errors()) {
            DiagnosticBag r2;
            if (const auto e = io::from_fis(sources.add(path.string() + ".fis", fis), r2)) semantic::lint(*e, r2);
        }
    }
    EXPECT_GT(compared_files, 90u);
    EXPECT_GT(with_warnings, 10u);
}

TEST(ModelLint, OffMeansNothing) {
    model::Engine engine;
    model::Variable x;
    x.name = "x";
    engine.variables.push_back(x);
    engine.inputs.push_back(static_cast<model::VariableId>(0));
    DiagnosticBag on, off;
    semantic::lint(engine, on);
    semantic::CheckOptions quiet;
    quiet.lint = false;
    semantic::lint(engine, off, quiet);
    EXPECT_FALSE(on.diagnostics().empty()); // 'x' is not used by any rule
    EXPECT_TRUE(off.diagnostics().empty());
}

} // namespace
} // namespace fuzzy
