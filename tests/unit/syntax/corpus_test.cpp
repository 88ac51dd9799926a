// SPDX-License-Identifier: MIT
// Every rule file of the shared corpus (39 exported by fuzzylite, 64 from jFuzzyLogic) parses.

#include "parse_test_util.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fuzzy::syntax::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_files(const fs::path& root) {
    std::vector<fs::path> files;
    if (!fs::is_directory(root)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (entry.is_regular_file() && entry.path().extension() == ".fcl") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

Parsed parse_path(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    Parsed p;
    p.file = &p.sources->add(path.string(), text.str());
    p.document = parse(*p.file, p.diagnostics);
    return p;
}

void expect_corpus_parses(const std::string& dialect, std::size_t expected_count) {
    const fs::path root = fs::path(FUZZY_SHARED_DIR) / "corpus" / dialect;
    const std::vector<fs::path> files = corpus_files(root);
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

} // namespace
} // namespace fuzzy::syntax::test
