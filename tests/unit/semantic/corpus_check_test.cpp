// SPDX-License-Identifier: MIT
// Every rule file of the shared corpus checks without errors in its own dialect (warnings are
// allowed: the lints are meant to find things in real files).

#include "support/corpus.hpp"
#include "support/files.hpp"
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/semantic/check.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fuzzy {
namespace {

namespace fs = std::filesystem;

using fuzzy::test::files_under;

/// Files that really are broken, with the reason (their diagnostics are checked to be errors).
const std::map<std::string, std::string>& known_broken(model::Dialect dialect) {
    static const std::map<std::string, std::string> none{};
    static const std::map<std::string, std::string> iec{
        {"juggler.fcl", "the same term name eight times, which only fuzzylite accepts"},
    };
    return dialect == model::Dialect::iec ? iec : none;
}

void expect_corpus_checks(const std::string& folder, model::Dialect dialect) {
    const fs::path root = fs::path(FUZZY_SHARED_DIR) / "corpus" / folder;
    const std::vector<fs::path> files = files_under(root);
    if (files.empty()) GTEST_SKIP() << "corpus not found under " << root;
    std::size_t checked = 0;
    for (const fs::path& path : files) {
        SourceManager sources;
        const SourceFile& file = sources.add(path.string(), test::read_file(path));
        DiagnosticBag bag;
        auto doc = syntax::parse(file, bag);
        if (!doc) continue; // the parser's own corpus test reports these
        semantic::CheckOptions options;
        options.dialect = dialect;
        auto library = semantic::check(*doc, bag, options);
        std::ostringstream rendered;
        render_text(rendered, bag.diagnostics(), sources);
        const auto& broken_files = known_broken(dialect);
        const auto broken = broken_files.find(path.filename().string());
        if (broken != broken_files.end()) {
            EXPECT_FALSE(library) << path << " is listed as broken (" << broken->second << ")";
            continue;
        }
        EXPECT_TRUE(library) << rendered.str();
        if (library) {
            ++checked;
            EXPECT_FALSE(library->engines.empty()) << path;
        }
        if (std::getenv("FUZZY_SHOW_CORPUS_LINTS")) std::cerr << rendered.str();
    }
    EXPECT_GT(checked, 0u);
}

TEST(CorpusCheck, FuzzyliteFilesCheck) { expect_corpus_checks("fuzzylite", model::Dialect::fuzzylite); }
TEST(CorpusCheck, JFuzzyLogicFilesCheck) { expect_corpus_checks("jfuzzylogic", model::Dialect::jfuzzylogic); }
TEST(CorpusCheck, FuzzyliteFilesCheckInIecMode) { expect_corpus_checks("fuzzylite", model::Dialect::iec); }

} // namespace
} // namespace fuzzy
