// Evaluation with NaN, ±inf, values far outside RANGE and denormals: the results docs/reliability.md
// ("Special values at evaluation time") promises, one test per kind of value.
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/fuzzy.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace fuzzy;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double denorm_min = std::numeric_limits<double>::denorm_min();

CompiledEngine tipper() { return load_or_throw(std::string(FUZZY_SOURCE_DIR) + "/rules/tipper.fcl"); }

double tip(const CompiledEngine& engine, Workspace& ws, double service, double food) {
    const double in[] = {service, food};
    double out[1] = {0.0};
    evaluate(engine, in, out, ws);
    return out[0];
}

// One input x (RANGE 0 .. 10) with the given FUZZIFY lines, one output y (RANGE 0 .. 10, COG).
CompiledEngine one_input(const std::string& fuzzify, const std::string& defuzzify_extra = "DEFAULT := 5;") {
    const std::string text = "FUNCTION_BLOCK f\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n"
                             "FUZZIFY x\nRANGE := (0 .. 10);\n" + fuzzify + "\nEND_FUZZIFY\n"
                             "DEFUZZIFY y\nRANGE := (0 .. 10);\nTERM lo := (0, 0) (2, 1) (4, 0);\n"
                             "TERM hi := (6, 0) (8, 1) (10, 0);\nMETHOD : COG;\n" + defuzzify_extra + "\nEND_DEFUZZIFY\n"
                             "RULEBLOCK r\nRULE 1 : IF x IS a THEN y IS lo;\nRULE 2 : IF x IS b THEN y IS hi;\n"
                             "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    SourceManager sources;
    DiagnosticBag diags;
    auto engine = load_string(text, "one_input.fcl", sources, diags);
    if (!engine) {
        std::ostringstream rendered;
        render_text(rendered, diags.diagnostics(), sources);
        ADD_FAILURE() << rendered.str();
        throw LoadError(rendered.str());
    }
    return std::move(*engine);
}

double run(const CompiledEngine& engine, Workspace& ws, double x) {
    const double in[] = {x};
    double out[1] = {0.0};
    evaluate(engine, in, out, ws);
    return out[0];
}

// Every membership shape with ordinary parameters (not the Takagi-Sugeno ones, which are not degrees).
std::vector<std::pair<std::string, model::Membership>> shapes() {
    return {
        {"triangle", model::Triangle{0, 5, 10}},
        {"trapezoid", model::Trapezoid{0, 2, 8, 10}},
        {"rectangle", model::Rectangle{2, 8}},
        {"ramp up", model::Ramp{2, 8}},
        {"ramp down", model::Ramp{8, 2}},
        {"points", model::Points{{0, 5, 10}, {1, 0, 1}}},
        {"singleton", model::Singleton{5}},
        {"singletons", model::Singletons{{1, 5}, {0.5, 1}}},
        {"gaussian", model::Gaussian{5, 2}},
        {"gaussian product", model::GaussianProduct{3, 1, 7, 1}},
        {"gauss2", model::Gauss2{3, 1, 7, 1}},
        {"bell", model::Bell{5, 2, 3}},
        {"cosine", model::Cosine{5, 4}},
        {"sigmoid", model::Sigmoid{5, 2}},
        {"sigmoid falling", model::Sigmoid{5, -2}},
        {"sigmoid difference", model::SigmoidDifference{2, 3, 3, 8, false}},
        {"dsigm", model::SigmoidDifference{2, 3, 3, 8, true}},
        {"sigmoid product", model::SigmoidProduct{2, 3, -3, 8}},
        {"pi", model::PiShape{1, 4, 6, 9}},
        {"s", model::SShape{2, 8}},
        {"z", model::ZShape{2, 8}},
        {"spike", model::Spike{5, 2}},
        {"binary up", model::Binary{5, inf}},
        {"binary down", model::Binary{5, -inf}},
        {"concave up", model::Concave{2, 8}},
        {"concave down", model::Concave{8, 2}},
    };
}

double mu(const model::Membership& shape, double x) {
    model::Term term;
    term.name = "t";
    term.shape = shape;
    return term_membership(term, x);
}

} // namespace

