// SPDX-License-Identifier: MIT
// `fuzzyc fmt`: the formatter is idempotent, its output parses, and it never changes what a file
// computes (bit-identical outputs on random inputs), over our rules and the shared corpus.
#include "support/files.hpp"
#include "support/corpus.hpp"
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/workspace.hpp>
#include <fuzzy/io/format.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

using ::fuzzy::test::read_file;

/// Parses and formats `text`; nullopt (with the diagnostics in `errors`) when it does not parse.
std::optional<std::string> format_text(const std::string& text, const std::string& name, std::string& errors,
                                       std::size_t* comments = nullptr) {
    SourceManager sources;
    const auto& file = sources.add(name, text);
    DiagnosticBag bag;
    const auto doc = syntax::parse(file, bag);
    if (doc && comments) *comments = doc->comments.size();
    if (!doc || bag.has_errors()) {
        std::ostringstream out;
        render_text(out, bag.diagnostics(), sources);
        errors = out.str();
        return std::nullopt;
    }
    return io::format_fcl(*doc, file);
}

bool same_bits(double a, double b) {
    if (std::isnan(a) && std::isnan(b)) return true;
    return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Checks one file; returns false when the original itself does not load (not a formatter matter).
bool check_file(const fs::path& path, model::Dialect dialect) {
    SCOPED_TRACE(path.string());
    const std::string original = read_file(path);
    LoadOptions options;
    options.dialect = dialect;
    options.lint = false;
    SourceManager sources;
    DiagnosticBag bag;
    auto before = load_string(original, path.string(), sources, bag, options);
    std::string errors;
    std::size_t comments_before = 0, comments_after = 0;
    const auto formatted = format_text(original, path.string(), errors, &comments_before);
    if (!before) return false;
    EXPECT_TRUE(formatted.has_value()) << errors;
    if (!formatted) return true;
    const auto twice = format_text(*formatted, path.string() + " (formatted)", errors, &comments_after);
    EXPECT_EQ(comments_before, comments_after) << "comments lost";
    EXPECT_TRUE(twice.has_value()) << "formatted text does not parse:\n" << errors << *formatted;
    if (twice) {
        EXPECT_EQ(*twice, *formatted) << "not idempotent";
    }

    DiagnosticBag bag2;
    auto after = load_string(*formatted, path.string() + " (formatted)", sources, bag2, options);
    if (!after) {
        std::ostringstream out;
        render_text(out, bag2.diagnostics(), sources);
        ADD_FAILURE() << "formatted text does not load:\n" << out.str() << *formatted;
        return true;
    }
    EXPECT_EQ(before->input_count(), after->input_count());
    EXPECT_EQ(before->output_count(), after->output_count());
    if (before->input_count() != after->input_count() || before->output_count() != after->output_count()) return true;

    std::mt19937 rng(1234);
    Workspace ws1{*before}, ws2{*after};
    const auto& m = before->model();
    for (int sample = 0; sample < 50; ++sample) {
        std::vector<double> in;
        for (const auto id : m.inputs) {
            const auto& v = m.variable(id);
            double lo = v.range_low, hi = v.range_high;
            if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) lo = -10, hi = 10;
            in.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
        }
        std::vector<double> o1(before->output_count()), o2(after->output_count());
        evaluate(*before, in, o1, ws1);
        evaluate(*after, in, o2, ws2);
        for (std::size_t k = 0; k < o1.size(); ++k)
            EXPECT_TRUE(same_bits(o1[k], o2[k])) << "sample " << sample << " output " << k << ": " << o1[k]
                                                 << " vs " << o2[k];
    }
    return true;
}

std::size_t check_dir(const fs::path& dir, model::Dialect dialect, bool recursive, std::size_t& skipped) {
    std::size_t checked = 0;
    for (const auto& f : fuzzy::test::files_under(dir, recursive)) {
        if (check_file(f, dialect)) ++checked;
        else ++skipped;
    }
    return checked;
}

/// `text` formats to `expected`, and `expected` formats to itself (idempotence).
void expect_formatted(const std::string& text, const std::string& name, const std::string& expected) {
    std::string errors;
    const auto got = format_text(text, name, errors);
    ASSERT_TRUE(got.has_value()) << errors;
    EXPECT_EQ(*got, expected);
    const auto again = format_text(*got, "formatted-" + name, errors);
    ASSERT_TRUE(again.has_value()) << errors;
    EXPECT_EQ(*again, *got);
}

} // namespace

TEST(Fmt, OurRules) {
    std::size_t skipped = 0;
    const fs::path root = fs::path(FUZZY_SOURCE_DIR) / "rules";
    const auto n = check_dir(root, model::Dialect::iec, false, skipped) + check_dir(root / "auv", model::Dialect::iec, false, skipped);
    EXPECT_GE(n, 6u);
    EXPECT_EQ(skipped, 0u);
}

