// SPDX-License-Identifier: MIT
// Round trips that evaluate: a model written to each format and read back computes the same
// outputs; every corpus file converts; and, when Debian's `fuzzylite` CLI is installed, every
// fuzzylite corpus file written with `--dialect fuzzylite` loads there and agrees with fuzzyc.
#include "support/corpus.hpp"
#include "sample_engines.hpp"

#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/workspace.hpp>
#include <fuzzy/io/fcl.hpp>
#include <fuzzy/io/fis.hpp>
#include <fuzzy/io/fll.hpp>
#include <fuzzy/io/json.hpp>
#include <fuzzy/io/load_any.hpp>
#include <fuzzy/load.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <unistd.h>
#include <string>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

using Rows = std::vector<std::vector<double>>;

std::string messages(const DiagnosticBag& bag, const SourceManager& sources) {
    std::ostringstream out;
    render_text(out, bag.diagnostics(), sources);
    return out.str();
}

/// Random inputs inside each input's range (or its terms' span when the range is open).
Rows random_inputs(const model::Engine& e, std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    Rows rows(n);
    for (const auto id : e.inputs) {
        const auto& v = e.variable(id);
        double lo = v.range_low, hi = v.range_high;
        if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -10, hi = 10;
        std::uniform_real_distribution<double> d(lo, hi);
        for (auto& r : rows) r.push_back(d(rng));
    }
    return rows;
}

Rows evaluate_all(const model::Engine& e, const Rows& inputs, std::uint32_t resolution = 0) {
    CompileOptions options;
    options.resolution = resolution;
    const auto engine = compile(e, options);
    Workspace ws{engine};
    Rows out;
    for (const auto& in : inputs) {
        std::vector<double> o(engine.output_count());
        evaluate(engine, in, o, ws);
        out.push_back(std::move(o));
    }
    return out;
}

bool close(double a, double b, double tol) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::fabs(a - b) <= tol * std::max(1.0, std::fabs(a));
}

/// How many values differ beyond `tol`; the first is described in `first`.
std::size_t differences(const Rows& a, const Rows& b, double tol, std::string& first) {
    std::size_t n = 0;
    for (std::size_t r = 0; r < a.size() && r < b.size(); ++r)
        for (std::size_t c = 0; c < a[r].size() && c < b[r].size(); ++c)
            if (!close(a[r][c], b[r][c], tol)) {
                if (n++ == 0) first = "row " + std::to_string(r) + " output " + std::to_string(c) + ": " +
                                      std::to_string(a[r][c]) + " vs " + std::to_string(b[r][c]);
            }
    return n;
}

/// Writes `e` in one format and reads it back; nullopt when the format refuses it (errors in
/// `refused`) — a reader failure on a writer's output is a test failure.
std::optional<model::Engine> through(const model::Engine& e, const std::string& format, std::string& refused) {
    DiagnosticBag bag;
    SourceManager sources;
    std::string text;
    io::FclWriteOptions fcl;
    if (format == "json") text = io::to_json_text(e);
    else if (format == "fll") text = io::to_fll(e, bag);
    else if (format == "fis") text = io::to_fis(e, bag);
    else {
        fcl.dialect = format == "fcl-fuzzylite" ? model::Dialect::fuzzylite
                      : format == "fcl-jfuzzylogic" ? model::Dialect::jfuzzylogic
                                                    : model::Dialect::iec;
        text = io::to_fcl(e, fcl, bag);
    }
    if (bag.has_errors()) {
        refused = messages(bag, sources);
        return std::nullopt;
    }
    const auto& file = sources.add("roundtrip." + format, text);
    DiagnosticBag read;
    std::optional<model::Engine> back;
    if (format == "json") back = io::from_json(file, read);
    else if (format == "fll") back = io::from_fll(file, read);
    else if (format == "fis") back = io::from_fis(file, read);
    else {
        LoadOptions options;
        // canonical IEC text carries no dialect: read it with the meaning the engine had
        options.dialect = format == "fcl" ? e.dialect : fcl.dialect;
        options.lint = false;
        auto lib = load_model(file, read, options);
        if (lib && !lib->engines.empty()) back = std::move(lib->engines.front());
    }
    EXPECT_TRUE(back.has_value()) << format << " did not read back:\n" << messages(read, sources) << text;
    if (back) {
        // the engine-level dialect flags are not part of FLL/FIS: compare like with like
        back->dialect = e.dialect;
        back->nsum_mode = e.nsum_mode;
        // FCL and FIS cannot state a sampling resolution (a lossy-conversion warning): keep the original's
        for (std::size_t i = 0; i < e.outputs.size() && i < back->outputs.size(); ++i) {
            const auto& original = e.variable(e.outputs[i]);
            auto& read = back->variable(back->outputs[i]);
            if (format != "json" && format != "fll") read.resolution = original.resolution;
            // a FIS has no DEFAULT, NC or LOCK (lossy-conversion warnings): they matter only when no rule fires
            if (format == "fis") {
                read.default_value = original.default_value;
                read.no_change = original.no_change;
                read.lock_range = original.lock_range;
            }
        }
    }
    return back;
}

