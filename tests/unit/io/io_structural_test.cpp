// SPDX-License-Identifier: MIT
// Writers and readers of src/io on models built in code: JSON/FLL/FIS round trips give equal
// models, FCL text in each dialect, MATLAB parameter orders, and what each format refuses.
#include "model_equal.hpp"
#include "sample_engines.hpp"

#include <fuzzy/io/fcl.hpp>
#include <fuzzy/io/fis.hpp>
#include <fuzzy/io/fll.hpp>
#include <fuzzy/io/json.hpp>
#include <fuzzy/io/load_any.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <unistd.h>
#include <string>

namespace fs = std::filesystem;
using namespace fuzzy;
using fuzzy::test::Builder;
using fuzzy::test::model_difference;

namespace {

std::size_t count(const DiagnosticBag& bag, DiagId id) {
    return static_cast<std::size_t>(std::count_if(bag.diagnostics().begin(), bag.diagnostics().end(),
                                                  [&](const Diagnostic& d) { return d.id == id; }));
}

std::string messages(const DiagnosticBag& bag) {
    std::string s;
    for (const auto& d : bag.diagnostics()) s += std::string(diag_name(d.id)) + ": " + d.message + "\n";
    return s;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// One expectation per part: each of `parts` is in `text`.
void expect_contains(const std::string& text, std::initializer_list<const char*> parts) {
    for (const char* part : parts) EXPECT_TRUE(contains(text, part)) << "no '" << part << "' in\n" << text;
}

struct XyEngine {
    Builder b;
    model::VariableId x;
    model::VariableId y;
};

/// x (terms a, b) and y (term c) on [0, 1], and an empty block r, for the rule-writing tests.
XyEngine xy_engine() {
    Builder b;
    const auto x = b.input("x", 0, 1);
    const auto y = b.output("y", 0, 1);
    b.term(x, "a", model::Triangle{0, 0, 1});
    b.term(x, "b", model::Triangle{0, 1, 1});
    b.term(y, "c", model::Triangle{0, 0.5, 1});
    b.block("r");
    return {std::move(b), x, y};
}

/// `IF input IS term THEN output IS t`, each variable on [0, 1] with just that term.
model::Engine one_rule_engine(const std::string& input, const std::string& term, const std::string& output) {
    Builder b;
    const auto x = b.input(input, 0, 1);
    const auto y = b.output(output, 0, 1);
    b.term(x, term, model::Triangle{0, 0, 1});
    b.term(y, "t", model::Triangle{0, 0.5, 1});
    b.block("r");
    b.rule(b.is(x, term), {b.then(y, "t")});
    return b.e;
}

io::FclWriteOptions in_dialect(model::Dialect dialect) {
    io::FclWriteOptions options;
    options.dialect = dialect;
    return options;
}

// ------------------------------------------------------------------------------------------ JSON

TEST(Json, RoundTripKeepsEveryField) {
    for (const auto& engine : {test::tipper(), test::everything(), test::fll_friendly()}) {
        DiagnosticBag bag;
        const auto text = io::to_json_text(engine);
        const auto back = io::from_json_text(text, bag);
        ASSERT_TRUE(back.has_value()) << messages(bag) << text;
        EXPECT_EQ(model_difference(engine, *back), "") << text;
        EXPECT_EQ(io::to_json_text(*back), text); // and the text is stable
    }
}

TEST(Json, WritesNonFiniteNumbersAsStrings) {
    const auto text = io::to_json_text(test::everything());
    EXPECT_TRUE(contains(text, "\"-inf\"")) << text;
    EXPECT_TRUE(contains(text, "\"nan\""));
    EXPECT_TRUE(contains(text, "\"text\": \"IF x IS very somewhat tri AND (NOT (x IS gauss) OR w) THEN"))
        << text;
}

TEST(Json, SyntaxErrorIsLocated) {
    SourceManager sources;
    const auto& file = sources.add("bad.json", "{\n  \"name\": \"x\",\n  oops\n}");
    DiagnosticBag bag;
    EXPECT_FALSE(io::from_json(file, bag).has_value());
    ASSERT_EQ(bag.error_count(), 1u);
    const auto& d = bag.diagnostics().front();
    EXPECT_EQ(d.id, DiagId::syntax_error);
    EXPECT_EQ(d.span.file, file.id());
    EXPECT_EQ(file.line_column(d.span.begin).line, 3u);
}

TEST(Json, SchemaErrorNamesThePointer) {
    DiagnosticBag bag;
    const auto back = io::from_json_text(
        R"({"variables":[{"name":"x","kind":"input","terms":[{"name":"t","shape":"triangel","parameters":{}}]}]})", bag);
    EXPECT_FALSE(back.has_value());
    ASSERT_EQ(bag.error_count(), 1u);
    EXPECT_TRUE(contains(bag.diagnostics().front().message, "/variables/0/terms/0/shape")) << messages(bag);
    EXPECT_TRUE(contains(bag.diagnostics().front().message, "unknown shape 'triangel'"));
}

TEST(Json, UnknownTermInRuleIsAnError) {
    auto text = io::to_json_text(test::tipper());
    const auto at = text.find("\"term\": \"cheap\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 15, "\"term\": \"cheep\"");
    DiagnosticBag bag;
    EXPECT_FALSE(io::from_json_text(text, bag).has_value());
    EXPECT_TRUE(contains(messages(bag), "unknown term 'cheep' for variable 'tip'")) << messages(bag);
}

// ------------------------------------------------------------------------------------------ FLL

TEST(Fll, RoundTripOfAnFllEngineIsExact) {
    const auto engine = test::fll_friendly();
    DiagnosticBag bag;
    const auto text = io::to_fll(engine, bag);
    EXPECT_TRUE(bag.empty()) << messages(bag);
    SourceManager sources;
    const auto& file = sources.add("friendly.fll", text);
    const auto back = io::from_fll(file, bag);
    ASSERT_TRUE(back.has_value()) << messages(bag) << text;
    EXPECT_EQ(model_difference(engine, *back), "") << text;
    DiagnosticBag again;
    EXPECT_EQ(io::to_fll(*back, again), text);
}

TEST(Fll, WritesFuzzyliteSpelling) {
    DiagnosticBag bag;
    const auto text = io::to_fll(test::fll_friendly(), bag);
    expect_contains(text, {"Engine: friendly\n", "  term: high Ramp 0 1 0.9\n", "  term: lin Linear 2 -1 0.5\n",
                           "  defuzzifier: Centroid 200\n", "  defuzzifier: WeightedAverage Automatic\n",
                           "  conjunction: AlgebraicProduct\n",
                           "  rule: if a is very low or (c is neg and a is pts) then out is small\n",
                           "  rule: if c is not somewhat pos then out is big and ts is lin with 0.5\n"});
}

std::optional<model::Engine> fll_from_text(const std::string& name, const std::string& text, DiagnosticBag& bag) {
    SourceManager sources;
    return io::from_fll(sources.add(name, text), bag);
}

TEST(Fll, ReadsFuzzyliteOutput) {
    // as fuzzylite 6.0 exports the tipper (trimmed)
    const std::string text = "Engine: tipper\n"
                             "InputVariable: service\n  enabled: true\n  range: 0.000 10.000\n  lock-range: false\n"
                             "  term: poor Trapezoid 0.000 0.000 2.500 5.000\n  term: good Triangle 2.500 5.000 7.500\n"
                             "OutputVariable: mTip\n  enabled: true\n  range: 0.000 30.000\n  lock-range: false\n"
                             "  aggregation: Maximum\n  defuzzifier: Centroid 100\n  default: nan\n  lock-previous: false\n"
                             "  term: cheap Discrete 0 0 5 1 10 0\n  term: average Triangle 10.000 15.000 20.000\n"
                             "RuleBlock: mamdani\n  enabled: true\n  conjunction: AlgebraicProduct\n"
                             "  disjunction: AlgebraicSum\n  implication: Minimum\n  activation: General\n"
                             "  rule: if service is poor then mTip is cheap\n"
                             "  rule: if service is good then mTip is average with 0.5\n";
    DiagnosticBag bag;
    const auto e = fll_from_text("tipper.fll", text, bag);
    ASSERT_TRUE(e.has_value()) << messages(bag);
    EXPECT_EQ(e->name, "tipper");
    ASSERT_EQ(e->variables.size(), 2u);
    const auto& tip = e->variables[1];
    EXPECT_EQ(tip.resolution, 100u);
    EXPECT_EQ(tip.accumulation, model::SNorm::maximum);
    ASSERT_TRUE(std::holds_alternative<model::Points>(tip.terms[0].shape));
    EXPECT_EQ(std::get<model::Points>(tip.terms[0].shape).x, (std::vector<double>{0, 5, 10}));
    ASSERT_EQ(e->blocks.size(), 1u);
    EXPECT_EQ(e->blocks[0].rules.size(), 2u);
    EXPECT_EQ(e->blocks[0].rules[1].weight, 0.5);
}

/// Engine x: input a on [0, 1] with one term, output b with the term u, one rule.
std::string fll_a_to_b(const std::string& term_of_a, const std::string& rule) {
    return "Engine: x\nInputVariable: a\n  range: 0 1\n  term: " + term_of_a +
           "\nOutputVariable: b\n  range: 0 1\n  term: u Triangle 0 0.5 1\nRuleBlock: r\n  rule: " + rule + "\n";
}

TEST(Fll, ErrorsAreLocated) {
    const std::string text = fll_a_to_b("t Triangle 0 1", "if a is tt then b is u");
    SourceManager sources;
    const auto& file = sources.add("bad.fll", text);
    DiagnosticBag bag;
    EXPECT_FALSE(io::from_fll(file, bag).has_value());
    ASSERT_GE(bag.error_count(), 1u) << messages(bag);
    bool saw_count = false;
    for (const auto& d : bag.diagnostics()) {
        if (d.id == DiagId::wrong_parameter_count) {
            saw_count = true;
            EXPECT_EQ(file.line_column(d.span.begin).line, 4u);
        }
    }
    EXPECT_TRUE(saw_count) << messages(bag);
}

TEST(Fll, UnknownTermInRuleSuggests) {
    const std::string text = fll_a_to_b("low Triangle 0 0 1", "if a is lwo then b is u");
    SourceManager sources;
    const auto& file = sources.add("bad.fll", text);
    DiagnosticBag bag;
    EXPECT_FALSE(io::from_fll(file, bag).has_value());
    ASSERT_EQ(bag.error_count(), 1u);
    const auto& d = bag.diagnostics().front();
    EXPECT_EQ(d.id, DiagId::unknown_term);
    EXPECT_EQ(file.slice(d.span), "lwo");
    EXPECT_TRUE(contains(d.message, "did you mean 'low'")) << d.message;
}

TEST(Fll, BytesThatAreNotUtf8AreLocatedErrorsOutsideComments) {
    // a name with a UTF-16 surrogate (ED BA 80), one with a stray FF; the comment's byte is no error
    const std::string text = fll_a_to_b("lo\xED\xBA\x80w Triangle 0 0 1", "if a is lo\xED\xBA\x80w then b is u") +
                             "# a comment with \xFF\n";
    SourceManager sources;
    const auto& file = sources.add("bad.fll", text);
    DiagnosticBag bag;
    EXPECT_FALSE(io::from_fll(file, bag).has_value());
    ASSERT_EQ(count(bag, DiagId::invalid_character), 2u) << messages(bag);
    for (const auto& d : bag.diagnostics()) {
        if (d.id != DiagId::invalid_character) continue;
        EXPECT_EQ(file.slice(d.span), "\xED\xBA\x80");
        EXPECT_TRUE(contains(d.message, "invalid UTF-8 byte 0xED")) << d.message;
    }
    DiagnosticBag clean;
    EXPECT_TRUE(fll_from_text("ok.fll", fll_a_to_b("low Triangle 0 0 1", "if a is low then b is u") + "# \xFF\n", clean))
        << messages(clean);
}

TEST(Fll, ByteOrderMarkIsSkipped) {
    DiagnosticBag bag;
    const auto e = fll_from_text("bom.fll", "\xEF\xBB\xBF" + fll_a_to_b("low Triangle 0 0 1", "if a is low then b is u"), bag);
    ASSERT_TRUE(e.has_value()) << messages(bag);
    EXPECT_EQ(e->name, "x");
    EXPECT_EQ(bag.error_count(), 0u) << messages(bag);
}

TEST(Fll, EmptyAndBinaryFilesAreRefusedLikeFcl) {
    DiagnosticBag empty;
    EXPECT_FALSE(fll_from_text("empty.fll", " \n\t\n", empty).has_value());
    EXPECT_EQ(count(empty, DiagId::empty_file), 1u) << messages(empty);
    DiagnosticBag binary;
    EXPECT_FALSE(fll_from_text("nul.fll", std::string("Engine: a\0b\n", 12), binary).has_value());
    EXPECT_EQ(count(binary, DiagId::binary_file), 1u) << messages(binary);
}

TEST(Fll, FunctionTermsParseToATape) {
    const std::string text = "Engine: f\nInputVariable: inputX\n  range: 0 10\n  term: near Triangle 0 1 2\n"
                             "OutputVariable: fx\n  range: -1 1\n  defuzzifier: WeightedAverage Automatic\n"
                             "  term: f Function sin(inputX)/inputX + 2^-1\n"
                             "RuleBlock:\n  rule: if inputX is near then fx is f\n";
    DiagnosticBag bag;
    const auto e = fll_from_text("f.fll", text, bag);
    ASSERT_TRUE(e.has_value()) << messages(bag);
    const auto& f = std::get<model::Function>(e->variables[1].terms[0].shape);
    EXPECT_EQ(f.expr.text, "sin(inputX)/inputX + 2^-1");
    using Op = model::Expression::Op;
    std::vector<Op> ops;
    for (const auto& n : f.expr.tape) ops.push_back(n.op);
    EXPECT_EQ(ops, (std::vector<Op>{Op::variable, Op::sin, Op::variable, Op::divide, Op::number, Op::number,
                                    Op::negate, Op::power, Op::add}));
}

// ------------------------------------------------------------------------------------------ FIS

const char* every_mf_fis = R"(% every MATLAB membership function
[System]
Name='every'
Type='mamdani'
Version=2.0
NumInputs=1
NumOutputs=1
NumRules=2
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='bisector'

[Input1]
Name='x'
Range=[0 10]
NumMFs=11
MF1='tri':'trimf',[1 2 3]
MF2='trap':'trapmf',[1 2 3 4]
MF3='gauss':'gaussmf',[0.5 5]
MF4='g2':'gauss2mf',[0.5 4 1.5 6]
MF5='bell':'gbellmf',[2 4 6]
MF6='sig':'sigmf',[3 5]
MF7='dsig':'dsigmf',[5 2 5 7]
MF8='psig':'psigmf',[2 3 -5 8]
MF9='pi':'pimf',[1 4 5 10]
MF10='s':'smf',[1 8]
MF11='z':'zmf',[3 7]

[Output1]
Name='y'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[0 0 0.5]
MF2='hi':'trimf',[0.5 1 1]

[Rules]
1 , 1 (1) : 1
-3.2 , 2.05 (0.5) : 1
)";

TEST(Fis, MapsMatlabParameterOrders) {
    SourceManager sources;
    DiagnosticBag bag;
    const auto e = io::from_fis(sources.add("every.fis", every_mf_fis), bag);
    ASSERT_TRUE(e.has_value()) << messages(bag);
    const auto& t = e->variables[0].terms;
    ASSERT_EQ(t.size(), 11u);
    const auto& tri = std::get<model::Triangle>(t[0].shape);
    EXPECT_EQ((std::vector<double>{tri.a, tri.b, tri.c}), (std::vector<double>{1, 2, 3}));
    const auto& g = std::get<model::Gaussian>(t[2].shape); // gaussmf [sd mean]
    EXPECT_EQ(g.mean, 5);
    EXPECT_EQ(g.sd, 0.5);
    const auto& g2 = std::get<model::Gauss2>(t[3].shape); // gauss2mf [s1 m1 s2 m2]
    EXPECT_EQ((std::vector<double>{g2.mean_a, g2.sd_a, g2.mean_b, g2.sd_b}), (std::vector<double>{4, 0.5, 6, 1.5}));
    const auto& bell = std::get<model::Bell>(t[4].shape); // gbellmf [a b c] = width slope center
    EXPECT_EQ((std::vector<double>{bell.center, bell.width, bell.slope}), (std::vector<double>{6, 2, 4}));
    const auto& sig = std::get<model::Sigmoid>(t[5].shape); // sigmf [a c] = slope inflection
    EXPECT_EQ(sig.inflection, 5);
    EXPECT_EQ(sig.slope, 3);
    const auto& ds = std::get<model::SigmoidDifference>(t[6].shape); // dsigmf [a1 c1 a2 c2]
    EXPECT_EQ((std::vector<double>{ds.left, ds.rising, ds.falling, ds.right}), (std::vector<double>{2, 5, 5, 7}));
    EXPECT_TRUE(ds.clamped);
    const auto& ps = std::get<model::SigmoidProduct>(t[7].shape); // psigmf [a1 c1 a2 c2]
    EXPECT_EQ((std::vector<double>{ps.left, ps.rising, ps.falling, ps.right}), (std::vector<double>{3, 2, -5, 8}));
    const auto& pi = std::get<model::PiShape>(t[8].shape);
    EXPECT_EQ((std::vector<double>{pi.bottom_left, pi.top_left, pi.top_right, pi.bottom_right}),
              (std::vector<double>{1, 4, 5, 10}));
    EXPECT_EQ(std::get<model::SShape>(t[9].shape).end, 8);
    EXPECT_EQ(std::get<model::ZShape>(t[10].shape).start, 3);
    // system settings
    const auto& b = e->blocks.at(0);
    EXPECT_EQ(b.conjunction, model::TNorm::product);
    EXPECT_EQ(b.disjunction, model::SNorm::algebraic_sum);
    EXPECT_EQ(b.activation, model::TNorm::product);
    EXPECT_EQ(b.accumulation, model::SNorm::unbounded_sum);
    EXPECT_EQ(e->variables[1].defuzzifier, model::Defuzzifier::bisector);
    // -3.2: NOT very gauss; 2.05: somewhat hi
    ASSERT_EQ(b.rules.size(), 2u);
    EXPECT_EQ(b.rules[1].nodes[0].term, model::TermId{2});
    EXPECT_EQ(b.rules[1].nodes[0].hedges, (std::vector<model::Hedge>{model::Hedge::negation, model::Hedge::very}));
    EXPECT_EQ(b.rules[1].consequents[0].hedges, (std::vector<model::Hedge>{model::Hedge::somewhat}));
    EXPECT_EQ(b.rules[1].weight, 0.5);
}

TEST(Fis, BytesThatAreNotUtf8AreLocatedErrorsAndBinaryIsRefused) {
    SourceManager sources;
    const std::string text = "[System]\nName='t\xFF\xFE'\n% \xFF in a comment\n";
    const auto& file = sources.add("bad.fis", text);
    DiagnosticBag bag;
    EXPECT_FALSE(io::from_fis(file, bag).has_value());
    ASSERT_EQ(count(bag, DiagId::invalid_character), 1u) << messages(bag);
    for (const auto& d : bag.diagnostics()) {
        if (d.id == DiagId::invalid_character) {
            EXPECT_EQ(file.slice(d.span), "\xFF\xFE");
        }
    }
    DiagnosticBag binary;
    EXPECT_FALSE(io::from_fis(sources.add("nul.fis", std::string("[System]\0", 9)), binary).has_value());
    EXPECT_EQ(count(binary, DiagId::binary_file), 1u) << messages(binary);
}

TEST(Fis, RoundTripIsExact) {
    SourceManager sources;
    DiagnosticBag bag;
    const auto e = io::from_fis(sources.add("every.fis", every_mf_fis), bag);
    ASSERT_TRUE(e.has_value()) << messages(bag);
    const auto text = io::to_fis(*e, bag);
    EXPECT_EQ(bag.error_count(), 0u) << messages(bag);
    const auto back = io::from_fis(sources.add("back.fis", text), bag);
    ASSERT_TRUE(back.has_value()) << messages(bag) << text;
    EXPECT_EQ(model_difference(*e, *back), "") << text;
    expect_contains(text, {"MF3='gauss':'gaussmf',[0.5 5]", "MF5='bell':'gbellmf',[2 4 6]", "-3.20, 2.05 (0.5) : 1"});
}

TEST(Fis, RefusesWhatMatlabCannotSay) {
    DiagnosticBag bag;
    (void)io::to_fis(test::everything(), bag);
    EXPECT_GE(count(bag, DiagId::not_expressible), 5u) << messages(bag);
    const auto all = messages(bag);
    EXPECT_TRUE(contains(all, "MATLAB has no spike membership function")) << all;
    EXPECT_TRUE(contains(all, "one defuzzification method"));
}

TEST(Fis, ExtremelyHedgeIsReported) {
    std::string text = every_mf_fis;
    text.replace(text.find("-3.2"), 4, "-3.3");
    SourceManager sources;
    DiagnosticBag bag;
    EXPECT_FALSE(io::from_fis(sources.add("x.fis", text), bag).has_value());
    EXPECT_EQ(count(bag, DiagId::unknown_hedge), 1u) << messages(bag);
}

TEST(Fis, OctaveDemos) {
    const fs::path dir = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6";
    if (!fs::exists(dir)) GTEST_SKIP() << "octave-fuzzy-logic-toolkit is not installed (" << dir << ")";
    std::size_t read = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".fis") continue;
        SCOPED_TRACE(entry.path().filename().string());
        SourceManager sources;
        DiagnosticBag bag;
        const auto lib = io::load_any(entry.path().string(), sources, bag);
        const bool extremely = contains(messages(bag), "'extremely'");
        if (!lib) {
            // Octave's "extremely" (mu^3) has no equivalent; anything else is a bug
            EXPECT_TRUE(extremely) << messages(bag);
            continue;
        }
        ++read;
        const auto& e = lib->engines.at(0);
        EXPECT_FALSE(e.blocks.at(0).rules.empty());
        // FIS and JSON give the same model back; FLL and FCL write without errors
        DiagnosticBag out;
        const auto fis = io::to_fis(e, out);
        EXPECT_EQ(out.error_count(), 0u) << messages(out);
        const auto back = io::from_fis(sources.add("back.fis", fis), out);
        ASSERT_TRUE(back.has_value()) << messages(out) << fis;
        EXPECT_EQ(model_difference(e, *back), "");
        const auto json = io::from_json_text(io::to_json_text(e), out);
        ASSERT_TRUE(json.has_value());
        EXPECT_EQ(model_difference(e, *json), "");
        const auto fll = io::to_fll(e, out);
        EXPECT_EQ(out.error_count(), 0u) << messages(out);
        const auto fll_back = io::from_fll(sources.add("back.fll", fll), out);
        EXPECT_TRUE(fll_back.has_value()) << messages(out) << fll;
        (void)io::to_fcl(e, {}, out);
        EXPECT_EQ(out.error_count(), 0u) << messages(out);
    }
    EXPECT_GE(read, 4u);
}

