// SPDX-License-Identifier: MIT
// `fuzzyc convert` end to end: formats, exit codes, and nothing written on refusal.
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <string>

namespace fs = std::filesystem;

namespace {

const char* tiny_fis = R"([System]
Name='tiny'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=2
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='temp'
Range=[0 40]
NumMFs=2
MF1='cold':'trapmf',[0 0 10 20]
MF2='hot':'gaussmf',[5 30]

[Output1]
Name='fan'
Range=[0 100]
NumMFs=2
MF1='slow':'trimf',[0 0 50]
MF2='fast':'trimf',[50 100 100]

[Rules]
1, 1 (1) : 1
2.2, 2 (0.5) : 1
)";

fs::path dir() {
    const auto d = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzy_io_convert_cli");
    fs::create_directories(d);
    return d;
}

int run(const std::string& args) {
    const std::string command = std::string("'") + FUZZYC_PATH + "' " + args + " > /dev/null 2> '" +
                                (dir() / "stderr.txt").string() + "'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using ::fuzzy::test::read_file;

fs::path tiny() {
    const auto p = dir() / "tiny.fis";
    std::ofstream(p) << tiny_fis;
    return p;
}

TEST(ConvertCli, EveryTargetFromFis) {
    const auto in = tiny();
    for (const std::string to : {"json", "fll", "fis", "fcl"}) {
        const auto out = dir() / ("tiny.out." + to);
        fs::remove(out);
        EXPECT_EQ(run("convert '" + in.string() + "' --to " + to + " -o '" + out.string() + "'"), 0)
            << read_file(dir() / "stderr.txt");
        EXPECT_TRUE(fs::exists(out)) << to;
    }
    EXPECT_NE(read_file(dir() / "tiny.out.fcl").find("RULE 2 : IF temp IS very hot THEN fan IS fast WITH 0.5;"),
              std::string::npos)
        << read_file(dir() / "tiny.out.fcl");
    // and back from JSON to FIS gives the same file as FIS to FIS
    const auto again = dir() / "again.fis";
    EXPECT_EQ(run("convert '" + (dir() / "tiny.out.json").string() + "' --to fis -o '" + again.string() + "'"), 0);
    EXPECT_EQ(read_file(again), read_file(dir() / "tiny.out.fis"));
}

TEST(ConvertCli, FromOverridesTheExtension) {
    const auto in = dir() / "tiny.txt";
    std::ofstream(in) << tiny_fis;
    EXPECT_EQ(run("convert '" + in.string() + "' --from fis --to json"), 0) << read_file(dir() / "stderr.txt");
}

TEST(ConvertCli, RefusalWritesNothingAndExits1) {
    const auto out = dir() / "refused.fcl";
    fs::remove(out);
    // jFuzzyLogic has no 'very' hedge
    EXPECT_EQ(run("convert '" + tiny().string() + "' --to fcl --dialect jfuzzylogic -o '" + out.string() + "'"), 1);
    EXPECT_FALSE(fs::exists(out));
    const auto err = read_file(dir() / "stderr.txt");
    EXPECT_NE(err.find("[not-expressible]"), std::string::npos) << err;
    EXPECT_NE(err.find("tiny.fis:"), std::string::npos) << err; // located in the input
}

TEST(ConvertCli, ExitCodes) {
    EXPECT_EQ(run("convert '" + (dir() / "missing.fis").string() + "' --to json"), 3);
    EXPECT_EQ(run("convert '" + tiny().string() + "' --to xml"), 2);
    EXPECT_EQ(run("convert '" + tiny().string() + "' --to json -o '" + (dir() / "no/such/dir/x.json").string() + "'"), 3);
    const auto bad = dir() / "bad.fis";
    std::ofstream(bad) << "[System]\nName='x'\nNumInputs=1\nNumOutputs=1\n";
    EXPECT_EQ(run("convert '" + bad.string() + "' --to json"), 1);
    EXPECT_EQ(run("convert --help"), 0);
}

} // namespace
