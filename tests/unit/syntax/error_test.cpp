// SPDX-License-Identifier: MIT
// What the parser refuses, where it says so, and that it never crashes, hangs or gives up early.

#include "parse_test_util.hpp"

#include <string>

namespace fuzzy::syntax::test {
namespace {

TEST(Errors, EmptyFile) {
    for (const char* text : {"", "  \n\t\r\n", "\xEF\xBB\xBF"}) {
        const Parsed p = parse_text(text);
        EXPECT_FALSE(p.document);
        EXPECT_EQ(p.count(DiagId::empty_file), 1u) << p.dump();
    }
}

TEST(Errors, OnlyCommentsHasNoFunctionBlock) {
    const Parsed p = parse_text("// nothing here\n");
    EXPECT_FALSE(p.document);
    EXPECT_EQ(p.diagnostics.error_count(), 1u) << p.dump();
}

TEST(Errors, BinaryFile) {
    std::string nul = "FUNCTION_BLOCK f\n";
    nul.push_back('\0');
    nul += "END_FUNCTION_BLOCK";
    const Parsed a = parse_text(nul);
    EXPECT_FALSE(a.document);
    EXPECT_TRUE(a.has(DiagId::binary_file, 2, 1)) << a.dump();

    std::string noise;
    for (int i = 0; i < 400; ++i) noise.push_back(static_cast<char>(0x80 + (i * 37) % 0x40));
    const Parsed b = parse_text(noise);
    EXPECT_FALSE(b.document);
    EXPECT_EQ(b.count(DiagId::binary_file), 1u) << b.dump();
}

TEST(Errors, FileTooLarge) {
    ParseOptions options;
    options.max_file_bytes = 10;
    const Parsed p = parse_text("FUNCTION_BLOCK f\nEND_FUNCTION_BLOCK", options);
    EXPECT_FALSE(p.document);
    EXPECT_EQ(p.count(DiagId::file_too_large), 1u);
}

TEST(Errors, UnterminatedCommentsAreReportedWhereTheyStart) {
    const Parsed a = parse_text("FUNCTION_BLOCK f\n  (* open\nEND_FUNCTION_BLOCK\n");
    EXPECT_FALSE(a.document);
    EXPECT_TRUE(a.has(DiagId::unterminated_comment, 2, 3)) << a.dump();
    const Parsed b = parse_text("FUNCTION_BLOCK f\nEND_FUNCTION_BLOCK\n   /* open");
    EXPECT_FALSE(b.document);
    EXPECT_TRUE(b.has(DiagId::unterminated_comment, 3, 4)) << b.dump();
}

TEST(Errors, InvalidCharacters) {
    const Parsed p = parse_text(in_block("FUZZIFY x\n  TERM a := 1 @;\n  TERM b := \xC3\xA9;\nEND_FUZZIFY"));
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::invalid_character, 3, 15)) << p.dump();
    EXPECT_TRUE(p.has(DiagId::invalid_character, 4, 13)) << p.dump();
}

TEST(Errors, InvalidNumber) {
    const Parsed p = parse_text(in_block("FUZZIFY x\n  TERM a := TRIAN 0 5abc 10;\nEND_FUZZIFY"));
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::invalid_number, 3, 21)) << p.dump();
}

TEST(Errors, MissingAssignAfterTermName) {
    const Parsed p = parse_text(in_block("FUZZIFY temp\n  TERM cold (0, 1) (10, 0);\nEND_FUZZIFY"));
    EXPECT_FALSE(p.document);
    ASSERT_TRUE(p.has(DiagId::expected_token, 3, 13)) << p.dump();
    EXPECT_EQ(p.diagnostics.diagnostics()[0].message, "expected ':=' after term name 'cold'");
}

TEST(Errors, MissingThenNamesTheRule) {
    const Parsed p = parse_text(in_block("RULEBLOCK r\n  RULE 3 : IF a IS b c IS d;\nEND_RULEBLOCK"));
    EXPECT_FALSE(p.document);
    ASSERT_TRUE(p.has(DiagId::expected_token, 3, 24)) << p.dump();
    EXPECT_EQ(p.diagnostics.diagnostics()[0].message, "expected 'THEN' in rule 3");
}

