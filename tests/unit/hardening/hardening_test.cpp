// SPDX-License-Identifier: MIT
// Hostile input: every fuzzer crasher kept in tests/fuzz/regressions/ (read as FCL, FLL, FIS and JSON), and evaluation with NaN, ±inf,
// values far outside RANGE and denormals, whose results are defined (docs/reliability.md).
#include "support/files.hpp"

#include <fuzzy/fuzzy.hpp>
#include <fuzzy/io/load_any.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

using ::fuzzy::test::read_file;

constexpr double inf = std::numeric_limits<double>::infinity();
const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double specials[] = {0.0,  -0.0, 1e308, -1e308, 1e-310, -1e-310, std::numeric_limits<double>::denorm_min(),
                           inf,  -inf, nan_value, 1e6, -1e6};

void poke(const CompiledEngine& engine) {
    Workspace ws(engine);
    std::vector<double> in(engine.input_count()), out(engine.output_count());
    for (const double x : specials) {
        std::fill(in.begin(), in.end(), x);
        evaluate(engine, in, out, ws);
    }
}

// Loads `text` in every FCL dialect and as FLL, FIS and JSON, and evaluates whatever loads on the
// special values.
void load_and_poke(const std::string& text, const std::string& name) {
    for (const auto format : {io::Format::fll, io::Format::fis, io::Format::json}) {
        SourceManager sources;
        DiagnosticBag diags;
        const auto library = io::load_any(sources.add(name, text), diags, format);
        std::ostringstream rendered;
        render_text(rendered, diags.diagnostics(), sources);
        (void)render_json(diags.diagnostics(), sources);
        if (!library) {
            EXPECT_TRUE(diags.has_errors()) << name << " as " << io::format_name(format)
                                            << ": failed to load without an error diagnostic";
            continue;
        }
        for (const auto& model : library->engines) poke(compile(model));
    }
    for (const auto dialect : {model::Dialect::iec, model::Dialect::jfuzzylogic, model::Dialect::fuzzylite}) {
        SourceManager sources;
        DiagnosticBag diags;
        LoadOptions options;
        options.dialect = dialect;
        auto engine = load_string(text, name, sources, diags, options);
        std::ostringstream rendered;
        render_text(rendered, diags.diagnostics(), sources);
        (void)render_json(diags.diagnostics(), sources);
        if (!engine) {
            EXPECT_TRUE(diags.has_errors()) << name << ": failed to load without an error diagnostic";
            continue;
        }
        poke(*engine);
    }
}

// Strict UTF-8 (RFC 3629): no overlong forms, no UTF-16 surrogates, nothing past U+10FFFF.
bool valid_utf8(const std::string& s) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const auto* end = p + s.size();
    while (p < end) {
        const unsigned c = *p;
        std::size_t n = 0;
        unsigned lo = 0x80, hi = 0xBF; // the second byte's range
        if (c < 0x80) n = 1;
        else if (c >= 0xC2 && c <= 0xDF) n = 2;
        else if (c >= 0xE0 && c <= 0xEF) n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        else if (c >= 0xF0 && c <= 0xF4) n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        else return false;
        if (static_cast<std::size_t>(end - p) < n) return false;
        for (std::size_t i = 1; i < n; ++i) {
            const unsigned b = p[i];
            if (i == 1 ? (b < lo || b > hi) : (b & 0xC0) != 0x80) return false;
        }
        p += n;
    }
    return true;
}

} // namespace