// NaN: a membership of a NaN input is NaN; a rule whose condition reads it does not fire, even
// through OR or NOT; an output no rule fires for gets its DEFAULT.
TEST(SpecialValues, NanInputFiresNoRuleThatReadsIt) {
    for (const auto& [name, shape] : shapes()) EXPECT_TRUE(std::isnan(mu(shape, nan_value))) << name;

    const CompiledEngine engine = tipper();
    Workspace ws(engine);
    // Rule 1 is `service IS poor OR food IS rancid`: food 0 is fully rancid, but the NaN service
    // makes the whole condition NaN, so nothing fires and tip is the DEFAULT 0.
    EXPECT_EQ(tip(engine, ws, nan_value, 0.0), 0.0);
    EXPECT_EQ(tip(engine, ws, nan_value, nan_value), 0.0);
    const auto degrees = ws.rule_degrees();
    ASSERT_EQ(degrees.size(), 3u);
    for (const double d : degrees) EXPECT_EQ(d, 0.0);
    // A NaN food stops rules 1 and 3, which read it; rule 2 (`service IS good`) still fires, so tip
    // is the centroid of `average` alone.
    EXPECT_DOUBLE_EQ(tip(engine, ws, 3.0, nan_value), 15.0);
    EXPECT_EQ(ws.rule_degrees()[0], 0.0);
    EXPECT_DOUBLE_EQ(ws.rule_degrees()[1], 2.0 / 3.0);
    EXPECT_EQ(ws.rule_degrees()[2], 0.0);
}

TEST(SpecialValues, NanInputGivesDefaultNanOrThePreviousValue) {
    const std::string terms = "TERM a := (0, 1) (5, 0);\nTERM b := (5, 0) (10, 1);";
    {
        const CompiledEngine engine = one_input(terms, "DEFAULT := 5;");
        Workspace ws(engine);
        EXPECT_EQ(run(engine, ws, nan_value), 5.0);
    }
    {
        const CompiledEngine engine = one_input(terms, "");
        Workspace ws(engine);
        EXPECT_TRUE(std::isnan(run(engine, ws, nan_value))) << "no DEFAULT: NaN";
    }
    {
        const CompiledEngine engine = one_input(terms, "DEFAULT := NC;");
        Workspace ws(engine);
        EXPECT_TRUE(std::isnan(run(engine, ws, nan_value))) << "NC with no previous value: NaN";
        const double before = run(engine, ws, 1.0);
        ASSERT_FALSE(std::isnan(before));
        EXPECT_EQ(run(engine, ws, nan_value), before) << "NC keeps the last output";
        ws.reset();
        EXPECT_TRUE(std::isnan(run(engine, ws, nan_value))) << "reset() forgets it";
    }
}

// ±inf: every shape gives a degree in [0, 1] (never NaN), its limit at that end.
TEST(SpecialValues, InfiniteInputsGiveTheShapesLimits) {
    for (const auto& [name, shape] : shapes())
        for (const double x : {inf, -inf, 1e308, -1e308, std::numeric_limits<double>::max(),
                               std::numeric_limits<double>::lowest()}) {
            const double m = mu(shape, x);
            EXPECT_TRUE(m >= 0.0 && m <= 1.0) << name << " at " << x << " gives " << m;
        }
    // Shapes that extend to the end keep their end value, the others vanish.
    EXPECT_EQ(mu(model::Points{{0, 5, 10}, {1, 0, 1}}, inf), 1.0);
    EXPECT_EQ(mu(model::Points{{0, 5, 10}, {1, 0, 1}}, -inf), 1.0);
    EXPECT_EQ(mu(model::Sigmoid{5, 2}, inf), 1.0);
    EXPECT_EQ(mu(model::Sigmoid{5, 2}, -inf), 0.0);
    EXPECT_EQ(mu(model::Ramp{2, 8}, inf), 1.0);
    EXPECT_EQ(mu(model::SShape{2, 8}, inf), 1.0);
    EXPECT_EQ(mu(model::ZShape{2, 8}, -inf), 1.0);
    EXPECT_EQ(mu(model::Concave{2, 8}, inf), 1.0);
    EXPECT_EQ(mu(model::Binary{5, inf}, inf), 1.0);
    EXPECT_EQ(mu(model::Gaussian{5, 2}, inf), 0.0);
    EXPECT_EQ(mu(model::Bell{5, 2, 3}, -inf), 0.0);
    EXPECT_EQ(mu(model::Triangle{0, 5, 10}, inf), 0.0);
    EXPECT_EQ(mu(model::Trapezoid{0, 2, 8, 10}, -inf), 0.0);
}

// Beyond RANGE nothing is clamped: the tipper's points terms are flat past their last point, so
// service = +inf, 1e308 or 1e6 is service = 10 bit for bit, and -inf is 0.
TEST(SpecialValues, InputsFarOutsideRangeFireTheEdgeTerms) {
    const CompiledEngine engine = tipper();
    Workspace ws(engine);
    for (const double food : {0.0, 3.0, 7.0, 10.0}) {
        const double at_top = tip(engine, ws, 10.0, food), at_bottom = tip(engine, ws, 0.0, food);
        for (const double x : {inf, 1e308, 1e6}) EXPECT_EQ(tip(engine, ws, x, food), at_top) << x << ", " << food;
        for (const double x : {-inf, -1e308, -1e6}) EXPECT_EQ(tip(engine, ws, x, food), at_bottom) << x << ", " << food;
        EXPECT_EQ(tip(engine, ws, food, inf), tip(engine, ws, food, 10.0)) << food;
    }
}