TEST(Errors, SeveralErrorsInOneFile) {
    const Parsed p = parse_text("FUNCTION_BLOCK f\n"             // 1
                                "FUZZIFY temp\n"                 // 2
                                "  TERM cold (0, 1);\n"          // 3
                                "  TERM warm := (0, 1) (1,;\n"   // 4
                                "  TERM hot := TRIAN 1 2 3;\n"   // 5
                                "END_FUZZIFY\n"                  // 6
                                "DEFUZZIFY v\n"                  // 7
                                "  METHOD COG;\n"                // 8
                                "  DEFAULT := ;\n"               // 9
                                "END_DEFUZZIFY\n"                // 10
                                "RULEBLOCK r\n"                  // 11
                                "  RULE 1 : IF temp IS THEN v IS a;\n"  // 12
                                "  RULE 2 : IF temp IS hot v IS a;\n"   // 13
                                "  RULE 3 : IF temp IS hot THEN v IS a;\n"
                                "END_RULEBLOCK\n"
                                "END_FUNCTION_BLOCK\n");
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::expected_token, 3, 13)) << p.dump();
    EXPECT_TRUE(p.has(DiagId::expected_token, 4, 26)) << p.dump();
    EXPECT_TRUE(p.has(DiagId::expected_token, 8, 10)) << p.dump();
    EXPECT_TRUE(p.has(DiagId::expected_token, 9, 14)) << p.dump();
    EXPECT_TRUE(p.has(DiagId::expected_token, 12, 23)) << p.dump();
    EXPECT_TRUE(p.has(DiagId::expected_token, 13, 29)) << p.dump();
    EXPECT_EQ(p.diagnostics.error_count(), 6u) << p.dump();
}

TEST(Errors, MissingEndKeywordsAreLocated) {
    const Parsed p = parse_text("FUNCTION_BLOCK f\nFUZZIFY a\n  TERM x := 1;\nDEFUZZIFY b\n  TERM y := 1;\nEND_DEFUZZIFY\n");
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::expected_token, 4, 1)) << p.dump();  // END_FUZZIFY before DEFUZZIFY
    EXPECT_EQ(p.diagnostics.error_count(), 2u) << p.dump();       // and END_FUNCTION_BLOCK at the end
}

TEST(Errors, UnexpectedTokenInBlock) {
    const Parsed p = parse_text(in_block("FUZZIFY a\n  TERM x := 1;\n  garbage here;\n  TERM y := 2;\nEND_FUZZIFY"));
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::unexpected_token, 4, 3)) << p.dump();
    EXPECT_EQ(p.diagnostics.error_count(), 1u) << p.dump();
}

TEST(Errors, TextOutsideFunctionBlock) {
    const Parsed p = parse_text("hello\nFUNCTION_BLOCK f\nEND_FUNCTION_BLOCK\n");
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::expected_token, 1, 1)) << p.dump();
}

TEST(Errors, MalformedRuleTableRows) {
    const Parsed p = parse_text(in_block("RULEBLOCK r\nRULETABLE IF a AND b THEN c\n  x y z\n  u : x y\n"
                                         "  v : x y z -\n  w : x y z\nEND_RULETABLE\nEND_RULEBLOCK"));
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::malformed_rule_table, 5, 3)) << p.dump();
    EXPECT_TRUE(p.has(DiagId::malformed_rule_table, 6, 3)) << p.dump();
    EXPECT_EQ(p.diagnostics.error_count(), 2u) << p.dump();
}

TEST(Errors, RuleTableWithoutEnd) {
    const Parsed p = parse_text(in_block("RULEBLOCK r\nRULETABLE IF a AND b THEN c\n  x y\n  u : x y\nEND_RULEBLOCK"));
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::expected_token, 6, 1)) << p.dump();
}

TEST(Errors, DeepNestingIsRefusedNotOverflowed) {
    const std::string deep(100000, '(');
    const Parsed a = parse_text(in_block("RULEBLOCK r\n RULE 1 : IF " + deep + "a IS b THEN c IS d;\nEND_RULEBLOCK"));
    EXPECT_FALSE(a.document);
    EXPECT_EQ(a.count(DiagId::nesting_too_deep), 1u) << a.dump();
    const Parsed b = parse_text(in_block("FUZZIFY x\n TERM t := " + deep + "1;\nEND_FUZZIFY"));
    EXPECT_FALSE(b.document);
    EXPECT_EQ(b.count(DiagId::nesting_too_deep), 1u) << b.dump();
    const Parsed c = parse_text(in_block("FUZZIFY x\n TERM t := FUNCTION " + std::string(100000, '-') + "1;\nEND_FUZZIFY"));
    EXPECT_FALSE(c.document);
    EXPECT_EQ(c.count(DiagId::nesting_too_deep), 1u) << c.dump();
}