// ------------------------------------------------------------------------------------------ FCL

TEST(FclIec, CanonicalText) {
    DiagnosticBag bag;
    const auto text = io::to_fcl(test::tipper(), {}, bag);
    EXPECT_TRUE(bag.empty()) << messages(bag);
    expect_contains(text, {"FUNCTION_BLOCK tipper\n\nVAR_INPUT\n    service : REAL;\n    food : REAL;\nEND_VAR\n",
                           "FUZZIFY service\n    RANGE := (0 .. 10);\n    TERM poor      := Gaussian 0 1.5;\n"
                           "    TERM good      := Gaussian 5 1.5;\n",
                           "    METHOD : COG;\n    DEFAULT := 0;\n    RANGE := (0 .. 30);\nEND_DEFUZZIFY\n",
                           "RULEBLOCK No1\n    AND : MIN;\n    OR : MAX;\n    ACT : MIN;\n    ACCU : MAX;\n",
                           "    RULE 1 : IF service IS poor OR food IS rancid THEN tip IS cheap;\n",
                           "    RULE 3 : IF service IS excellent OR food IS delicious THEN tip IS generous WITH 0.5;\n",
                           "END_FUNCTION_BLOCK\n"});
}

TEST(FclIec, ParenthesisesMixedAndOr) {
    auto [b, x, y] = xy_engine();
    b.rule(Builder::both(Builder::either(b.is(x, "a"), b.is(x, "b")), b.is(x, "a")), {b.then(y, "c")});
    b.rule(Builder::either(Builder::both(b.is(x, "a"), b.is(x, "b")), b.is(x, "a")), {b.then(y, "c")});
    b.rule(Builder::both(b.is(x, "a"), Builder::both(b.is(x, "b"), b.is(x, "a"))), {b.then(y, "c")});
    b.rule(Builder::negate(b.is(x, "a", {model::Hedge::very})), {b.then(y, "c")});
    DiagnosticBag bag;
    const auto text = io::to_fcl(b.e, {}, bag);
    expect_contains(text, {"IF (x IS a OR x IS b) AND x IS a THEN", "IF (x IS a AND x IS b) OR x IS a THEN",
                           "IF x IS a AND (x IS b AND x IS a) THEN", "IF NOT (x IS very a) THEN"});
}