const std::vector<std::string> formats{"json", "fll", "fis", "fcl", "fcl-fuzzylite", "fcl-jfuzzylogic"};

/// Checks every format on `e`; returns how many formats accepted it.
std::size_t check_all_formats(const model::Engine& e, const Rows& inputs, const std::string& name) {
    const auto expected = evaluate_all(e, inputs);
    std::size_t accepted = 0;
    for (const auto& f : formats) {
        SCOPED_TRACE(name + " via " + f);
        std::string refused;
        const auto back = through(e, f, refused);
        if (!back) {
            EXPECT_FALSE(refused.empty() && f == "json") << "JSON must express every model";
            continue;
        }
        ++accepted;
        std::string first;
        EXPECT_EQ(differences(expected, evaluate_all(*back, inputs), 1e-9, first), 0u) << first;
    }
    return accepted;
}

TEST(RoundTrip, SampleEnginesGiveTheSameOutputs) {
    for (const auto& [name, e] : {std::pair{"tipper", test::tipper()}, std::pair{"friendly", test::fll_friendly()}})
        EXPECT_GE(check_all_formats(e, random_inputs(e, 200, 7), name), 4u);
}

TEST(RoundTrip, OctaveDemosGiveTheSameOutputs) {
    const fs::path dir = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6";
    if (!fs::exists(dir)) GTEST_SKIP() << "octave-fuzzy-logic-toolkit is not installed";
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".fis") continue;
        SourceManager sources;
        DiagnosticBag bag;
        const auto lib = io::load_any(entry.path().string(), sources, bag);
        if (!lib) continue; // the 'extremely' hedge files (io_structural_test checks why)
        const auto& e = lib->engines.front();
        check_all_formats(e, random_inputs(e, 100, 11), entry.path().filename().string());
    }
}

using test::Dataset;
using test::read_fld;

/// The dataset's input columns in the engine's input order (rows of the .fld).
Rows inputs_of(const model::Engine& e, const Dataset& data, std::size_t max_rows) {
    std::vector<std::size_t> cols;
    for (const auto id : e.inputs) {
        const auto it = std::find(data.columns.begin(), data.columns.end(), e.variable(id).name);
        if (it == data.columns.end()) return {};
        cols.push_back(static_cast<std::size_t>(it - data.columns.begin()));
    }
    Rows rows;
    const std::size_t step = std::max<std::size_t>(1, data.rows.size() / max_rows);
    for (std::size_t r = 0; r < data.rows.size(); r += step) {
        std::vector<double> row;
        for (const auto c : cols) row.push_back(data.rows[r][c]);
        rows.push_back(std::move(row));
    }
    return rows;
}

std::vector<fs::path> corpus(const std::string& which) { return fuzzy::test::corpus_files(which); }

/// A corpus file in its dialect, without lint (lint findings are the conformance tests' business).
auto load_corpus_file(const fs::path& path, model::Dialect dialect, SourceManager& sources, DiagnosticBag& bag) {
    LoadOptions options;
    options.dialect = dialect;
    options.lint = false;
    return io::load_any(path.string(), sources, bag, io::Format::by_extension, options);
}

/// The dataset next to a corpus file (it may not exist).
fs::path dataset_of(fs::path path) { return path.replace_extension(".fld"); }

TEST(RoundTrip, FuzzyliteCorpusThroughEveryFormat) {
    const auto files = corpus("fuzzylite");
    if (files.empty()) GTEST_SKIP() << "no corpus at " << FUZZY_SHARED_DIR;
    for (const auto& path : files) {
        SourceManager sources;
        DiagnosticBag bag;
        const auto lib = load_corpus_file(path, model::Dialect::fuzzylite, sources, bag);
        ASSERT_TRUE(lib.has_value()) << messages(bag, sources);
        const auto& e = lib->engines.front();
        const auto fld = dataset_of(path);
        auto inputs = fs::exists(fld) ? inputs_of(e, read_fld(fld), 300) : Rows{};
        if (inputs.empty()) inputs = random_inputs(e, 200, 3);
        check_all_formats(e, inputs, path.filename().string());
    }
}

