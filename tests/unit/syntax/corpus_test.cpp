// SPDX-License-Identifier: MIT
// Every rule file of the shared corpus (39 exported by fuzzylite, 64 from jFuzzyLogic) parses.

#include "support/corpus.hpp"
#include "support/files.hpp"
#include "parse_test_util.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace fuzzy::syntax::test {
namespace {

namespace fs = std::filesystem;

using fuzzy::test::files_under;
using fuzzy::test::read_file;

Parsed parse_path(const fs::path& path) {
    Parsed p;
    p.file = &p.sources->add(path.string(), read_file(path));
    p.document = parse(*p.file, p.diagnostics);
    return p;
}

/// Files jFuzzyLogic itself only loads through ANTLR's error recovery (fuzzy-anchors.md §2.4).
/// We accept all three; the only one that earns a diagnostic is the `=` for `:=`.
struct Lenient {
    const char* path;
    const char* reason;
    std::optional<DiagId> warning;
    std::uint32_t line, column;
};

const Lenient lenient_files[] = {
    {"tests/junit_functions.fcl", "`DEFAULT = 0` without ':'", DiagId::equals_assignment, 26, 10},
    {"fcl/s2.fcl", "starts with a UTF-8 byte-order mark", std::nullopt, 0, 0},
    {"fcl/cinthia.fcl", "an unnamed RULEBLOCK", std::nullopt, 0, 0},
};

void expect_corpus_parses(const std::string& dialect, std::size_t expected_count) {
    const fs::path root = fs::path(FUZZY_SHARED_DIR) / "corpus" / dialect;
    const std::vector<fs::path> files = files_under(root);
    if (files.empty()) GTEST_SKIP() << "corpus not found under " << root;
    EXPECT_EQ(files.size(), expected_count);
    for (const fs::path& path : files) {
        const Parsed p = parse_path(path);
        EXPECT_TRUE(p.document.has_value()) << path << "\n" << p.dump();
        if (p.document) {
            EXPECT_FALSE(p.document->function_blocks.empty()) << path;
        }
    }
}

TEST(Corpus, FuzzyliteFilesParse) { expect_corpus_parses("fuzzylite", 39); }

TEST(Corpus, JFuzzyLogicFilesParse) { expect_corpus_parses("jfuzzylogic", 64); }

TEST(Corpus, FilesJFuzzyLogicOnlyRecovers) {
    const fs::path root = fs::path(FUZZY_SHARED_DIR) / "corpus" / "jfuzzylogic";
    if (!fs::is_directory(root)) GTEST_SKIP() << "corpus not found under " << root;
    for (const Lenient& file : lenient_files) {
        const Parsed p = parse_path(root / file.path);
        ASSERT_TRUE(p.document) << file.path << " (" << file.reason << ")\n" << p.dump();
        if (file.warning) {
            EXPECT_TRUE(p.has(*file.warning, file.line, file.column)) << file.path << "\n" << p.dump();
            EXPECT_EQ(p.diagnostics.warning_count(), 1u) << file.path << "\n" << p.dump();
        } else {
            EXPECT_TRUE(p.diagnostics.empty()) << file.path << "\n" << p.dump();
        }
    }
}

/// Every corpus file, damaged in many small ways: the parser reports or accepts, never crashes.
TEST(Corpus, DamagedFilesNeverCrash) {
    const fs::path root = fs::path(FUZZY_SHARED_DIR) / "corpus";
    const std::vector<fs::path> files = files_under(root);
    if (files.empty()) GTEST_SKIP() << "corpus not found under " << root;
    std::uint32_t seed = 2026;
    const auto next = [&seed] {
        seed = seed * 1664525u + 1013904223u;
        return seed >> 8;
    };
    const std::string alphabet = "();:=.,-|*/(*)\n\"#%0123456789eE";
    std::size_t parsed = 0;
    for (const fs::path& path : files) {
        const std::string original = read_file(path);
        if (original.empty()) continue;
        for (int round = 0; round < 12; ++round) {
            std::string text = original;
            const int edits = 1 + static_cast<int>(next() % 4);
            for (int e = 0; e < edits; ++e) {
                const std::size_t at = next() % text.size();
                switch (next() % 3) {
                case 0: text[at] = alphabet[next() % alphabet.size()]; break;
                case 1: text.erase(at, 1 + next() % 8); break;
                default: text = text.substr(0, at) + alphabet[next() % alphabet.size()] + text.substr(at); break;
                }
                if (text.empty()) text.push_back('x');
            }
            Parsed p;
            p.file = &p.sources->add(path.string(), text);
            p.document = parse(*p.file, p.diagnostics);
            if (!p.document) {
                EXPECT_GT(p.diagnostics.error_count(), 0u) << path;
            }
            ++parsed;
        }
    }
    EXPECT_GT(parsed, 1000u);
}

TEST(Corpus, FuzzyliteHedgesAndAny) {
    const fs::path path = fs::path(FUZZY_SHARED_DIR) / "corpus" / "fuzzylite" / "takagi-sugeno" / "approximation.fcl";
    if (!fs::exists(path)) GTEST_SKIP() << "corpus not found: " << path;
    const Parsed p = parse_path(path);
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_TRUE(p.diagnostics.empty()) << p.dump();
}

} // namespace
} // namespace fuzzy::syntax::test