TEST(FclIec, WritesEverythingTheModelHas) {
    DiagnosticBag bag;
    const auto text = io::to_fcl(test::everything(), {}, bag);
    EXPECT_EQ(bag.error_count(), 0u) << messages(bag);
    expect_contains(text, {"w : REAL := 0.25;", "TERM pts   := (0, 0) (w, 1) (2, 0);",
                           "TERM tri   := Triangle 0 1 2 0.75;", "TERM dsig  := DSIGM 2 4 3 6;",
                           "TERM g2    := GAUSS2 4 1 6 2;", "TERM s1  := SINGLETONS (1, 0.5) (2, 1);",
                           "TERM fn  := FUNCTION sin(x) + w;",
                           "ACCU : BSUM;", // y's own accumulation differs from its block's NSUM
                           "DEFAULT := NC;", "LOCK : RANGE;", "THEN y IS mid WITH 0.5, z IS lin WITH 0.75;",
                           "IF x IS NOT any THEN y IS NOT s1 WITH w WITH w;", "ENABLED : FALSE;"});
}

TEST(FclFuzzylite, Spelling) {
    auto options = in_dialect(model::Dialect::fuzzylite);
    options.indent = 2;
    DiagnosticBag bag;
    const auto text = io::to_fcl(test::tipper(), options, bag);
    EXPECT_TRUE(bag.empty()) << messages(bag);
    expect_contains(text, {"  service: REAL;\n", "DEFUZZIFY tip\n  RANGE := (0 .. 30);\n",
                           "  METHOD : COG;\n  ACCU : MAX;\n  DEFAULT := 0;\n",
                           "  RULE 1 : if service is poor or food is rancid then tip is cheap\n",
                           "  RULE 3 : if service is excellent or food is delicious then tip is generous with 0.5\n"});
    EXPECT_FALSE(contains(text, "RULEBLOCK No1\n  AND : MIN;\n  OR : MAX;\n  ACT : MIN;\n  ACCU"));
}

