// SPDX-License-Identifier: MIT
// Golden tests: the rendered diagnostics of each tests/golden/parse/NAME.fcl equal NAME.expected.
// FUZZY_UPDATE_GOLDEN=1 rewrites the .expected files instead (review the diff).

#include "support/files.hpp"
#include "parse_test_util.hpp"

#include <fuzzy/diagnostic_render.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fuzzy::syntax::test {
namespace {

namespace fs = std::filesystem;

using ::fuzzy::test::read_file;

TEST(GoldenParse, DiagnosticsMatch) {
    const fs::path dir = fs::path(FUZZY_SOURCE_DIR) / "tests" / "golden" / "parse";
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    const bool update = std::getenv("FUZZY_UPDATE_GOLDEN") != nullptr;
    std::size_t checked = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".fcl") continue;
        SourceManager sources;
        const SourceFile& file = sources.add(entry.path().filename().string(), read_file(entry.path()));
        DiagnosticBag bag;
        (void)parse(file, bag);
        std::ostringstream rendered;
        RenderOptions options;
        options.hide_follow_on = false;
        render_text(rendered, bag.diagnostics(), sources, options);
        fs::path expected = entry.path();
        expected.replace_extension(".expected");
        if (update) {
            std::ofstream(expected, std::ios::binary) << rendered.str();
        } else {
            EXPECT_EQ(rendered.str(), read_file(expected)) << entry.path();
        }
        ++checked;
    }
    EXPECT_GE(checked, 6u);
}

} // namespace
} // namespace fuzzy::syntax::test
