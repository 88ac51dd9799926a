// SPDX-License-Identifier: MIT
// Golden diagnostics: every cases/NAME.fcl is parsed and checked, its diagnostics rendered as
// `fuzzyc check` prints them, and compared with cases/NAME.expected. A line `dialect: D` in a
// comment near the top selects the dialect (iec by default). Cases in the other formats
// (NAME.fll, NAME.json, NAME.fis) are read by their reader and get the model-level lints; their
// expected file is NAME.EXT.expected.
//
//   FUZZY_UPDATE_GOLDEN=1 ./golden_check_test    rewrites the .expected files (review the diff)

#include "support/files.hpp"

#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/io/load_any.hpp>
#include <fuzzy/semantic/check.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fuzzy {
namespace {

namespace fs = std::filesystem;

using ::fuzzy::test::read_file;

model::Dialect dialect_of(const std::string& text) {
    const auto at = text.find("dialect:");
    if (at == std::string::npos || at > 400) return model::Dialect::iec;
    const std::string rest = text.substr(at + 8, 20);
    if (rest.find("jfuzzylogic") != std::string::npos) return model::Dialect::jfuzzylogic;
    if (rest.find("fuzzylite") != std::string::npos) return model::Dialect::fuzzylite;
    return model::Dialect::iec;
}

/// What `fuzzyc check` would print for the file.
std::string diagnose(const fs::path& path) {
    const std::string text = read_file(path);
    SourceManager sources;
    const SourceFile& file = sources.add(path.filename().string(), text);
    DiagnosticBag bag;
    if (path.extension() != ".fcl") {
        (void)io::load_any(file, bag); // by the extension, lints on
    } else if (auto doc = syntax::parse(file, bag)) {
        semantic::CheckOptions options;
        options.dialect = dialect_of(text);
        (void)semantic::check(*doc, bag, options);
    }
    std::ostringstream out;
    render_text(out, bag.diagnostics(), sources);
    return out.str();
}

std::vector<fs::path> cases() {
    std::vector<fs::path> files;
    const fs::path dir = fs::path(FUZZY_TEST_DIR) / "cases";
    for (const auto& entry : fs::directory_iterator(dir))
        if (const auto ext = entry.path().extension(); ext == ".fcl" || ext == ".fll" || ext == ".json" || ext == ".fis")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(GoldenCheck, EveryCaseMatchesItsExpectedDiagnostics) {
    const bool update = std::getenv("FUZZY_UPDATE_GOLDEN") != nullptr;
    const auto files = cases();
    ASSERT_FALSE(files.empty());
    for (const fs::path& path : files) {
        const std::string actual = diagnose(path);
        fs::path expected_path = path;
        if (path.extension() == ".fcl") expected_path.replace_extension(".expected");
        else expected_path += ".expected";
        if (update) {
            std::ofstream(expected_path, std::ios::binary) << actual;
            continue;
        }
        ASSERT_TRUE(fs::exists(expected_path)) << expected_path << " is missing; run with FUZZY_UPDATE_GOLDEN=1";
        EXPECT_EQ(actual, read_file(expected_path)) << "for " << path.filename();
    }
}

TEST(GoldenCheck, EveryCaseReportsSomething) {
    for (const fs::path& path : cases()) EXPECT_FALSE(diagnose(path).empty()) << path.filename() << " is clean";
}

} // namespace
} // namespace fuzzy
