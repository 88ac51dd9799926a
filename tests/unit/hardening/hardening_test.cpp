// SPDX-License-Identifier: MIT
// Hostile input: every fuzzer crasher kept in tests/fuzz/regressions/, and evaluation with NaN, ±inf,
// values far outside RANGE and denormals, whose results are defined (docs/reliability.md).
#include <fuzzy/fuzzy.hpp>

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

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

constexpr double inf = std::numeric_limits<double>::infinity();
const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double specials[] = {0.0,  -0.0, 1e308, -1e308, 1e-310, -1e-310, std::numeric_limits<double>::denorm_min(),
                           inf,  -inf, nan_value, 1e6, -1e6};

// Loads `text` in every dialect and evaluates whatever loads on the special values.
void load_and_poke(const std::string& text, const std::string& name) {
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
        Workspace ws(*engine);
        std::vector<double> in(engine->input_count()), out(engine->output_count());
        for (const double x : specials) {
            std::fill(in.begin(), in.end(), x);
            evaluate(*engine, in, out, ws);
        }
    }
}

} // namespace

TEST(Hardening, FuzzerRegressionsNeverCrash) {
    const fs::path dir = fs::path(FUZZY_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
    std::size_t count = 0;
    if (fs::exists(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') {
                load_and_poke(read_text(entry.path()), entry.path().filename().string());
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