TEST(FclFuzzylite, PushesNotThroughDeMorganPairs) {
    auto [b, x, y] = xy_engine();
    b.rule(Builder::negate(Builder::either(b.is(x, "a"), b.is(x, "b", {model::Hedge::negation}))), {b.then(y, "c")});
    const auto options = in_dialect(model::Dialect::fuzzylite);
    DiagnosticBag bag;
    auto text = io::to_fcl(b.e, options, bag);
    EXPECT_TRUE(bag.empty()) << messages(bag);
    EXPECT_TRUE(contains(text, "if x is not a and x is b then y is c")) << text;
    // without a dual pair the rewrite would change the value: refused
    b.e.blocks[0].conjunction = model::TNorm::product;
    DiagnosticBag refused;
    text = io::to_fcl(b.e, options, refused);
    EXPECT_EQ(count(refused, DiagId::not_expressible), 1u) << messages(refused);
    EXPECT_TRUE(contains(text, "// RULE 1 not written"));
}

TEST(FclJfuzzylogic, Spelling) {
    Builder b;
    const auto x = b.input("x", 0, 10);
    const auto y = b.output("y", 0, 10);
    b.term(x, "bell", model::Bell{5, 2, 3});
    b.term(x, "wave", model::Cosine{5, 4});
    b.term(x, "sig", model::Sigmoid{5, 2});
    b.term(x, "dsig", model::SigmoidDifference{4, 2, 3, 6, true});
    b.term(x, "g", model::Gaussian{5, 1});
    b.term(x, "up", model::Ramp{2, 4});
    b.term(y, "tri", model::Triangle{0, 5, 10});
    b.term(y, "trap", model::Trapezoid{0, 1, 2, 3});
    b.var(y).accumulation = model::SNorm::algebraic_sum;
    auto& blk = b.block("No1");
    blk.conjunction = model::TNorm::hamacher_product;
    blk.disjunction = model::SNorm::einstein_sum;
    b.rule(Builder::both(b.is(x, "bell"), b.is(x, "wave", {model::Hedge::negation})), {b.then(y, "tri", 0.5)});
    b.rule(Builder::negate(Builder::either(b.is(x, "g"), b.is(x, "up"))), {b.then(y, "trap")});
    const auto options = in_dialect(model::Dialect::jfuzzylogic);
    DiagnosticBag bag;
    const auto text = io::to_fcl(b.e, options, bag);
    EXPECT_TRUE(bag.empty()) << messages(bag);
    EXPECT_FALSE(contains(text, "FUZZIFY x\n    RANGE")) << text;
    expect_contains(text, {"    x : REAL;\n    RANGE := (0 .. 10);\n", "TERM bell := GBELL 2 3 5;",
                           "TERM wave := COSINE 2 5;", "TERM sig  := SIGM 2 5;", "TERM dsig := DSIGM 2 4 3 6;",
                           "TERM g    := GAUSS 5 1;", "TERM up   := (2, 0) (4, 1);", "TERM tri  := TRIAN 0 5 10;",
                           "AND : HAMACHER;\n    OR : EINSTEIN;\n    ACT : MIN;\n    ACCU : PROBOR;\n",
                           "RULE 1 : IF x IS bell AND x IS NOT wave THEN y IS tri WITH 0.5;",
                           "RULE 2 : IF NOT (x IS g OR x IS up) THEN y IS trap;",
                           "METHOD : COG;\n    RANGE := (0 .. 10);\nEND_DEFUZZIFY"});
}

