// SPDX-License-Identifier: MIT
#include <fuzzy/diagnostic.hpp>
#include <fuzzy/diagnostic_render.hpp>

#include <gtest/gtest.h>

#include <sstream>

using namespace fuzzy;

TEST(Source, LineColumnIsOneBased) {
    SourceManager sources;
    const SourceFile& f = sources.add("a.fcl", "ab\ncd\r\nef");
    EXPECT_EQ(f.line_column(0).line, 1u);
    EXPECT_EQ(f.line_column(0).column, 1u);
    EXPECT_EQ(f.line_column(4).line, 2u);
    EXPECT_EQ(f.line_column(4).column, 2u);
    EXPECT_EQ(f.line_text(2), "cd");
    EXPECT_EQ(f.line_text(3), "ef");
}

TEST(Diagnostic, CatalogueRoundTrips) {
    EXPECT_EQ(diag_name(DiagId::unknown_term), "unknown-term");
    EXPECT_EQ(diag_from_name("unused-term"), DiagId::unused_term);
    EXPECT_FALSE(diag_from_name("no-such-thing").has_value());
    EXPECT_EQ(diag_default_severity(DiagId::coverage_gap), Severity::warning);
}

TEST(Diagnostic, RendersGccStyleWithCaret) {
    SourceManager sources;
    const SourceFile& f = sources.add("depth.fcl", "RULE 3 : IF depth IS shallow THEN pitch IS up;\n");
    DiagnosticBag bag;
    Diagnostic d = make_diagnostic(DiagId::unknown_term, {f.id(), 21, 28}, "unknown term 'shallow' for variable 'depth'");
    d.notes.push_back({{f.id(), 21, 28}, "did you mean 'surface'?"});
    bag.report(d);
    std::ostringstream out;
    render_text(out, bag.diagnostics(), sources);
    EXPECT_EQ(out.str(),
              "depth.fcl:1:22: error: unknown term 'shallow' for variable 'depth' [unknown-term]\n"
              "    1 | RULE 3 : IF depth IS shallow THEN pitch IS up;\n"
              "      |                      ^~~~~~~\n"
              "depth.fcl:1:22: note: did you mean 'surface'?\n"
              "    1 | RULE 3 : IF depth IS shallow THEN pitch IS up;\n"
              "      |                      ^~~~~~~\n");
    EXPECT_EQ(bag.error_count(), 1u);
}

TEST(Diagnostic, ClosestMatch) {
    EXPECT_EQ(closest_match("shallw", {"shallow", "deep"}), "shallow");
    EXPECT_EQ(closest_match("Cold", {"cold", "hot"}), "cold");
    EXPECT_FALSE(closest_match("xyz", {"shallow", "deep"}).has_value());
    EXPECT_EQ(edit_distance("ab", "ba"), 1u);
}

TEST(Diagnostic, LongLinesAreQuotedAsAWindow) {
    SourceManager sources;
    std::string text(5000, 'a');
    text.replace(3000, 7, "shallow");
    const SourceFile& f = sources.add("long.fcl", text);
    std::vector<Diagnostic> diags{make_diagnostic(DiagId::unknown_term, {f.id(), 3000, 3007}, "unknown term 'shallow'")};
    std::ostringstream out;
    render_text(out, diags, sources);
    const std::string s = out.str();
    EXPECT_LT(s.size(), 600u);
    EXPECT_NE(s.find("long.fcl:1:3001: error"), std::string::npos);
    // The caret sits under the quoted 'shallow'.
    const auto quoted = s.find("shallow", s.find('\n'));
    const auto line_start = s.rfind('\n', quoted) + 1;
    const auto caret = s.find('^');
    const auto caret_line_start = s.rfind('\n', caret) + 1;
    EXPECT_EQ(quoted - line_start, caret - caret_line_start);
}

TEST(Diagnostic, RepeatedWarningsAreCapped) {
    SourceManager sources;
    const SourceFile& f = sources.add("many.fcl", "TERM x;\n");
    std::vector<Diagnostic> diags;
    for (int i = 0; i < 250; ++i) diags.push_back(make_diagnostic(DiagId::unused_term, {f.id(), 5, 6}, "unused term " + std::to_string(i)));
    std::ostringstream out;
    render_text(out, diags, sources);
    EXPECT_NE(out.str().find("150 more 'unused-term' warnings not shown"), std::string::npos);
    EXPECT_EQ(out.str().find("unused term 100"), std::string::npos);
}
