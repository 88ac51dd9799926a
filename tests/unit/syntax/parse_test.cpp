// SPDX-License-Identifier: MIT
// What the parser accepts: every construct and dialect quirk, and the spans it records.

#include "parse_test_util.hpp"
#include "support/files.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fuzzy::syntax::test {
namespace {

template <typename T, typename V>
const T& as(const V& v) {
    EXPECT_TRUE(std::holds_alternative<T>(v));
    return std::get<T>(v);
}

const FunctionBlock& only_block(const Parsed& p) {
    static const FunctionBlock none;
    EXPECT_TRUE(p.document.has_value()) << p.dump();
    if (!p.document || p.document->function_blocks.size() != 1) {
        ADD_FAILURE() << "expected exactly one function block";
        return none;
    }
    return p.document->function_blocks.front();
}

/// The `index`-th block of type Block in the only function block (a failure, and an empty block,
/// when there is none).
template <class Block>
const Block& nth_block(const Parsed& p, std::size_t index, const char* name) {
    std::size_t seen = 0;
    for (const BlockItem& item : only_block(p).items) {
        if (const auto* b = std::get_if<Block>(&item); b && seen++ == index) return *b;
    }
    ADD_FAILURE() << "no " << name << " " << index;
    static const Block none;
    return none;
}

const FuzzifyBlock& fuzzify(const Parsed& p, std::size_t index = 0) { return nth_block<FuzzifyBlock>(p, index, "FUZZIFY block"); }
const DefuzzifyBlock& defuzzify(const Parsed& p) { return nth_block<DefuzzifyBlock>(p, 0, "DEFUZZIFY block"); }
const RuleBlock& rule_block(const Parsed& p) { return nth_block<RuleBlock>(p, 0, "RULEBLOCK"); }

const TermDecl& term(const Parsed& p, std::size_t index = 0) { return as<TermDecl>(fuzzify(p).items.at(index)); }

Parsed parse_term(const std::string& body) {
    return parse_text(in_block("FUZZIFY x\n  TERM t := " + body + "\nEND_FUZZIFY"));
}

Parsed parse_rules(const std::string& rules) {
    return parse_text(in_block("RULEBLOCK rb\n" + rules + "\nEND_RULEBLOCK"));
}

const Rule& rule_at(const Parsed& p, std::size_t index = 0) { return as<Rule>(rule_block(p).items.at(index)); }

std::string read_input(const std::string& name) {
    return fuzzy::test::read_file(std::filesystem::path(FUZZY_TEST_DIR) / "inputs" / name);
}

// ---------------------------------------------------------------------------------------------
// Structure

TEST(Parse, MinimalFunctionBlock) {
    const Parsed p = parse_text("FUNCTION_BLOCK tipper\nEND_FUNCTION_BLOCK\n");
    const FunctionBlock& fb = only_block(p);
    ASSERT_TRUE(fb.name);
    EXPECT_EQ(fb.name->text, "tipper");
    EXPECT_TRUE(fb.items.empty());
    EXPECT_TRUE(p.diagnostics.empty()) << p.dump();
}

TEST(Parse, UnnamedFunctionBlockAndSeveralPerFile) {
    const Parsed p = parse_text("FUNCTION_BLOCK\nEND_FUNCTION_BLOCK\nFUNCTION_BLOCK b; END_FUNCTION_BLOCK\n"
                                "function_block c end_function_block");
    ASSERT_TRUE(p.document) << p.dump();
    ASSERT_EQ(p.document->function_blocks.size(), 3u);
    EXPECT_FALSE(p.document->function_blocks.at(0).name);
    EXPECT_EQ(p.document->function_blocks.at(1).name->text, "b");
    EXPECT_EQ(p.document->function_blocks.at(2).name->text, "c");
}

TEST(Parse, VarBlocks) {
    const Parsed p = parse_text(in_block("VAR_INPUT\n  a, b : REAL;\n  c : REAL := 0.5;\n"
                                         "  d : REAL; RANGE := (100 .. 150);\nEND_VAR\n"
                                         "VAR_OUTPUT out : REAL; END_VAR\nVAR tmp : REAL; END_VAR"));
    const FunctionBlock& fb = only_block(p);
    ASSERT_EQ(fb.items.size(), 3u);
    const VarBlock& in = as<VarBlock>(fb.items.at(0));
    EXPECT_EQ(in.section, VarSection::input);
    EXPECT_EQ(in.keyword.text, "VAR_INPUT");
    ASSERT_EQ(in.declarations.size(), 3u);
    ASSERT_EQ(in.declarations.at(0).names.size(), 2u);
    EXPECT_EQ(in.declarations.at(0).names.at(1).text, "b");
    EXPECT_EQ(in.declarations.at(0).type.text, "REAL");
    ASSERT_TRUE(in.declarations.at(1).initial);
    EXPECT_DOUBLE_EQ(in.declarations.at(1).initial->value, 0.5);
    ASSERT_TRUE(in.declarations.at(2).range);
    EXPECT_DOUBLE_EQ(in.declarations.at(2).range->low.value, 100);
    EXPECT_DOUBLE_EQ(in.declarations.at(2).range->high.value, 150);
    EXPECT_EQ(as<VarBlock>(fb.items.at(1)).section, VarSection::output);
    EXPECT_EQ(as<VarBlock>(fb.items.at(2)).section, VarSection::local);
}

TEST(Parse, FuzzifyItems) {
    const Parsed p = parse_text(in_block("FUZZIFY temp;\n RANGE := (0..10);\n ENABLED : TRUE;\n"
                                         " TERM cold := (0, 1) (10, 0);\nEND_FUZZIFY"));
    const FuzzifyBlock& b = fuzzify(p);
    EXPECT_EQ(b.variable.text, "temp");
    ASSERT_EQ(b.items.size(), 3u);
    const RangeDecl& r = as<RangeDecl>(b.items.at(0));
    EXPECT_DOUBLE_EQ(r.low.value, 0);
    EXPECT_DOUBLE_EQ(r.high.value, 10);
    const Setting& s = as<Setting>(b.items.at(1));
    EXPECT_EQ(s.keyword.text, "ENABLED");
    ASSERT_EQ(s.values.size(), 1u);
    EXPECT_EQ(s.values.at(0).text, "TRUE");
    EXPECT_EQ(as<TermDecl>(b.items.at(2)).name.text, "cold");
}

TEST(Parse, DefuzzifyItems) {
    const Parsed p = parse_text(in_block("DEFUZZIFY valve\n TERM closed := 0;\n ACCU : MAX;\n METHOD : COG 200;\n"
                                         " DEFAULT := nan | NC;\n RANGE := (-1 .. 1);\n LOCK : PREVIOUS | RANGE;\n"
                                         "END_DEFUZZIFY"));
    const DefuzzifyBlock& b = defuzzify(p);
    ASSERT_EQ(b.items.size(), 6u);
    EXPECT_EQ(as<Setting>(b.items.at(1)).keyword.text, "ACCU");
    const Setting& method = as<Setting>(b.items.at(2));
    EXPECT_EQ(method.values.at(0).text, "COG");
    ASSERT_TRUE(method.number);
    EXPECT_DOUBLE_EQ(method.number->value, 200);
    const DefaultDecl& d = as<DefaultDecl>(b.items.at(3));
    ASSERT_TRUE(d.value);
    EXPECT_TRUE(std::isnan(d.value->value));
    EXPECT_TRUE(d.no_change);
    const Setting& lock = as<Setting>(b.items.at(5));
    ASSERT_EQ(lock.values.size(), 2u);
    EXPECT_EQ(lock.values.at(0).text, "PREVIOUS");
    EXPECT_EQ(lock.values.at(1).text, "RANGE");
}

TEST(Parse, DefaultNoChange) {
    const Parsed p = parse_text(in_block("DEFUZZIFY v\n DEFAULT := NC;\nEND_DEFUZZIFY"));
    const DefaultDecl& d = as<DefaultDecl>(defuzzify(p).items.at(0));
    EXPECT_FALSE(d.value);
    EXPECT_TRUE(d.no_change);
}

TEST(Parse, DefuzzifyClosedWithEndFuzzifyWarns) {
    const Parsed p = parse_text(in_block("DEFUZZIFY v\n TERM a := 1;\nEND_FUZZIFY"));
    EXPECT_TRUE(p.document) << p.dump();
    EXPECT_TRUE(p.has(DiagId::wrong_end_keyword, 4, 1)) << p.dump();
}

TEST(Parse, AccuInBothPlaces) {
    const Parsed p = parse_text(in_block("DEFUZZIFY v\n TERM a := 1;\n ACCU : MAX;\nEND_DEFUZZIFY\n"
                                         "RULEBLOCK r\n ACCU : BSUM;\n AND : MIN; OR : MAX; ACT : PROD;\nEND_RULEBLOCK"));
    EXPECT_EQ(as<Setting>(defuzzify(p).items.at(1)).keyword.text, "ACCU");
    const RuleBlock& rb = rule_block(p);
    ASSERT_EQ(rb.items.size(), 4u);
    EXPECT_EQ(as<Setting>(rb.items.at(0)).keyword.text, "ACCU");
    EXPECT_EQ(as<Setting>(rb.items.at(3)).keyword.text, "ACT");
}

TEST(Parse, UnnamedRuleBlock) {
    const Parsed p = parse_text(in_block("RULEBLOCK\n ACT : MIN;\nEND_RULEBLOCK"));
    EXPECT_FALSE(rule_block(p).name);
}

TEST(Parse, OptionBlockIsOpaque) {
    const Parsed p = parse_text(in_block("OPTION\n anything at all : 1 2 3\nEND_OPTION\nOPTIONS x END_OPTIONS"));
    const FunctionBlock& fb = only_block(p);
    ASSERT_EQ(fb.items.size(), 2u);
    EXPECT_NE(as<OptionBlock>(fb.items.at(0)).text.find("anything at all : 1 2 3"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Lexical

TEST(Lexical, KeywordsAreCaseInsensitive) {
    const Parsed p = parse_text("function_block f\nfuzzify x\n term a := 1;\nend_fuzzify\n"
                                "RuleBlock r\n rule 1 : if x is a then y is b;\nend_ruleblock\nEnd_Function_Block");
    ASSERT_TRUE(p.document) << p.dump();
}

TEST(Lexical, IdentifiersKeepTheirCase) {
    const Parsed p = parse_term("Triangle 0 1 2");
    EXPECT_EQ(fuzzify(p).variable.text, "x");
    const auto& shape = as<ShapeBody>(term(p).body);
    EXPECT_EQ(shape.kind.text, "Triangle");
}

TEST(Lexical, CommentsOfEveryKindAreCollected) {
    const std::string text = "(* iec *)\n/* c\n block */\n// line\n# hash\n% percent at line start\n"
                             "FUNCTION_BLOCK f // trailing\n  % not at start is modulo, but here a comment\n"
                             "END_FUNCTION_BLOCK (* end *)";
    const Parsed p = parse_text(text);
    ASSERT_TRUE(p.document) << p.dump();
    const auto& comments = p.document->comments;
    ASSERT_EQ(comments.size(), 8u);
    EXPECT_EQ(comments.at(0).text, "(* iec *)");
    EXPECT_EQ(comments.at(1).text, "/* c\n block */");
    EXPECT_EQ(comments.at(2).text, "// line");
    EXPECT_EQ(comments.at(3).text, "# hash");
    EXPECT_EQ(comments.at(4).text, "% percent at line start");
    EXPECT_EQ(comments.at(5).text, "// trailing");
    EXPECT_EQ(comments.at(7).text, "(* end *)");
    EXPECT_EQ(p.text(comments.at(0).span), "(* iec *)");
    EXPECT_EQ(p.at(comments.at(5).span).line, 7u);
    EXPECT_EQ(p.at(comments.at(5).span).column, 18u);
}

TEST(Lexical, ByteOrderMarkIsSkipped) {
    const Parsed p = parse_text("\xEF\xBB\xBF" "FUNCTION_BLOCK f\nEND_FUNCTION_BLOCK");
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_EQ(p.document->function_blocks.at(0).name->span.begin, 18u);
}

TEST(Lexical, CrlfLineEnds) {
    const Parsed p = parse_text("FUNCTION_BLOCK f\r\nFUZZIFY x\r\n  TERM a := 1; // c\r\nEND_FUZZIFY\r\nEND_FUNCTION_BLOCK\r\n");
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_EQ(p.document->comments.at(0).text, "// c");
    const TermDecl& t = term(p);
    EXPECT_EQ(p.at(t.name.span).line, 3u);
    EXPECT_EQ(p.at(t.name.span).column, 8u);
}

TEST(Lexical, Numbers) {
    const Parsed p = parse_term("(.5, 1) (1e3, 0) (-2.5E-1, 1_000.0) (+3, 5.)");
    const auto& points = as<PointsBody>(term(p).body).points;
    ASSERT_EQ(points.size(), 4u);
    EXPECT_DOUBLE_EQ(points.at(0).x.number->value, 0.5);
    EXPECT_DOUBLE_EQ(points.at(1).x.number->value, 1000);
    EXPECT_DOUBLE_EQ(points.at(2).x.number->value, -0.25);
    EXPECT_DOUBLE_EQ(points.at(2).y.number->value, 1000);
    EXPECT_DOUBLE_EQ(points.at(3).x.number->value, 3);
    EXPECT_DOUBLE_EQ(points.at(3).y.number->value, 5);
}

TEST(Lexical, NanAndInfinity) {
    const Parsed p = parse_term("Ramp -inf inf NaN");
    const auto& params = as<ShapeBody>(term(p).body).params;
    ASSERT_EQ(params.size(), 3u);
    EXPECT_TRUE(std::isinf(params.at(0).number->value) && params.at(0).number->value < 0);
    EXPECT_TRUE(std::isinf(params.at(1).number->value) && params.at(1).number->value > 0);
    EXPECT_TRUE(std::isnan(params.at(2).number->value));
}

TEST(Lexical, RangeWithoutSpaces) {
    const Parsed p = parse_text(in_block("FUZZIFY x RANGE:=(0..10); RANGE := ( -1.5 .. .5 ) ; END_FUZZIFY"));
    const FuzzifyBlock& b = fuzzify(p);
    EXPECT_DOUBLE_EQ(as<RangeDecl>(b.items.at(0)).high.value, 10);
    EXPECT_DOUBLE_EQ(as<RangeDecl>(b.items.at(1)).low.value, -1.5);
    EXPECT_DOUBLE_EQ(as<RangeDecl>(b.items.at(1)).high.value, 0.5);
}

TEST(Lexical, OptionalSemicolons) {
    const Parsed p = parse_text("FUNCTION_BLOCK f;\nFUZZIFY x;\n TERM a := 1\n TERM b := (0,0) (1,1)\nEND_FUZZIFY\n"
                                "DEFUZZIFY y\n TERM c := 1\n METHOD : COGS\n DEFAULT := 0\nEND_DEFUZZIFY\n"
                                "RULEBLOCK r\n AND : MIN\n RULE 1 : IF x IS a THEN y IS c\n RULE 2 : IF x IS b THEN y IS c\n"
                                "END_RULEBLOCK\nEND_FUNCTION_BLOCK");
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_EQ(fuzzify(p).items.size(), 2u);
    EXPECT_EQ(defuzzify(p).items.size(), 3u);
    EXPECT_EQ(rule_block(p).items.size(), 3u);
}

TEST(Lexical, DottedIdentifierWarns) {
    const Parsed p = parse_rules("RULE 1 : IF color.brown THEN y IS b;");
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_EQ(rule_at(p).condition.operands.at(0).proposition->variable.text, "color.brown");
    EXPECT_TRUE(p.has(DiagId::dotted_identifier, 3, 13)) << p.dump();
}

TEST(Lexical, EqualsForAssignmentWarns) {
    const Parsed p = parse_text(in_block("DEFUZZIFY v\n DEFAULT = 0\n TERM a := 1;\nEND_DEFUZZIFY"));
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_TRUE(p.has(DiagId::equals_assignment, 3, 10)) << p.dump();
}

// ---------------------------------------------------------------------------------------------
// Terms

TEST(Terms, Points) {
    const Parsed p = parse_term("(0, 0) (5, 1), (10, 0);");
    const auto& points = as<PointsBody>(term(p).body).points;
    ASSERT_EQ(points.size(), 3u);
    EXPECT_DOUBLE_EQ(points.at(1).x.number->value, 5);
    EXPECT_EQ(p.text(points.at(1).span), "(5, 1)");
}

TEST(Terms, VariablesInPoints) {
    const Parsed p = parse_term("(0, 0) (low, 1) (-mid, 0);");
    const auto& points = as<PointsBody>(term(p).body).points;
    ASSERT_EQ(points.size(), 3u);
    ASSERT_TRUE(points.at(1).x.name);
    EXPECT_EQ(points.at(1).x.name->text, "low");
    EXPECT_FALSE(points.at(1).x.negated);
    ASSERT_TRUE(points.at(2).x.name);
    EXPECT_TRUE(points.at(2).x.negated);
    EXPECT_EQ(p.text(points.at(2).x.span), "-mid");
}

TEST(Terms, Singletons) {
    const Parsed a = parse_term("-5;");
    const auto& s = as<SingletonBody>(term(a).body);
    ASSERT_TRUE(s.value.number);
    EXPECT_DOUBLE_EQ(s.value.number->value, -5);
    const Parsed b = parse_term("setpoint;");
    EXPECT_EQ(as<SingletonBody>(term(b).body).value.name->text, "setpoint");
}

TEST(Terms, ExpressionsWithoutOperatorsAreSingletons) {
    const Parsed a = parse_term("- 5;");
    EXPECT_DOUBLE_EQ(as<SingletonBody>(term(a).body).value.number->value, -5);
    const Parsed b = parse_term("(x);");
    EXPECT_EQ(as<SingletonBody>(term(b).body).value.name->text, "x");
    const Parsed c = parse_term("- (x);");
    EXPECT_TRUE(as<SingletonBody>(term(c).body).value.negated);
}

TEST(Terms, JflShapes) {
    for (const char* body : {"TRIAN 0 5 10", "TRAPE 0 1 2 3", "GAUSS 5 2", "GAUSS2 1 2 3 4", "GBELL 2 4 5",
                             "SIGM -4 125", "DSIGM 1 2 3 4", "COSINE 2 5", "trian a b c"}) {
        const Parsed p = parse_term(std::string(body) + ";");
        ASSERT_TRUE(p.document) << body << "\n" << p.dump();
        const auto& shape = as<ShapeBody>(term(p).body);
        EXPECT_EQ(shape.kind.text, std::string(body).substr(0, shape.kind.text.size()));
        EXPECT_FALSE(shape.params.empty()) << body;
    }
}

TEST(Terms, Singletons_JflShape) {
    const Parsed p = parse_term("SINGLETONS (1, 0.5) (2, 1);");
    const auto& shape = as<ShapeBody>(term(p).body);
    EXPECT_EQ(shape.kind.text, "SINGLETONS");
    ASSERT_EQ(shape.points.size(), 2u);
    EXPECT_DOUBLE_EQ(shape.points.at(1).x.number->value, 2);
}

TEST(Terms, FuzzyliteShapesWithHeight) {
    for (const char* body : {"Triangle 0 5 10 0.5", "Trapezoid 0 1 2 3", "Rectangle 0 1", "Bell 5 2 3",
                             "Cosine 5 2", "Gaussian 3 0.2 0.5", "GaussianProduct 1 2 3 4", "PiShape 1 2 3 4",
                             "SShape 0 1", "ZShape 0 1", "Sigmoid 5 1", "SigmoidDifference 1 2 3 4",
                             "SigmoidProduct 1 2 3 4", "Spike 5 1", "Ramp 1 0", "Binary 0 inf", "Concave 1 2",
                             "Constant 0.5", "Linear 1 2 3", "Discrete 0 0 1 1 2 0"}) {
        const Parsed p = parse_term(std::string(body) + ";");
        ASSERT_TRUE(p.document) << body << "\n" << p.dump();
        const auto& shape = as<ShapeBody>(term(p).body);
        EXPECT_FALSE(shape.params.empty()) << body;
    }
    const Parsed discrete = parse_term("Discrete 0 0 1 1 2 0");
    EXPECT_EQ(as<ShapeBody>(term(discrete).body).params.size(), 6u);
}

TEST(Terms, UnknownShapeNameIsStillAShape) {
    const Parsed p = parse_term("Triangel 0 5 10;");
    const auto& shape = as<ShapeBody>(term(p).body);
    EXPECT_EQ(shape.kind.text, "Triangel");
    EXPECT_EQ(shape.params.size(), 3u);
}

TEST(Terms, FunctionBodies) {
    const Parsed p = parse_text(in_block("DEFUZZIFY y\n TERM high := FUNCTION (inVar * 3.0) + 5 * SIN(inVar);\n"
                                         " TERM fx := Function sin(inputX)/inputX;\nEND_DEFUZZIFY"));
    const DefuzzifyBlock& b = defuzzify(p);
    const auto& f = as<FunctionBody>(as<TermDecl>(b.items.at(0)).body);
    EXPECT_EQ(f.keyword.text, "FUNCTION");
    EXPECT_EQ(f.text, "(inVar * 3.0) + 5 * SIN(inVar)");
    ASSERT_EQ(f.expr.kind, Expr::Kind::add);
    EXPECT_EQ(f.expr.args.at(0).kind, Expr::Kind::multiply);
    const Expr& call = f.expr.args.at(1).args.at(1);
    EXPECT_EQ(call.kind, Expr::Kind::call);
    EXPECT_EQ(call.name, "SIN");
    ASSERT_EQ(call.args.size(), 1u);
    EXPECT_EQ(call.args.at(0).name, "inVar");
    const auto& g = as<FunctionBody>(as<TermDecl>(b.items.at(1)).body);
    EXPECT_EQ(g.keyword.text, "Function");
    EXPECT_EQ(g.expr.kind, Expr::Kind::divide);
}

TEST(Terms, ExpressionPrecedence) {
    const Parsed p = parse_term("FUNCTION -a ^ 2 ^ 3 % 4 - b * (c + 1)");
    const Expr& e = as<FunctionBody>(term(p).body).expr;
    // (-(a ^ (2 ^ 3)) % 4) - (b * (c + 1))
    ASSERT_EQ(e.kind, Expr::Kind::subtract);
    const Expr& lhs = e.args.at(0);
    ASSERT_EQ(lhs.kind, Expr::Kind::modulo);
    ASSERT_EQ(lhs.args.at(0).kind, Expr::Kind::negate);
    const Expr& pow = lhs.args.at(0).args.at(0);
    ASSERT_EQ(pow.kind, Expr::Kind::power);
    EXPECT_EQ(pow.args.at(1).kind, Expr::Kind::power);
    EXPECT_EQ(e.args.at(1).kind, Expr::Kind::multiply);
    EXPECT_EQ(e.args.at(1).args.at(1).kind, Expr::Kind::add);
}

TEST(Terms, ExpressionBodies) {
    const Parsed a = parse_term("1.0 * theta_depth;");
    const auto& e = as<ExpressionBody>(term(a).body).expr;
    EXPECT_EQ(e.kind, Expr::Kind::multiply);
    EXPECT_EQ(e.args.at(1).name, "theta_depth");
    EXPECT_EQ(a.text(e.args.at(1).name_span), "theta_depth");
    const Parsed b = parse_term("2*x + 3*y - 1");
    const auto& f = as<ExpressionBody>(term(b).body).expr;
    EXPECT_EQ(f.kind, Expr::Kind::subtract);
    EXPECT_EQ(b.text(f.span), "2*x + 3*y - 1");
    const Parsed c = parse_term("max(a, b, 1)");
    const auto& g = as<ExpressionBody>(term(c).body).expr;
    EXPECT_EQ(g.kind, Expr::Kind::call);
    EXPECT_EQ(g.args.size(), 3u);
}

// ---------------------------------------------------------------------------------------------
// Rules

TEST(Rules, FlatChainsKeepTheWrittenOrder) {
    const Parsed p = parse_rules("RULE 1 : IF a IS x OR b IS y AND c IS z THEN o IS t;");
    const Condition& c = rule_at(p).condition;
    ASSERT_EQ(c.operands.size(), 3u);
    ASSERT_EQ(c.connectives.size(), 2u);
    EXPECT_EQ(c.connectives.at(0), Connective::disjunction);
    EXPECT_EQ(c.connectives.at(1), Connective::conjunction);
    EXPECT_EQ(p.text(c.connective_spans.at(0)), "OR");
    EXPECT_EQ(p.text(c.connective_spans.at(1)), "AND");
    EXPECT_EQ(p.text(c.span), "a IS x OR b IS y AND c IS z");
}

TEST(Rules, ParenthesisedGroups) {
    const Parsed p = parse_rules("RULE 1 : IF (a IS x OR b IS y) AND NOT (c IS z) THEN o IS t;");
    const Condition& c = rule_at(p).condition;
    ASSERT_EQ(c.operands.size(), 2u);
    ASSERT_EQ(c.operands.at(0).group.size(), 1u);
    EXPECT_EQ(c.operands.at(0).group.at(0).operands.size(), 2u);
    EXPECT_EQ(c.operands.at(1).negations, 1u);
    ASSERT_EQ(c.operands.at(1).group.size(), 1u);
    EXPECT_EQ(p.text(c.operands.at(1).span), "NOT (c IS z)");
}

TEST(Rules, NotForms) {
    const Parsed p = parse_rules("RULE 1 : IF NOT a IS x AND b IS NOT y AND NOT NOT c THEN o IS t;\n"
                                 "RULE 2 : if d is not cold then o is t");
    const Condition& c = rule_at(p, 0).condition;
    EXPECT_EQ(c.operands.at(0).negations, 1u);
    EXPECT_FALSE(c.operands.at(0).proposition->is_not);
    EXPECT_TRUE(c.operands.at(1).proposition->is_not);
    EXPECT_EQ(c.operands.at(2).negations, 2u);
    EXPECT_FALSE(c.operands.at(2).proposition->term);
    EXPECT_TRUE(rule_at(p, 1).condition.operands.at(0).proposition->is_not);
}

TEST(Rules, Hedges) {
    const Parsed p = parse_rules("RULE 1 : if x is very somewhat cold and y is any then z is extremely hot");
    const Rule& r = rule_at(p);
    const Proposition& prop = *r.condition.operands.at(0).proposition;
    ASSERT_EQ(prop.hedges.size(), 2u);
    EXPECT_EQ(prop.hedges.at(0).text, "very");
    EXPECT_EQ(prop.hedges.at(1).text, "somewhat");
    EXPECT_EQ(prop.term->text, "cold");
    EXPECT_EQ(r.condition.operands.at(1).proposition->term->text, "any");
    ASSERT_EQ(r.conclusions.at(0).hedges.size(), 1u);
    EXPECT_EQ(r.conclusions.at(0).hedges.at(0).text, "extremely");
    EXPECT_EQ(r.conclusions.at(0).term->text, "hot");
}

TEST(Rules, BareVariables) {
    const Parsed p = parse_rules("RULE 1 : IF sub1 AND v1 OR v2 THEN out;");
    const Rule& r = rule_at(p);
    EXPECT_EQ(r.condition.operands.size(), 3u);
    EXPECT_FALSE(r.condition.operands.at(1).proposition->term);
    ASSERT_EQ(r.conclusions.size(), 1u);
    EXPECT_FALSE(r.conclusions.at(0).term);
}

TEST(Rules, ConclusionsAndWeights) {
    const Parsed p = parse_rules("RULE 1 : IF a IS x THEN o1 IS t WITH 0.5, o2 IS u AND o3 IS v WITH w_rule;\n"
                                 "RULE 2 : IF a IS x THEN (o1 IS t) WITH 0.25;\n"
                                 "RULE 3 : IF a IS x THEN o1 IS t, (o2 IS u);");
    const Rule& r1 = rule_at(p, 0);
    ASSERT_EQ(r1.conclusions.size(), 3u);
    ASSERT_TRUE(r1.conclusions.at(0).weight);
    EXPECT_DOUBLE_EQ(r1.conclusions.at(0).weight->number->value, 0.5);
    ASSERT_TRUE(r1.conclusions.at(2).weight); // an earlier conclusion has its own WITH
    EXPECT_EQ(r1.conclusions.at(2).weight->variable->text, "w_rule");
    EXPECT_FALSE(r1.weight);
    const Rule& r2 = rule_at(p, 1);
    ASSERT_EQ(r2.conclusions.size(), 1u);
    ASSERT_TRUE(r2.weight);
    EXPECT_DOUBLE_EQ(r2.weight->number->value, 0.25);
    EXPECT_EQ(rule_at(p, 2).conclusions.size(), 2u);
}

TEST(Rules, WeightsOnEveryConclusionStayThere) {
    const Parsed p = parse_rules("RULE 1 : IF a IS x THEN o1 IS t WITH 0.5, o2 IS u WITH 0.3;");
    const Rule& r = rule_at(p);
    EXPECT_FALSE(r.weight);
    ASSERT_EQ(r.conclusions.size(), 2u);
    ASSERT_TRUE(r.conclusions.at(1).weight);
    EXPECT_DOUBLE_EQ(r.conclusions.at(1).weight->number->value, 0.3);
}

TEST(Rules, Labels) {
    const Parsed p = parse_rules("RULE 1 : IF a THEN b;\nRULE1: IF a THEN b;\nRULE r_x : IF a THEN b;\n"
                                 "RULE : IF a THEN b;\nRULE 1.5 : IF a THEN b;\nRULE12 : IF a THEN b");
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_EQ(rule_at(p, 0).label->text, "1");
    EXPECT_EQ(rule_at(p, 1).label->text, "1");
    EXPECT_EQ(p.at(rule_at(p, 1).label->span).column, 5u);
    EXPECT_EQ(rule_at(p, 2).label->text, "r_x");
    EXPECT_FALSE(rule_at(p, 3).label);
    EXPECT_EQ(rule_at(p, 4).label->text, "1.5");
    EXPECT_EQ(rule_at(p, 5).label->text, "12");
}

TEST(Rules, FuzzyliteRulesWithoutSemicolons) {
    const Parsed p = parse_rules("  RULE 1 : if service is poor or food is rancid then tip is cheap\n"
                                 "  RULE 2 : if service is good then tip is average with 0.5\n"
                                 "  RULE 3 : if a is b then c is d and e is f");
    ASSERT_EQ(rule_block(p).items.size(), 3u);
    EXPECT_DOUBLE_EQ(rule_at(p, 1).weight->number->value, 0.5);
    EXPECT_EQ(rule_at(p, 2).conclusions.size(), 2u);
}

TEST(Rules, RuleFollowedBySettingWithoutSemicolon) {
    const Parsed p = parse_rules("RULE 1 : IF a IS b THEN c IS d AND e IS f\nAND : MIN\nRULE 2 : IF a THEN c");
    const RuleBlock& rb = rule_block(p);
    ASSERT_EQ(rb.items.size(), 3u);
    EXPECT_EQ(as<Rule>(rb.items.at(0)).conclusions.size(), 2u);
    EXPECT_EQ(as<Setting>(rb.items.at(1)).keyword.text, "AND");
}

// ---------------------------------------------------------------------------------------------
// Rule tables

const char* const table_text =
    "RULETABLE pitch_table : IF q AND theta_e THEN delta WITH 0.9\n"
    "          NL  NM  NS  ZE  PS  PM  PL\n"
    "    N  :  NL  NL  NM  NS  PS  PS  PM\n"
    "    ZE :  NM  NM  -   ZE  PS  PM  PM ;\n"
    "    P  :  NM  NS  NS  PS  PM  PL  PL\n"
    "END_RULETABLE";

TEST(RuleTables, Matrix) {
    const Parsed p = parse_rules(table_text);
    const RuleTable& t = as<RuleTable>(rule_block(p).items.at(0));
    EXPECT_EQ(t.label->text, "pitch_table");
    EXPECT_EQ(t.row_variable.text, "q");
    EXPECT_EQ(t.column_variable.text, "theta_e");
    EXPECT_EQ(t.connective, Connective::conjunction);
    EXPECT_EQ(t.output.text, "delta");
    EXPECT_DOUBLE_EQ(t.weight->number->value, 0.9);
    ASSERT_EQ(t.column_terms.size(), 7u);
    EXPECT_EQ(t.column_terms.at(6).text, "PL");
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_EQ(t.rows.at(1).term.text, "ZE");
    ASSERT_EQ(t.rows.at(1).cells.size(), 7u);
    EXPECT_FALSE(t.rows.at(1).cells.at(2));
    EXPECT_EQ(t.rows.at(1).cells.at(3)->text, "ZE");
    EXPECT_EQ(p.at(t.rows.at(1).cell_spans.at(2)).line, 6u);
    EXPECT_EQ(p.at(t.rows.at(1).cell_spans.at(2)).column, 19u);
    EXPECT_EQ(p.text(t.rows.at(1).cell_spans.at(2)), "-");
    EXPECT_EQ(p.text(t.rows.at(2).cell_spans.at(6)), "PL");
}

TEST(RuleTables, OrAndNoLabel) {
    const Parsed p = parse_rules("RULETABLE IF a OR b THEN c\n x y\n u : x -\n v : - y\nEND_RULETABLE\n"
                                 "RULE 1 : IF a IS u THEN c IS x;");
    const RuleTable& t = as<RuleTable>(rule_block(p).items.at(0));
    EXPECT_FALSE(t.label);
    EXPECT_EQ(t.connective, Connective::disjunction);
    EXPECT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(rule_block(p).items.size(), 2u);
}

// ---------------------------------------------------------------------------------------------
// Spans

TEST(Spans, PointAtTheToken) {
    const Parsed p = parse_text("FUNCTION_BLOCK f\nFUZZIFY temp\n    TERM cold := (0, 1) (10, 0);\nEND_FUZZIFY\n"
                                "RULEBLOCK r\n  RULE 3 : IF temp IS cold THEN valve IS open WITH 0.5;\nEND_RULEBLOCK\n"
                                "END_FUNCTION_BLOCK");
    const TermDecl& t = term(p);
    EXPECT_EQ(p.at(t.span).line, 3u);
    EXPECT_EQ(p.at(t.span).column, 5u);
    EXPECT_EQ(p.text(t.name.span), "cold");
    EXPECT_EQ(p.at(t.name.span).column, 10u);
    EXPECT_EQ(p.text(t.span), "TERM cold := (0, 1) (10, 0);");
    const Rule& r = rule_at(p);
    EXPECT_EQ(p.text(r.label->span), "3");
    const Proposition& prop = *r.condition.operands.at(0).proposition;
    EXPECT_EQ(p.text(prop.variable.span), "temp");
    EXPECT_EQ(p.at(prop.variable.span).line, 6u);
    EXPECT_EQ(p.at(prop.variable.span).column, 15u);
    EXPECT_EQ(p.text(prop.term->span), "cold");
    EXPECT_EQ(p.at(prop.term->span).column, 23u);
    EXPECT_EQ(p.text(prop.span), "temp IS cold");
    EXPECT_EQ(p.text(r.conclusions.at(0).term->span), "open");
    EXPECT_EQ(p.text(r.weight->span), "0.5");
    const FunctionBlock& fb = only_block(p);
    EXPECT_EQ(fb.span.begin, 0u);
    EXPECT_EQ(p.text(fb.span).substr(p.text(fb.span).size() - 18), "END_FUNCTION_BLOCK");
}

// ---------------------------------------------------------------------------------------------
// The IEC draft's own examples

TEST(IecExamples, CraneAnnexC) {
    const Parsed p = parse_text(read_input("iec_crane.fcl"));
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_TRUE(p.diagnostics.empty()) << p.dump();
    const DefuzzifyBlock& power = defuzzify(p);
    EXPECT_EQ(as<Setting>(power.items.at(5)).keyword.text, "ACCU");
    const RuleBlock& rb = rule_block(p);
    ASSERT_EQ(rb.items.size(), 7u);
    EXPECT_EQ(as<Rule>(rb.items.at(2)).conclusions.at(0).term->text, "pos_big");
}

TEST(IecExamples, ValveFigure531) {
    const Parsed p = parse_text(read_input("iec_valve.fcl"));
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_TRUE(p.diagnostics.empty()) << p.dump();
    EXPECT_EQ(as<PointsBody>(as<TermDecl>(fuzzify(p).items.at(1)).body).points.size(), 3u);
    EXPECT_DOUBLE_EQ(rule_at(p, 2).weight->number->value, 0.8);
}

TEST(IecExamples, Quirks) {
    const Parsed p = parse_text(read_input("iec_quirks.fcl"));
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_EQ(p.count(DiagId::dotted_identifier), 1u) << p.dump();
    const RuleBlock& rb = rule_block(p);
    ASSERT_EQ(rb.items.size(), 4u);
    const Rule& r1 = as<Rule>(rb.items.at(2));
    EXPECT_EQ(r1.label->text, "1");
    EXPECT_EQ(r1.conclusions.size(), 2u);
    const Rule& r2 = as<Rule>(rb.items.at(3));
    ASSERT_TRUE(r2.conclusions.at(0).weight);
    EXPECT_EQ(r2.conclusions.at(0).weight->variable->text, "w_rule1");
}

TEST(DocsExamples, LanguageMdSnippetsParse) {
    const Parsed p = parse_text(read_input("docs_examples.fcl"));
    ASSERT_TRUE(p.document) << p.dump();
    EXPECT_EQ(p.diagnostics.warning_count(), 1u) << p.dump(); // color.brown
    const RuleBlock& rb = rule_block(p);
    ASSERT_EQ(rb.items.size(), 7u);
    EXPECT_TRUE(std::holds_alternative<RuleTable>(rb.items.at(6)));
}

} // namespace
} // namespace fuzzy::syntax::test
