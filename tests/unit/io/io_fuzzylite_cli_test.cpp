// SPDX-License-Identifier: MIT
// fuzzylite itself as the oracle for the FLL reader and the FLL, FIS, JSON and fuzzylite-FCL
// writers: every fuzzylite corpus file is exported to FLL by the `fuzzylite` CLI, read by
// fuzzyc, written again in each format, and evaluated by `fuzzylite` on the file's .fld inputs;
// the outputs must be identical to fuzzylite's on the original. Needs no parser or evaluator
// of ours. Skipped when the CLI (Debian package `fuzzylite`) or the corpus is absent.
#include "support/files.hpp"

#include <fuzzy/io/fcl.hpp>
#include <fuzzy/io/fis.hpp>
#include <fuzzy/io/fll.hpp>
#include <fuzzy/io/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <string>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

bool have_fuzzylite() { return std::system("command -v fuzzylite > /dev/null 2>&1") == 0; }

using ::fuzzy::test::read_file;

/// Runs the fuzzylite CLI; returns its FLD output ("" when it failed).
std::string run_fuzzylite(const fs::path& engine, const std::string& format, const fs::path& data,
                          const fs::path& out) {
    fs::remove(out);
    const auto command = "fuzzylite -i '" + engine.string() + "' -if " + format + " -o '" + out.string() +
                         "' -of fld -d '" + data.string() + "' -decimals 9 > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0 || !fs::exists(out)) return {};
    return read_file(out);
}

std::string messages(const DiagnosticBag& bag) {
    std::string s;
    for (const auto& d : bag.diagnostics()) s += std::string(diag_name(d.id)) + ": " + d.message + "\n";
    return s;
}

TEST(FuzzyliteCli, EveryFormatWeWriteEvaluatesLikeTheOriginal) {
    if (!have_fuzzylite()) GTEST_SKIP() << "the fuzzylite CLI is not installed (apt-get install fuzzylite)";
    const fs::path corpus = fs::path(FUZZY_SHARED_DIR) / "corpus" / "fuzzylite";
    if (!fs::exists(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
    const auto dir = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzy_io_fuzzylite_cli");
    fs::create_directories(dir);
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(corpus))
        if (e.path().extension() == ".fcl") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::size_t fis_written = 0;
    for (const auto& path : files) {
        SCOPED_TRACE(path.string());
        auto data = path;
        data.replace_extension(".fld");
        if (!fs::exists(data)) continue;
        const auto stem = (dir / (path.parent_path().filename().string() + "_" + path.stem().string())).string();
        const auto expected = run_fuzzylite(path, "fcl", data, stem + ".expected.fld");
        ASSERT_FALSE(expected.empty());
        // fuzzylite's own FLL export, read by fuzzyc
        const auto fll_in = fs::path(stem + ".fuzzylite.fll");
        ASSERT_EQ(std::system(("fuzzylite -i '" + path.string() + "' -if fcl -o '" + fll_in.string() +
                               "' -of fll > /dev/null 2>&1")
                                  .c_str()),
                  0);
        SourceManager sources;
        DiagnosticBag bag;
        const auto engine = io::from_fll(sources.add(fll_in.string(), read_file(fll_in)), bag);
        ASSERT_TRUE(engine.has_value()) << messages(bag);

        auto check = [&](const std::string& what, const std::string& text, const std::string& format) {
            const fs::path file = stem + "." + what + "." + format;
            std::ofstream(file, std::ios::binary) << text;
            EXPECT_EQ(run_fuzzylite(file, format, data, stem + "." + what + ".fld"), expected) << what << ": " << file;
        };
        io::FclWriteOptions fcl;
        fcl.dialect = model::Dialect::fuzzylite;
        fcl.indent = 2;
        DiagnosticBag w1;
        const auto fcl_text = io::to_fcl(*engine, fcl, w1);
        ASSERT_FALSE(w1.has_errors()) << messages(w1);
        check("fcl", fcl_text, "fcl");
        DiagnosticBag w2;
        const auto fll_text = io::to_fll(*engine, w2);
        ASSERT_FALSE(w2.has_errors()) << messages(w2);
        check("fll", fll_text, "fll");
        DiagnosticBag w3;
        const auto via_json = io::from_json_text(io::to_json_text(*engine), w3);
        ASSERT_TRUE(via_json.has_value()) << messages(w3);
        check("json", io::to_fcl(*via_json, fcl, w3), "fcl");
        EXPECT_FALSE(w3.has_errors()) << messages(w3);
        DiagnosticBag w4;
        const auto fis_text = io::to_fis(*engine, w4);
        if (!w4.has_errors()) { // FIS cannot hold every engine; the refusals are tested elsewhere
            ++fis_written;
            check("fis", fis_text, "fis");
        }
    }
    EXPECT_GE(fis_written, 20u);
}

} // namespace
