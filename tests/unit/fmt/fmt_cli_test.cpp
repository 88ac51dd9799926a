// SPDX-License-Identifier: MIT
// `fuzzyc fmt` from the command line: stdout, --check (diff, exit 1), --write, errors.
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const char* const messy = "function_block f\nvar_input x:real; end_var\nvar_output y : real; END_VAR\n"
                          "fuzzify x term a := (0,1) (1,0); end_fuzzify\n"
                          "defuzzify y term b := 1; end_defuzzify\n"
                          "ruleblock r rule 1 : if x is a then y is b; end_ruleblock\nend_function_block\n";

fs::path dir() {
    // One folder per process: ctest runs the tests of this file in parallel processes.
    const auto d = fs::temp_directory_path() / ("fuzzy_fmt_cli_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

int run(const std::string& args, const fs::path& out) {
    const std::string command = std::string("'") + FUZZYC_PATH + "' " + args + " > '" + out.string() + "' 2> '" +
                                (dir() / "stderr.txt").string() + "'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using ::fuzzy::test::read_file;

void spit(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

} // namespace

TEST(FmtCli, CheckWriteAndStdout) {
    const auto file = dir() / "messy.fcl";
    const auto out = dir() / "out.txt";
    spit(file, messy);

    ASSERT_EQ(run("fmt '" + file.string() + "'", out), 0);
    const std::string formatted = read_file(out);
    EXPECT_NE(formatted.find("RULE 1 : IF x IS a THEN y IS b;"), std::string::npos) << formatted;
    EXPECT_EQ(read_file(file), messy) << "without --write the file is untouched";

    EXPECT_EQ(run("fmt --check '" + file.string() + "'", out), 1);
    const std::string diff = read_file(out);
    EXPECT_NE(diff.find("--- " + file.string() + "\n"), std::string::npos) << diff;
    EXPECT_NE(diff.find("+++ " + file.string() + " (formatted)\n"), std::string::npos) << diff;
    EXPECT_NE(diff.find("\n@@ -1,"), std::string::npos) << diff;
    EXPECT_NE(diff.find("\n-function_block f\n"), std::string::npos) << diff;
    EXPECT_NE(diff.find("\n+FUNCTION_BLOCK f\n"), std::string::npos) << diff;

    ASSERT_EQ(run("fmt --write '" + file.string() + "'", out), 0);
    EXPECT_EQ(read_file(file), formatted);
    EXPECT_EQ(run("fmt --check '" + file.string() + "'", out), 0);
    EXPECT_EQ(read_file(out), "");
}

TEST(FmtCli, Errors) {
    const auto out = dir() / "out.txt";
    EXPECT_EQ(run("fmt '" + (dir() / "no-such-file.fcl").string() + "'", out), 3);
    const auto bad = dir() / "bad.fcl";
    spit(bad, "FUNCTION_BLOCK f\nFUZZIFY x TERM a := (0,1; END_FUZZIFY\nEND_FUNCTION_BLOCK\n");
    EXPECT_EQ(run("fmt '" + bad.string() + "'", out), 1);
    EXPECT_NE(read_file(dir() / "stderr.txt").find("error"), std::string::npos);
    EXPECT_EQ(run("fmt --help", out), 0);
    EXPECT_NE(read_file(out).find("Example"), std::string::npos);
}

TEST(FmtCli, OtherFormatsBecomeCanonicalFclOnStdout) {
    const auto out = dir() / "out.txt";
    const fs::path cases = fs::path(FUZZY_SOURCE_DIR) / "tests" / "golden" / "check" / "cases";
    for (const char* name : {"model-lints.fll", "model-lints.json", "model-lints.fis"}) {
        SCOPED_TRACE(name);
        const fs::path model = cases / name;
        const std::string before = read_file(model);
        ASSERT_EQ(run("fmt '" + model.string() + "'", out), 0) << read_file(dir() / "stderr.txt");
        // The FCL is what fmt itself gives for it, and computes what the model computes.
        const auto fcl = dir() / "as.fcl";
        spit(fcl, read_file(out));
        EXPECT_EQ(run("fmt --check '" + fcl.string() + "'", out), 0) << read_file(out);
        // In place or as a check, the file's format would change: refused, the file untouched.
        EXPECT_EQ(run("fmt --write '" + model.string() + "'", out), 2);
        EXPECT_NE(read_file(dir() / "stderr.txt").find("not FCL: --write would replace it with FCL"), std::string::npos)
            << read_file(dir() / "stderr.txt");
        EXPECT_EQ(run("fmt --check '" + model.string() + "'", out), 2);
        EXPECT_EQ(read_file(model), before);
    }
    // --from reads a file whatever its extension.
    const auto renamed = dir() / "engine.txt";
    spit(renamed, read_file(cases / "model-lints.fll"));
    EXPECT_EQ(run("fmt --from fll '" + renamed.string() + "'", out), 0) << read_file(dir() / "stderr.txt");
    EXPECT_NE(read_file(out).find("FUNCTION_BLOCK heater"), std::string::npos);
}
