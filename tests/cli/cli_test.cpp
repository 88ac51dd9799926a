// SPDX-License-Identifier: MIT
// End-to-end tests of the fuzzyc binary: exit codes, the explain golden output, SVG structure,
// and every subcommand on every corpus file without a crash.
#include "support/corpus.hpp"

#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/load.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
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

/// A fuzzyc process that keeps running: stdin is a pipe the test writes to, stdout and stderr go to
/// files the test polls.
class Running {
public:
    Running(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) : out_(out), err_(err) {
        std::signal(SIGPIPE, SIG_IGN); // a child that died must fail the test, not kill it
        int in[2];
        if (::pipe(in) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            ::dup2(in[0], 0);
            ::close(in[0]);
            ::close(in[1]);
            std::FILE* o = std::freopen(out.c_str(), "w", stdout);
            std::FILE* e = std::freopen(err.c_str(), "w", stderr);
            if (!o || !e) ::_exit(127);
            std::vector<char*> argv;
            std::string bin = FUZZYC_BIN;
            argv.push_back(bin.data());
            std::vector<std::string> copy = args;
            for (auto& a : copy) argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(bin.c_str(), argv.data());
            ::_exit(127);
        }
        ::close(in[0]);
        stdin_ = in[1];
    }
    ~Running() {
        close_stdin();
        if (pid_ > 0 && !waited_) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    void write(const std::string& text) const {
        if (stdin_ < 0) return;
        [[maybe_unused]] const auto written = ::write(stdin_, text.data(), text.size());
    }
    void close_stdin() {
        if (stdin_ >= 0) ::close(stdin_);
        stdin_ = -1;
    }
    void signal(int sig) const { ::kill(pid_, sig); }
    /// Waits for the process to end; its exit status, or 128 + signal.
    int wait() {
        int status = 0;
        ::waitpid(pid_, &status, 0);
        waited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    [[nodiscard]] std::string out() const { return read(out_); }
    [[nodiscard]] std::string err() const { return read(err_); }

private:
    static std::string read(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }
    fs::path out_, err_;
    pid_t pid_ = -1;
    int stdin_ = -1;
    bool waited_ = false;
};

/// Polls `text()` until it contains `what` (a generous deadline, never a timing assertion).
template <class Text>
bool eventually_contains(Text&& text, const std::string& what) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        if (text().find(what) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

/// A one-input engine whose output is the constant `value` (a weighted average of one singleton);
/// `broken` leaves a TERM without its value.
std::string constant_rules(int value, bool broken = false) {
    return "FUNCTION_BLOCK watched\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n"
           "FUZZIFY x RANGE := (0 .. 10); TERM all := (0, 1) (10, 1); END_FUZZIFY\n"
           "DEFUZZIFY y RANGE := (0 .. 10); TERM v := " +
           (broken ? std::string() : std::to_string(value)) +
           "; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY\n"
           "RULEBLOCK r RULE 1 : IF x IS all THEN y IS v; END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
}

/// Replaces a file the way editors save: write a new file, then rename it over the old one.
void save(const fs::path& path, const std::string& text) {
    const fs::path temp = path.string() + ".new";
    std::ofstream(temp, std::ios::binary) << text;
    fs::rename(temp, path);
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

// The project's own rule files are what users copy first: formatted, and (but for the tipper's
// deliberate coverage gap) free of lint warnings.
TEST(Cli, ProjectRuleFilesAreFormattedAndLintClean) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(std::filesystem::path(FUZZY_SOURCE_DIR) / "rules"))
        if (entry.path().extension() == ".fcl") files.push_back(entry.path());
    ASSERT_GE(files.size(), 8u);
    for (const auto& file : files) {
        SCOPED_TRACE(file.string());
        const RunResult fmt = fuzzyc("fmt --check '" + file.string() + "'");
        EXPECT_EQ(fmt.status, 0) << fmt.out;
        const std::string lint = file.filename() == "tipper.fcl" ? " -Wno-coverage-gap" : "";
        const RunResult check = fuzzyc("check --werror '" + file.string() + "'" + lint, true);
        EXPECT_EQ(check.status, 0) << check.out;
    }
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
    // Numbers are data (issue 2): the shortest text that reads back to the same double, padded to at
    // least 9 significant digits. The output's last digits belong to the engine, so it is compared
    // by value; its text must carry every digit (it reads back to the double it printed).
    const RunResult table = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=3 --set food=7");
    EXPECT_EQ(table.status, 0);
    const std::string prefix = "service food tip\n3.00000000 7.00000000 ";
    ASSERT_EQ(table.out.rfind(prefix, 0), 0u) << table.out;
    const std::string tip = table.out.substr(prefix.size(), table.out.size() - prefix.size() - 1);
    EXPECT_NEAR(std::stod(tip), 11.7015706806, 1e-9) << tip;
    EXPECT_GE(tip.size(), 10u) << tip; // 9 digits and the point at least
    const RunResult small = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=1e-5 --set food=100");
    EXPECT_EQ(small.out.rfind("service food tip\n1.00000000e-05 100.000000 ", 0), 0u) << small.out;
    const RunResult nan = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=nan --set food=1 --format csv");
    EXPECT_EQ(nan.out.rfind("service,food,tip\nnan,1.00000000,", 0), 0u) << nan.out;
    const RunResult json = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=3 --set food=7 --format json");
    EXPECT_EQ(json.out.rfind("{\"service\":3.0,\"food\":7.0,\"tip\":11.7015706806", 0), 0u) << json.out;
    const RunResult sampled = fuzzyc("eval " + source("rules/tipper.fcl") + " --set service=3 --set food=7 --resolution 100");
    ASSERT_EQ(sampled.out.rfind(prefix, 0), 0u) << sampled.out;
    EXPECT_NEAR(std::stod(sampled.out.substr(prefix.size())), 11.7021031208, 1e-9) << sampled.out;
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
    const auto files = fuzzy::test::corpus_files();
    if (files.empty()) GTEST_SKIP() << "shared corpus not found at " << fuzzy::test::corpus_dir();
    const fs::path table = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzyc_cli_corpus.txt");
    std::size_t surfaces = 0, single_input = 0;
    for (const fs::path& path : files) {
        SCOPED_TRACE(path.string());
        const std::string dialect = fuzzy::test::corpus_dialect(path);
        const std::string file = "'" + path.string() + "' --dialect " + dialect;
        // 0 or 1 (findings) are answers; anything else (a crash is 128 + signal) is a failure.
        const RunResult check = fuzzyc("check " + file);
        EXPECT_LE(check.status, 1);
        const RunResult plot = fuzzyc("plot " + file + " -o /dev/null");
        EXPECT_LE(plot.status, 1);
        const RunResult compile = fuzzyc("compile " + file);
        EXPECT_LE(compile.status, 1);

        // explain, surface and eval need values for the inputs: the middle of each input's range.
        fuzzy::SourceManager sources;
        fuzzy::DiagnosticBag bag;
        fuzzy::LoadOptions options;
        options.dialect = dialect == "jfuzzylogic" ? fuzzy::model::Dialect::jfuzzylogic : fuzzy::model::Dialect::fuzzylite;
        options.lint = false;
        const auto engine = fuzzy::load_file(path.string(), sources, bag, options);
        if (!engine) {
            // A file that cannot be evaluated gets a located error from each command, not a crash.
            for (const char* command : {"eval ", "explain ", "surface "}) {
                const RunResult run = fuzzyc(command + file + " --x a --y b --z c -o /dev/null", true);
                EXPECT_EQ(run.status, 1) << command << run.out;
                EXPECT_NE(run.out.find(": error: "), std::string::npos) << command << run.out;
            }
            continue;
        }
        const auto& model = engine->model();
        std::string sets, header, low, mid;
        for (std::size_t i = 0; i < engine->input_count(); ++i) {
            const auto [lo, hi] = fuzzy::display_range(model.variable(model.inputs[i]));
            sets += " --set " + engine->input_name(i) + "=" + std::to_string((lo + hi) / 2);
            header += (i ? " " : "") + engine->input_name(i);
            low += (i ? " " : "") + std::to_string(lo);
            mid += (i ? " " : "") + std::to_string((lo + hi) / 2);
        }
        const RunResult eval = fuzzyc("eval " + file + sets);
        EXPECT_EQ(eval.status, 0) << eval.out;
        EXPECT_EQ(count(eval.out, "\n"), 2u) << eval.out; // header and one row
        std::ofstream(table) << header << "\n" << low << "\n" << mid << "\n";
        const RunResult rows = fuzzyc("eval " + file + " --data '" + table.string() + "' --format csv", true);
        if (engine->input_count() > 0) {
            EXPECT_EQ(rows.status, 0) << rows.out;
            EXPECT_EQ(count(rows.out, "\n"), 3u) << rows.out;
        } else {
            // No input, so no column to name: the table is refused with its file named.
            EXPECT_EQ(rows.status, 1) << rows.out;
            EXPECT_NE(rows.out.find(": error: the table is empty"), std::string::npos) << rows.out;
        }
        const RunResult explain = fuzzyc("explain " + file + sets);
        EXPECT_EQ(explain.status, 0) << explain.out;
        EXPECT_NE(explain.out.find("\noutputs\n"), std::string::npos) << explain.out;
        const RunResult json = fuzzyc("explain " + file + sets + " --format json");
        EXPECT_EQ(json.status, 0) << json.out;
        if (engine->input_count() >= 2 && engine->output_count() >= 1) {
            ++surfaces;
            const std::string axes = " --x " + engine->input_name(0) + " --y " + engine->input_name(1) + " --z " +
                                     engine->output_name(0) + " --grid 4";
            const RunResult csv = fuzzyc("surface " + file + axes + " --format csv");
            EXPECT_EQ(csv.status, 0) << csv.out;
            EXPECT_EQ(count(csv.out, "\n"), 1u + 16u) << csv.out;
            const RunResult svg = fuzzyc("surface " + file + axes + " -o /dev/null");
            EXPECT_EQ(svg.status, 0);
        } else {
            // One input, or no output: a usage error that says why, not a crash or an empty picture.
            ++single_input;
            const std::string x = engine->input_count() ? engine->input_name(0) : "x";
            const std::string z = engine->output_count() ? engine->output_name(0) : "z";
            const RunResult run = fuzzyc("surface " + file + " --x " + x + " --y " + x + " --z " + z + " -o /dev/null", true);
            EXPECT_EQ(run.status, 2) << run.out;
            const char* why = engine->input_count() < 2 ? "error: a surface needs two inputs, but "
                                                        : "error: a surface draws an output, but ";
            EXPECT_NE(run.out.find(why), std::string::npos) << run.out;
        }
    }
    fs::remove(table);
    EXPECT_EQ(files.size(), 103u);
    EXPECT_GT(surfaces, 50u);
    RecordProperty("single_input_files", static_cast<int>(single_input));
}

TEST(Cli, EvalWatchReloadsAndKeepsTheLastGoodRules) {
    const fs::path dir = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzyc_watch");
    fs::create_directories(dir);
    const fs::path rules = dir / "watched.fcl";
    std::ofstream(rules) << constant_rules(1);
    Running run({"eval", rules.string(), "--watch", "--data", "-"}, dir / "out.txt", dir / "err.txt");
    auto out = [&] { return run.out(); };
    auto err = [&] { return run.err(); };
    run.write("x\n5\n");
    EXPECT_TRUE(eventually_contains(out, "x y\n5.00000000 1.00000000\n")) << run.out();

    // A broken save: its diagnostics on stderr, and the rows still get the last good rules.
    save(rules, constant_rules(2, true));
    EXPECT_TRUE(eventually_contains(err, "still running the last good rules")) << run.err();
    EXPECT_NE(run.err().find("watched.fcl:5:"), std::string::npos) << run.err(); // located on the bad TERM
    EXPECT_NE(run.err().find(": error: "), std::string::npos) << run.err();
    run.write("6\n");
    EXPECT_TRUE(eventually_contains(out, "6.00000000 1.00000000\n")) << run.out();

    // The fix: reloaded, and the next row gets the new rules.
    save(rules, constant_rules(2));
    EXPECT_TRUE(eventually_contains(err, "fuzzyc: reloaded '")) << run.err();
    run.write("7\n");
    EXPECT_TRUE(eventually_contains(out, "7.00000000 2.00000000\n")) << run.out();
    run.close_stdin();
    EXPECT_EQ(run.wait(), 0);
    EXPECT_EQ(run.out(), "x y\n5.00000000 1.00000000\n6.00000000 1.00000000\n7.00000000 2.00000000\n");
    fs::remove_all(dir);
}

TEST(Cli, EvalWatchReevaluatesTheSetValuesAfterEachReload) {
    const fs::path dir = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzyc_watch_set");
    fs::create_directories(dir);
    const fs::path rules = dir / "watched.fcl";
    std::ofstream(rules) << constant_rules(3);
    Running run({"eval", rules.string(), "--watch", "--set", "x=4", "--format", "csv"}, dir / "out.txt", dir / "err.txt");
    auto out = [&] { return run.out(); };
    auto err = [&] { return run.err(); };
    EXPECT_TRUE(eventually_contains(out, "x,y\n4.00000000,3.00000000\n")) << run.out();
    save(rules, constant_rules(3, true));
    EXPECT_TRUE(eventually_contains(err, "still running the last good rules")) << run.err();
    save(rules, constant_rules(4));
    EXPECT_TRUE(eventually_contains(out, "4.00000000,4.00000000\n")) << run.out();
    run.signal(SIGTERM);
    EXPECT_EQ(run.wait(), 0);
    // one row at the start and one after the good reload; none for the broken save
    EXPECT_EQ(run.out(), "x,y\n4.00000000,3.00000000\n4.00000000,4.00000000\n");
    fs::remove_all(dir);
}

TEST(Cli, BenchVsFuzzyliteRefusesAModelFllCannotExpress) {
    // pitch.fcl sums two blocks' outputs with a Linear term of a Mamdani output: FLL has no such
    // term, so fuzzylite would run a different engine; bench must say so instead of comparing.
    const auto run = fuzzyc("bench " + source("rules/auv/pitch.fcl") + " --vs-fuzzylite --seconds 0.01", true);
    EXPECT_NE(run.status, 0) << run.out;
    if (run.out.find("without libfuzzylite-dev") != std::string::npos)
        GTEST_SKIP() << "fuzzyc was built without libfuzzylite-dev";
    EXPECT_NE(run.out.find("[not-expressible]"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("cannot be written as FLL, so fuzzylite cannot run it"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find("speedup"), std::string::npos) << run.out;
}