TEST(FclJfuzzylogic, RefusesWhatItCannotSay) {
    const auto options = in_dialect(model::Dialect::jfuzzylogic);
    DiagnosticBag bag;
    const auto text = io::to_fcl(test::everything(), options, bag);
    const auto all = messages(bag);
    expect_contains(all, {"jFuzzyLogic cannot express the spike term 'spike' of 'x'",
                          "jFuzzyLogic terms have no height ('tri' of 'x')", "cannot express rule 1",
                          "cannot lock the range"});
    EXPECT_FALSE(contains(text, "IS very")) << text;
    EXPECT_FALSE(contains(text, "Spike"));
}

TEST(FclJfuzzylogic, ReservedAndInvalidNames) {
    DiagnosticBag bag;
    (void)io::to_fcl(one_rule_engine("RANGE", "min", "y"), in_dialect(model::Dialect::jfuzzylogic), bag);
    EXPECT_EQ(count(bag, DiagId::not_expressible), 2u) << messages(bag);
}

TEST(Fcl, RenamesNamesThatAreNotIdentifiers) {
    DiagnosticBag bag;
    const auto text = io::to_fcl(one_rule_engine("Food-Quality", "Very-Bad", "Tip"), {}, bag);
    EXPECT_EQ(count(bag, DiagId::lossy_conversion), 2u) << messages(bag);
    EXPECT_TRUE(contains(text, "IF Food_Quality IS Very_Bad THEN Tip IS t;")) << text;
}