TEST(Errors, LongAndRightNestedExpressionsAreRefused) {
    std::string chain = "1";
    for (int i = 0; i < 5000; ++i) chain += "+1";
    const Parsed a = parse_text(in_block("FUZZIFY x\n TERM t := FUNCTION " + chain + ";\nEND_FUZZIFY"));
    EXPECT_FALSE(a.document);
    EXPECT_EQ(a.count(DiagId::nesting_too_deep), 1u) << a.dump();
    std::string power = "2";
    for (int i = 0; i < 100000; ++i) power += "^2";
    const Parsed b = parse_text(in_block("FUZZIFY x\n TERM t := " + power + ";\nEND_FUZZIFY"));
    EXPECT_FALSE(b.document);
    EXPECT_EQ(b.count(DiagId::nesting_too_deep), 1u) << b.dump();
}

TEST(Errors, NestingLimitIsAnOption) {
    ParseOptions options;
    options.max_nesting_depth = 2;
    const std::string rules = "RULEBLOCK r\n RULE 1 : IF ((a IS b)) THEN c IS d;\n RULE 2 : IF (((a IS b))) THEN c IS d;\nEND_RULEBLOCK";
    const Parsed p = parse_text(in_block(rules), options);
    EXPECT_FALSE(p.document);
    EXPECT_TRUE(p.has(DiagId::nesting_too_deep, 4, 16)) << p.dump();
    EXPECT_EQ(p.diagnostics.error_count(), 1u) << p.dump();
}

TEST(Errors, ErrorFloodStopsAtTheLimit) {
    std::string body = "FUZZIFY x\n";
    for (int i = 0; i < 500; ++i) body += "  TERM t" + std::to_string(i) + " 1;\n";
    body += "END_FUZZIFY";
    const Parsed p = parse_text(in_block(body));
    EXPECT_FALSE(p.document);
    EXPECT_EQ(p.diagnostics.error_count(), 101u) << p.dump(); // 100, then "too many errors"
    EXPECT_NE(p.diagnostics.diagnostics().back().message.find("too many errors"), std::string::npos);
}

TEST(Errors, NestingWithinTheLimitIsFine) {
    const std::string open(30, '('), close(30, ')');
    const Parsed p = parse_text(in_block("RULEBLOCK r\n RULE 1 : IF " + open + "a IS b" + close + " THEN c IS d;\nEND_RULEBLOCK"));
    EXPECT_TRUE(p.document) << p.dump();
}

TEST(Errors, GarbageNeverCrashesOrHangs) {
    std::string garbage;
    unsigned state = 12345;
    const char alphabet[] = "()*/;:=.,+-|^% \n\tabcIFTHENRULETERMEND_FUZZIFY0123456789";
    for (int i = 0; i < 20000; ++i) {
        state = state * 1103515245u + 12345u;
        garbage.push_back(alphabet[(state >> 16) % (sizeof alphabet - 1)]);
    }
    const Parsed p = parse_text("FUNCTION_BLOCK f\nFUZZIFY x\n" + garbage + "\nRULEBLOCK r\n" + garbage);
    EXPECT_FALSE(p.document);
    EXPECT_GT(p.diagnostics.error_count(), 0u);
    EXPECT_LE(p.diagnostics.error_count(), 101u);
}

TEST(Errors, TruncatedFilesAtEveryLength) {
    const std::string text = "FUNCTION_BLOCK f\nVAR_INPUT x : REAL; END_VAR\nFUZZIFY x\n TERM a := (0,1) (1,0);\n"
                             " TERM b := FUNCTION 2*x + 1;\nEND_FUZZIFY\nRULEBLOCK r\n AND : MIN;\n"
                             " RULE 1 : IF x IS a AND NOT (x IS b) THEN y IS c WITH 0.5;\n"
                             " RULETABLE IF x AND x THEN y\n a b\n a : c -\n b : - c\n END_RULETABLE\n"
                             "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    for (std::size_t n = 1; n < text.size(); ++n) {
        const Parsed p = parse_text(text.substr(0, n));
        if (!p.document) {
            EXPECT_GT(p.diagnostics.error_count(), 0u) << n;
        }
    }
    EXPECT_TRUE(parse_text(text).document);
}

} // namespace
} // namespace fuzzy::syntax::test