TEST(RoundTrip, JfuzzylogicCorpusThroughEveryFormat) {
    const auto files = corpus("jfuzzylogic");
    if (files.empty()) GTEST_SKIP() << "no corpus at " << FUZZY_SHARED_DIR;
    std::size_t loaded = 0;
    for (const auto& path : files) {
        SourceManager sources;
        DiagnosticBag bag;
        const auto lib = load_corpus_file(path, model::Dialect::jfuzzylogic, sources, bag);
        if (!lib) continue; // the corpus has deliberately broken files; the conformance test owns them
        ++loaded;
        for (const auto& e : lib->engines) check_all_formats(e, random_inputs(e, 100, 5), path.filename().string());
    }
    EXPECT_GT(loaded, 0u);
}

// ------------------------------------------------------------------ the fuzzylite CLI agrees

bool have_fuzzylite() { return std::system("command -v fuzzylite > /dev/null 2>&1") == 0; }

TEST(FuzzyliteCli, CorpusWrittenForFuzzyliteEvaluatesTheSame) {
    if (!have_fuzzylite()) GTEST_SKIP() << "the fuzzylite CLI is not installed (apt-get install fuzzylite)";
    const auto files = corpus("fuzzylite");
    if (files.empty()) GTEST_SKIP() << "no corpus at " << FUZZY_SHARED_DIR;
    const auto dir = fs::temp_directory_path() / (std::to_string(::getpid()) + "_fuzzy_io_fuzzylite");
    fs::create_directories(dir);
    std::size_t agreed = 0;
    for (const auto& path : files) {
        const auto name = path.parent_path().filename().string() + "_" + path.stem().string();
        SCOPED_TRACE(path.string());
        SourceManager sources;
        DiagnosticBag bag;
        const auto lib = load_corpus_file(path, model::Dialect::fuzzylite, sources, bag);
        ASSERT_TRUE(lib.has_value()) << messages(bag, sources);
        const auto& e = lib->engines.front();
        io::FclWriteOptions fcl;
        fcl.dialect = model::Dialect::fuzzylite;
        DiagnosticBag write;
        const auto text = io::to_fcl(e, fcl, write);
        ASSERT_FALSE(write.has_errors()) << messages(write, sources);
        const auto fcl_path = dir / (name + ".fcl");
        std::ofstream(fcl_path) << text;
        // the dataset's inputs (every row; fuzzylite reads a header of input names)
        const auto fld = dataset_of(path);
        Rows inputs = fs::exists(fld) ? inputs_of(e, read_fld(fld), 1000) : random_inputs(e, 200, 9);
        ASSERT_FALSE(inputs.empty());
        const auto in_path = dir / (name + ".in.fld");
        {
            std::ofstream in(in_path);
            for (std::size_t i = 0; i < e.inputs.size(); ++i) in << (i ? " " : "") << e.variable(e.inputs[i]).name;
            in << '\n';
            in.precision(17);
            for (const auto& row : inputs) {
                for (std::size_t i = 0; i < row.size(); ++i) in << (i ? " " : "") << row[i];
                in << '\n';
            }
        }
        const auto out_path = dir / (name + ".out.fld");
        fs::remove(out_path);
        const auto command = "fuzzylite -i '" + fcl_path.string() + "' -if fcl -o '" + out_path.string() +
                             "' -of fld -d '" + in_path.string() + "' -decimals 12 > /dev/null 2>&1";
        ASSERT_EQ(std::system(command.c_str()), 0) << command;
        const auto theirs = read_fld(out_path);
        ASSERT_EQ(theirs.rows.size(), inputs.size()) << "fuzzylite did not evaluate " << fcl_path << "\n" << text;
        // their outputs, in our output order
        Rows their_outputs;
        for (const auto& row : theirs.rows) {
            std::vector<double> o;
            for (const auto id : e.outputs) {
                const auto it = std::find(theirs.columns.begin(), theirs.columns.end(), e.variable(id).name);
                o.push_back(it == theirs.columns.end() ? std::nan("")
                                                       : row[static_cast<std::size_t>(it - theirs.columns.begin())]);
            }
            their_outputs.push_back(std::move(o));
        }
        // fuzzylite samples integral defuzzifiers at 100 points after an FCL import
        const auto ours = evaluate_all(e, inputs, 100);
        std::string first;
        const auto n = differences(ours, their_outputs, 1e-6, first);
        EXPECT_EQ(n, 0u) << first << "\n" << fcl_path;
        if (n == 0) ++agreed;
    }
    EXPECT_EQ(agreed, files.size());
}

} // namespace