// A shape that vanishes far out fires nothing there (DEFAULT), unless the input's range is locked
// (fuzzylite's `lock-range: true`; FCL has LOCK : RANGE for outputs only), which clamps it first.
TEST(SpecialValues, LockRangeClampsInputsFarOutsideRange) {
    const std::string terms = "TERM a := GAUSS 2 1;\nTERM b := GAUSS 9 1;";
    {
        const CompiledEngine engine = one_input(terms);
        Workspace ws(engine);
        for (const double x : {1e6, 1e308, inf, -1e6, -inf}) EXPECT_EQ(run(engine, ws, x), 5.0) << x;
    }
    {
        model::Engine locked = one_input(terms).model();
        for (auto& v : locked.variables)
            if (v.name == "x") v.lock_range = true;
        const CompiledEngine engine = compile(locked);
        Workspace ws(engine);
        const double top = run(engine, ws, 10.0), bottom = run(engine, ws, 0.0);
        EXPECT_NE(top, 5.0);
        for (const double x : {1e6, 1e308, inf}) EXPECT_EQ(run(engine, ws, x), top) << x;
        for (const double x : {-1e6, -1e308, -inf}) EXPECT_EQ(run(engine, ws, x), bottom) << x;
        EXPECT_TRUE(std::isnan(run(engine, ws, nan_value)) || run(engine, ws, nan_value) == 5.0);
    }
}

// Denormals are ordinary numbers (no flush-to-zero): as inputs they behave like the nearby 0, and
// terms whose parameters are denormal still give degrees in [0, 1].
TEST(SpecialValues, DenormalsAreOrdinaryNumbers) {
    const CompiledEngine engine = tipper();
    Workspace ws(engine);
    for (const double food : {0.0, 3.0, 7.0})
        for (const double x : {denorm_min, -denorm_min, 1e-310, -1e-310}) {
            EXPECT_DOUBLE_EQ(tip(engine, ws, x, food), tip(engine, ws, 0.0, food)) << x << ", " << food;
            EXPECT_DOUBLE_EQ(tip(engine, ws, food, x), tip(engine, ws, food, 0.0)) << food << ", " << x;
        }
    for (const auto& [name, shape] : shapes())
        for (const double x : {denorm_min, -denorm_min, 1e-310}) {
            const double m = mu(shape, x), at_zero = mu(shape, 0.0);
            EXPECT_TRUE(m >= 0.0 && m <= 1.0) << name << " at " << x;
            if (!std::holds_alternative<model::Singleton>(shape) && !std::holds_alternative<model::Singletons>(shape)) {
                EXPECT_NEAR(m, at_zero, 1e-12) << name << " at " << x;
            }
        }
    // Denormal parameters: widths and spreads of 1e-310.
    const double d = 1e-310;
    EXPECT_EQ(mu(model::Triangle{0, d, 2 * d}, d), 1.0);
    EXPECT_NEAR(mu(model::Triangle{0, d, 2 * d}, d / 2), 0.5, 1e-3);
    EXPECT_EQ(mu(model::Points{{0, d}, {0, 1}}, d), 1.0);
    for (const auto& [name, shape] : std::vector<std::pair<std::string, model::Membership>>{
             {"gaussian", model::Gaussian{0, d}},
             {"bell", model::Bell{0, d, 2}},
             {"sigmoid", model::Sigmoid{0, d}},
             {"spike", model::Spike{0, d}},
             {"cosine", model::Cosine{0, d}},
             {"s", model::SShape{0, d}},
             {"pi", model::PiShape{0, d, 2 * d, 3 * d}}})
        for (const double x : {0.0, d / 2, d, -d, 1.0, -1.0, inf}) {
            const double m = mu(shape, x);
            EXPECT_TRUE(m >= 0.0 && m <= 1.0) << name << " at " << x << " gives " << m;
        }
    EXPECT_EQ(mu(model::Gaussian{0, d}, 0.0), 1.0);
    EXPECT_EQ(mu(model::Spike{0, d}, 0.0), 1.0);
    // The other end: a huge spread, where (x − mean)² and 2sd² both overflow.
    EXPECT_DOUBLE_EQ(mu(model::Gaussian{0, 1e200}, 1e200), std::exp(-0.5));
    EXPECT_EQ(mu(model::Gaussian{0, 1e200}, 1e300), 0.0);
}