TEST(Fmt, Corpus) {
    const fs::path corpus = fs::path(FUZZY_SHARED_DIR) / "corpus";
    if (!fs::exists(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
    std::size_t skipped = 0, checked = 0;
    if (fs::exists(corpus / "jfuzzylogic")) checked += check_dir(corpus / "jfuzzylogic", model::Dialect::jfuzzylogic, true, skipped);
    if (fs::exists(corpus / "fuzzylite")) checked += check_dir(corpus / "fuzzylite", model::Dialect::fuzzylite, true, skipped);
    EXPECT_GT(checked, 50u) << skipped << " files skipped (they do not load as written)";
    RecordProperty("files_checked", static_cast<int>(checked));
    RecordProperty("files_skipped", static_cast<int>(skipped));
}

TEST(Fmt, Golden) {
    const std::string messy = R"((* a messy file *)
function_block demo  // the demo
var_input x:real; y : Real; end_var
var_output z : real; END_VAR
fuzzify x
range := (0 .. 10);
term low := (0,1) (5,0); // low end
term high:=TRIAN 2.50 5 10.0;
(* before end *)
end_fuzzify
FUZZIFY y RANGE := (0 .. 1); TERM a := (0, 1) (1, 0); TERM bb := (0, 0) (1, 1); END_FUZZIFY
defuzzify z
  term s := 1;  term big := 20;
  method : cog; default := 0;
end_defuzzify
ruleblock r
and:min;
rule 1 : if x is VERY low and (y is a or not y is bb) then z is s;
ruletable if x and y then z
a bb
low : s -
high : big s
end_ruletable
end_ruleblock
end_function_block
)";
    const std::string expected = R"((* a messy file *)
FUNCTION_BLOCK demo // the demo

VAR_INPUT
    x : REAL;
    y : REAL;
END_VAR

VAR_OUTPUT
    z : REAL;
END_VAR

FUZZIFY x
    RANGE := (0 .. 10);
    TERM low  := (0, 1) (5, 0); // low end
    TERM high := TRIAN 2.50 5 10.0;
    (* before end *)
END_FUZZIFY

FUZZIFY y
    RANGE := (0 .. 1);
    TERM a  := (0, 1) (1, 0);
    TERM bb := (0, 0) (1, 1);
END_FUZZIFY

DEFUZZIFY z
    TERM s   := 1;
    TERM big := 20;
    METHOD : COG;
    DEFAULT := 0;
END_DEFUZZIFY

RULEBLOCK r
    AND : MIN;
    RULE 1 : IF x IS very low AND (y IS a OR NOT y IS bb) THEN z IS s;
    RULETABLE IF x AND y THEN z
                a    bb
        low  :  s    -
        high :  big  s
    END_RULETABLE
END_RULEBLOCK

END_FUNCTION_BLOCK
)";
    expect_formatted(messy, "messy.fcl", expected);
}

TEST(Fmt, TrailingCommentsAlignedAndKeptInOrder) {
    const std::string text = "(* head *)\n\nFUNCTION_BLOCK f\nVAR_INPUT x : REAL; (* a *)\n"
                             "long_name : REAL;   // b\nEND_VAR\n(* between *)\nVAR_OUTPUT y : REAL; END_VAR\n"
                             "END_FUNCTION_BLOCK (* tail *)\n// last\n";
    const std::string expected = "(* head *)\n\nFUNCTION_BLOCK f\n\nVAR_INPUT\n"
                                 "    x         : REAL; (* a *)\n    long_name : REAL; // b\nEND_VAR\n\n"
                                 "(* between *)\nVAR_OUTPUT\n    y : REAL;\nEND_VAR\n\n"
                                 "END_FUNCTION_BLOCK (* tail *)\n// last\n";
    expect_formatted(text, "t.fcl", expected);
}

TEST(Fmt, CommentsInsideAStatementStayOnItsLine) {
    // Between a term's points, inside a rule's condition, between a VAR name and its type, and a
    // line comment inside a statement spread over several lines: each stays on its statement's
    // line, right after it, in order, before the statement's own trailing comment.
    const std::string text = "FUNCTION_BLOCK f\nVAR_INPUT x (* metres *) : REAL; END_VAR\n"
                             "VAR_OUTPUT y : REAL; END_VAR\n"
                             "FUZZIFY x\n  TERM low := (0, 1) (* knee *) (5, 0); // low end\n"
                             "  TERM high := (5, 0) // rises\n    (10, 1);\nEND_FUZZIFY\n"
                             "DEFUZZIFY y TERM s := 1; METHOD : COGS; END_DEFUZZIFY\n"
                             "RULEBLOCK r\n  RULE 1 : IF x IS low (* the only one *) THEN y IS s;\nEND_RULEBLOCK\n"
                             "END_FUNCTION_BLOCK\n";
    const std::string expected = "FUNCTION_BLOCK f\n\nVAR_INPUT\n    x : REAL; (* metres *)\nEND_VAR\n\n"
                                 "VAR_OUTPUT\n    y : REAL;\nEND_VAR\n\n"
                                 "FUZZIFY x\n    TERM low  := (0, 1) (5, 0);  (* knee *) // low end\n"
                                 "    TERM high := (5, 0) (10, 1); // rises\nEND_FUZZIFY\n\n"
                                 "DEFUZZIFY y\n    TERM s := 1;\n    METHOD : COGS;\nEND_DEFUZZIFY\n\n"
                                 "RULEBLOCK r\n    RULE 1 : IF x IS low THEN y IS s; (* the only one *)\nEND_RULEBLOCK\n\n"
                                 "END_FUNCTION_BLOCK\n";
    expect_formatted(text, "inner.fcl", expected);
}
