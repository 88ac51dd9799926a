// SPDX-License-Identifier: MIT
// End-to-end tests of the fuzzyc binary: exit codes, the explain golden output, SVG structure,
// and every subcommand on every corpus file without a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct RunResult {
    int status = -1;
    std::string out;
};

/// Runs fuzzyc with a shell argument string; stdout is captured, stderr to `err_file` or merged.
RunResult fuzzyc(const std::string& args, bool merge_stderr = false) {
    const std::string command = std::string("'") + FUZZYC_BIN + "' " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
    RunResult run;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return run;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return run;
}

std::string source(const std::string& relative) { return std::string("'") + FUZZY_SOURCE_DIR + "/" + relative + "'"; }

/// A small well-formedness check: every tag closes in order, attributes are quoted.
bool well_formed_xml(const std::string& text, std::string& why) {
    std::vector<std::string> stack;
    std::size_t i = 0;
    while ((i = text.find('<', i)) != std::string::npos) {
        const std::size_t end = text.find('>', i);
        if (end == std::string::npos) return why = "unterminated tag", false;
        std::string tag = text.substr(i + 1, end - i - 1);
        i = end + 1;
        if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
        if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return why = "unbalanced quotes in <" + tag + ">", false;
        if (tag[0] == '/') {
            const std::string name = tag.substr(1);
            if (stack.empty() || stack.back() != name) return why = "mismatched </" + name + ">", false;
            stack.pop_back();
        } else if (tag.back() != '/') {
            stack.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
        }
    }
    if (!stack.empty()) return why = "unclosed <" + stack.back() + ">", false;
    return true;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
    return n;
}

} // namespace

TEST(Cli, ExitCodes) {
    EXPECT_EQ(fuzzyc("check " + source("rules/tipper.fcl")).status, 0);
    EXPECT_EQ(fuzzyc("check " + source("rules/tipper.fcl") + " --werror").status, 1); // its coverage gap
    EXPECT_EQ(fuzzyc("check " + source("rules/tipper.fcl") + " -Wno-coverage-gap --werror").status, 0);
    EXPECT_EQ(fuzzyc("check /nonexistent/file.fcl").status, 3);
    EXPECT_EQ(fuzzyc("check").status, 2);
    EXPECT_EQ(fuzzyc("eval " + source("rules/tipper.fcl") + " --set nosuch=1").status, 2);
    EXPECT_EQ(fuzzyc("frobnicate").status, 2);
}

TEST(Cli, CheckReportsLocatedErrors) {
    const fs::path bad = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzyc_cli_bad.fcl");
    std::ofstream(bad) << "FUNCTION_BLOCK t\nVAR_INPUT depth : REAL; END_VAR\nVAR_OUTPUT pitch : REAL; END_VAR\n"
                          "FUZZIFY depth RANGE := (0 .. 100); TERM surface := (0, 1) (20, 0); END_FUZZIFY\n"
                          "DEFUZZIFY pitch RANGE := (-30 .. 30); TERM up := (0, 0) (30, 1); METHOD : COG; END_DEFUZZIFY\n"
                          "RULEBLOCK r\n  RULE 1 : IF depth IS surfac THEN pitch IS up;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    const RunResult run = fuzzyc("check '" + bad.string() + "'", true);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.out.find("fuzzyc_cli_bad.fcl:7:24: error: unknown term 'surfac' for variable 'depth' [unknown-term]"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("did you mean 'surface'?"), std::string::npos) << run.out;
    const RunResult json = fuzzyc("check '" + bad.string() + "' --format json");
    EXPECT_NE(json.out.find("\"code\": \"unknown-term\""), std::string::npos) << json.out;
    fs::remove(bad);
}

TEST(Cli, EvalFormats) {
    const RunResult table = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=3 --set food=7");
    EXPECT_EQ(table.status, 0);
    EXPECT_EQ(table.out, "service food tip\n3 7 11.7015706806\n");
    const RunResult json = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=3 --set food=7 --format json");
    EXPECT_EQ(json.out.rfind("{\"service\":3.0,\"food\":7.0,\"tip\":11.7015706806", 0), 0u) << json.out;
    const RunResult sampled = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=3 --set food=7 --resolution 100");
    EXPECT_EQ(sampled.out, "service food tip\n3 7 11.7021031208\n");
}