// ------------------------------------------------------------------------------------------ load_any

TEST(LoadAny, FormatByExtension) {
    EXPECT_EQ(io::format_of_path("a/b.fis"), io::Format::fis);
    EXPECT_EQ(io::format_of_path("a/b.FLL"), io::Format::fll);
    EXPECT_EQ(io::format_of_path("b.json"), io::Format::json);
    EXPECT_EQ(io::format_of_path("b.fcl"), io::Format::fcl);
    EXPECT_EQ(io::format_of_path("dir.v2/b"), io::Format::fcl);
    EXPECT_EQ(io::parse_format("FIS"), io::Format::fis);
    EXPECT_FALSE(io::parse_format("xml").has_value());
}

TEST(LoadAny, ReadsByExtensionOrOverride) {
    const auto dir = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzy_io_test");
    fs::create_directories(dir);
    const auto path = dir / "every.txt";
    std::ofstream(path) << every_mf_fis;
    SourceManager sources;
    DiagnosticBag bag;
    const auto lib = io::load_any(path.string(), sources, bag, io::Format::fis);
    ASSERT_TRUE(lib.has_value()) << messages(bag);
    EXPECT_EQ(lib->engines.at(0).name, "every");
    DiagnosticBag missing;
    EXPECT_FALSE(io::load_any((dir / "nope.fis").string(), sources, missing).has_value());
    EXPECT_EQ(count(missing, DiagId::file_unreadable), 1u);
}

} // namespace