TEST(Hardening, FuzzerRegressionsNeverCrash) {
    const fs::path dir = fs::path(FUZZY_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
    std::size_t count = 0;
    if (fs::exists(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') {
                load_and_poke(read_file(entry.path()), entry.path().filename().string());
                ++count;
            }
    SUCCEED() << count << " regression inputs";
}

TEST(Hardening, DegenerateTextsAreDiagnosed) {
    const std::vector<std::string> texts = {
        "",
        "FUNCTION_BLOCK",
        "FUNCTION_BLOCK x END_FUNCTION_BLOCK",
        std::string(1000, '('),
        std::string("FUNCTION_BLOCK f\0VAR_INPUT", 26),
        "FUNCTION_BLOCK f VAR_INPUT x : REAL; END_VAR FUZZIFY x TERM a := (1e999, 1) (-1e999, 0); END_FUZZIFY "
        "END_FUNCTION_BLOCK",
        "(* unterminated comment",
    };
    for (std::size_t i = 0; i < texts.size(); ++i) load_and_poke(texts[i], "degenerate_" + std::to_string(i) + ".fcl");
}

TEST(Hardening, TipperSpecialValuesGiveDefinedResults) {
    const CompiledEngine engine = load_or_throw(std::string(FUZZY_SOURCE_DIR) + "/rules/tipper.fcl");
    Workspace ws(engine);
    double out[1];
    for (const double service : specials)
        for (const double food : specials) {
            const double in[] = {service, food};
            evaluate(engine, in, out, ws);
            // Either the DEFAULT (0: nothing fired) or a centroid inside the output RANGE (0 .. 30).
            EXPECT_TRUE(out[0] >= 0.0 && out[0] <= 30.0) << "service " << service << " food " << food << " -> " << out[0];
        }
}

namespace {

std::string one_rule_engine(const std::string& condition, const std::string& x_terms = "TERM low := (0, 1) (1, 0);") {
    return "FUNCTION_BLOCK f\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n"
           "FUZZIFY x RANGE := (0 .. 1); " + x_terms + " END_FUZZIFY\n"
           "DEFUZZIFY y RANGE := (0 .. 2); TERM a := 1; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY\n"
           "RULEBLOCK r\nRULE 1 : IF " + condition + " THEN y IS a;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
}

std::string repeat(const std::string& s, int n) {
    std::string out;
    out.reserve(s.size() * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

} // namespace

// Nesting that would overflow the stack of a naive recursive parser or checker must end as a
// diagnostic (or a correct engine), never as a crash.
TEST(Hardening, DeepNestingDoesNotOverflowTheStack) {
    for (const int depth : {100, 10'000, 200'000}) {
        load_and_poke(one_rule_engine(repeat("(", depth) + "x IS low" + repeat(")", depth)), "parens.fcl");
        load_and_poke(one_rule_engine(repeat("NOT ", depth) + "x IS low"), "nots.fcl");
        load_and_poke(one_rule_engine("x IS " + repeat("very ", depth) + "low"), "hedges.fcl");
    }
}

TEST(Hardening, LongChainsAndManyTermsLoadOrAreDiagnosed) {
    load_and_poke(one_rule_engine("x IS low" + repeat(" AND x IS low", 100'000)), "and_chain.fcl");
    load_and_poke(one_rule_engine("x IS low" + repeat(" OR x IS low AND x IS low", 50'000)), "mixed_chain.fcl");
    std::string terms;
    for (int i = 0; i < 20'000; ++i) {
        terms += "TERM t";
        terms += std::to_string(i);
        terms += " := (0, 1) (1, 0);\n"; // one per line: see docs/reliability.md on very long lines
    }
    load_and_poke(one_rule_engine("x IS t0", terms), "many_terms.fcl");
    std::string points = "TERM low := ";
    for (int i = 0; i < 200'000; ++i) {
        points += "(";
        points += std::to_string(i);
        points += i % 2 == 0 ? ", 0) " : ", 1) ";
    }
    load_and_poke(one_rule_engine("x IS low", points + ";"), "many_points.fcl");
}

// A file may hold any bytes. Diagnostics quote the offending character, and what they quote must
// itself be UTF-8: the JSON renderer (`fuzzyc check --format json`) threw on a surrogate code point
// (ED BA 80, found by the fuzzer) that the text preparation had taken for a character.
TEST(Hardening, InvalidUtf8AnywhereGivesUtf8Diagnostics) {
    const std::string base = read_file(std::string(FUZZY_SOURCE_DIR) + "/rules/tipper.fcl");
    const std::vector<std::string> bad = {"\xBA", "\xED\xBA\x80", "\xC0\xBA", "\xF4\x90\x80\x80", "\xE2\x82",
                                          "\xF8\x88\x80\x80\x80"};
    std::size_t diagnosed = 0;
    for (const auto& bytes : bad)
        for (std::size_t at = 0; at <= base.size(); at += 7) {
            std::string text = base;
            text.insert(at, bytes);
            SourceManager sources;
            DiagnosticBag diags;
            (void)load_string(text, "bad.fcl", sources, diags, LoadOptions{});
            if (diags.has_errors()) ++diagnosed; // inside a comment the bytes are no error
            for (const auto& d : diags.diagnostics())
                ASSERT_TRUE(valid_utf8(d.message)) << "at " << at << ": " << d.message;
            std::string json;
            ASSERT_NO_THROW(json = render_json(diags.diagnostics(), sources)) << "at " << at;
            EXPECT_TRUE(valid_utf8(json)) << "at " << at;
        }
    EXPECT_GT(diagnosed, 300u); // of 6 x 143 insertions, most outside the comments
}