TEST(Cli, ExplainGolden) {
    const RunResult run = fuzzyc("explain " + source("rules/tipper.fcl") + " --set service=3 --set food=7 --samples 5");
    ASSERT_EQ(run.status, 0);
    const fs::path golden = fs::path(FUZZY_TEST_DIR) / "explain_tipper.expected";
    if (std::getenv("FUZZY_UPDATE_GOLDEN")) std::ofstream(golden) << run.out;
    std::ifstream in(golden);
    std::stringstream expected;
    expected << in.rdbuf();
    // The first line names the file by the path it was given; compare from the second line.
    EXPECT_EQ(run.out.substr(run.out.find('\n')), expected.str().substr(expected.str().find('\n')));
    const RunResult json = fuzzyc("explain " + source("rules/tipper.fcl") + " --set service=3 --set food=7 --format json");
    EXPECT_NE(json.out.find("\"degree\": 0.25"), std::string::npos) << json.out;
}

TEST(Cli, PlotWritesWellFormedSvg) {
    const fs::path out = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzyc_cli_plot.svg");
    ASSERT_EQ(fuzzyc("plot " + source("rules/auv/pitch_paper.fcl") + " --set theta_e=4 --set q=-1 -o '" + out.string() + "'").status, 0);
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    std::string why;
    EXPECT_TRUE(well_formed_xml(text.str(), why)) << why;
    EXPECT_EQ(count(text.str(), "<g class=\"panel\">"), 3u);                     // theta_e, q, delta
    EXPECT_EQ(count(text.str(), "class=\"series\""), 7u + 3u + 7u + 1u);         // every term + aggregated
    EXPECT_EQ(count(text.str(), "class=\"area\""), 1u);                          // the shaded output set
    EXPECT_EQ(count(text.str(), "class=\"marker\""), 3u);                        // 2 inputs + the value
    fs::remove(out);
}

TEST(Cli, SurfaceWritesColourMapWithContoursAndColourBar) {
    const fs::path out = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzyc_cli_surface.svg");
    ASSERT_EQ(fuzzyc("surface " + source("rules/tipper.fcl") + " --x service --y food --z tip --grid 20 -o '" +
                     out.string() + "'")
                  .status,
              0);
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    std::string why;
    EXPECT_TRUE(well_formed_xml(text.str(), why)) << why;
    EXPECT_EQ(count(text.str(), "<rect x="), 20u * 20u + 100u + 2u); // cells, colour-bar steps, frames
    EXPECT_GT(count(text.str(), "class=\"contour\""), 0u);
    EXPECT_EQ(count(text.str(), "class=\"colorbar\""), 1u);
    const RunResult csv = fuzzyc("surface " + source("rules/tipper.fcl") + " --x service --y food --z tip --grid 3 --format csv");
    EXPECT_EQ(count(csv.out, "\n"), 1u + 9u);
    fs::remove(out);
}

TEST(Cli, EverySubcommandOnEveryCorpusFile) {
    const fs::path corpus = fs::path(FUZZY_SHARED_DIR) / "corpus";
    if (!fs::exists(corpus)) GTEST_SKIP() << "shared corpus not found at " << corpus;
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
        if (entry.path().extension() != ".fcl") continue;
        ++files;
        const std::string dialect = entry.path().string().find("/jfuzzylogic/") != std::string::npos ? "jfuzzylogic" : "fuzzylite";
        const std::string file = "'" + entry.path().string() + "' --dialect " + dialect;
        // 0 or 1 (findings) are answers; anything else (a crash is 128 + signal) is a failure.
        const RunResult check = fuzzyc("check " + file);
        EXPECT_LE(check.status, 1) << entry.path();
        const RunResult plot = fuzzyc("plot " + file + " -o /dev/null");
        EXPECT_LE(plot.status, 1) << entry.path();
        const RunResult compile = fuzzyc("compile " + file);
        EXPECT_LE(compile.status, 1) << entry.path();
    }
    EXPECT_EQ(files, 103u);
}
