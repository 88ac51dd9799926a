// SPDX-License-Identifier: MIT
// Differential test against Debian's fuzzylite 6.0 CLI on generated random engines of every
// shape, norm and defuzzifier: our fuzzylite-compatible sampling must agree within 1e-9, and our
// exact mode within 1e-5 of the range with fuzzylite at resolution 100000. Skipped when the
// fuzzylite CLI is not installed. fuzzylite is run as a separate process; nothing links it.
#include <fuzzy/compile/compiled_engine.hpp>
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/eval/inspect.hpp>
#include <fuzzy/load.hpp>

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <utility>

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

bool have_fuzzylite() { return std::string(FUZZYLITE_CLI).find("NOTFOUND") == std::string::npos && fs::exists(FUZZYLITE_CLI); }

struct Spec {
    std::string fcl;  // our side (fuzzylite dialect FCL)
    std::string fll;  // fuzzylite's side
    std::string defuzzifier;
    bool weighted = false;
    double low = 0, high = 10;
};

std::string shape(std::mt19937_64& random, double lo, double hi) {
    std::uniform_real_distribution<double> u(lo, hi);
    const double a = u(random), span = (hi - lo) * std::uniform_real_distribution<double>(0.1, 0.5)(random);
    const double c = a, w = span;
    switch (std::uniform_int_distribution<int>(0, 11)(random)) {
    case 0: return fmt::format("Triangle {:.6f} {:.6f} {:.6f}", c - w, c, c + w * 0.7);
    case 1: return fmt::format("Trapezoid {:.6f} {:.6f} {:.6f} {:.6f}", c - w, c - w / 3, c + w / 4, c + w);
    case 2: return fmt::format("Rectangle {:.6f} {:.6f}", c - w / 2, c + w / 2);
    case 3: return fmt::format("Gaussian {:.6f} {:.6f}", c, w / 2);
    case 4: return fmt::format("Bell {:.6f} {:.6f} {:.6f}", c, w / 2, 2.0);
    case 5: return fmt::format("Sigmoid {:.6f} {:.6f}", c, 4.0 / w);
    case 6: return fmt::format("Ramp {:.6f} {:.6f}", c - w / 2, c + w / 2);
    case 7: return fmt::format("Cosine {:.6f} {:.6f}", c, w);
    case 8: return fmt::format("PiShape {:.6f} {:.6f} {:.6f} {:.6f}", c - w, c - w / 4, c + w / 4, c + w);
    case 9: return fmt::format("SShape {:.6f} {:.6f}", c - w / 2, c + w / 2);
    case 10: return fmt::format("ZShape {:.6f} {:.6f}", c - w / 2, c + w / 2);
    default: return fmt::format("Spike {:.6f} {:.6f}", c, w);
    }
}

Spec generate(std::uint64_t seed, std::uint32_t resolution) {
    std::mt19937_64 random(seed);
    static const char* tnorms[][2] = {{"MIN", "Minimum"}, {"PROD", "AlgebraicProduct"}, {"BDIF", "BoundedDifference"},
                                      {"EPROD", "EinsteinProduct"}, {"HPROD", "HamacherProduct"}, {"NMIN", "NilpotentMinimum"}};
    static const char* snorms[][2] = {{"MAX", "Maximum"}, {"ASUM", "AlgebraicSum"}, {"BSUM", "BoundedSum"},
                                      {"ESUM", "EinsteinSum"}, {"HSUM", "HamacherSum"}, {"NMAX", "NilpotentMaximum"},
                                      {"NSUM", "NormalizedSum"}, {"USUM", "UnboundedSum"}};
    static const char* methods[][2] = {{"COG", "Centroid"}, {"COA", "Bisector"}, {"MM", "MeanOfMaximum"},
                                       {"LM", "SmallestOfMaximum"}, {"RM", "LargestOfMaximum"},
                                       {"COGS", "WeightedAverage"}, {"COGSS", "WeightedSum"}};
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
    const auto* conj = tnorms[pick(6)];
    const auto* disj = snorms[pick(6)];
    const auto* impl = tnorms[pick(2)];
    const auto* accu = snorms[pick(8)];
    const auto* method = methods[pick(7)];
    Spec spec;
    spec.defuzzifier = method[1];
    spec.weighted = std::string(method[0]).rfind("COGS", 0) == 0;
    const int n_terms = 3;
    std::string fcl = "FUNCTION_BLOCK rnd\nVAR_INPUT\n  a: REAL;\n  b: REAL;\nEND_VAR\nVAR_OUTPUT\n  y: REAL;\nEND_VAR\n";
    std::string fll = "Engine: rnd\n";
    for (const char* in : {"a", "b"}) {
        fcl += fmt::format("FUZZIFY {}\n  RANGE := (0.000 .. 10.000);\n", in);
        fll += fmt::format("InputVariable: {}\n  enabled: true\n  range: 0.000 10.000\n  lock-range: false\n", in);
        for (int t = 0; t < n_terms; ++t) {
            const std::string s = shape(random, 0, 10);
            fcl += fmt::format("  TERM t{} := {};\n", t, s);
            fll += fmt::format("  term: t{} {}\n", t, s);
        }
        fcl += "END_FUZZIFY\n";
    }
    fcl += "DEFUZZIFY y\n  RANGE := (0.000 .. 10.000);\n";
    fll += fmt::format("OutputVariable: y\n  enabled: true\n  range: 0.000 10.000\n  lock-range: false\n"
                       "  aggregation: {}\n  defuzzifier: {}{}\n  default: nan\n  lock-previous: false\n",
                       spec.weighted ? "none" : accu[1], method[1], spec.weighted ? "" : fmt::format(" {}", resolution));
    for (int t = 0; t < n_terms; ++t) {
        std::string s;
        if (spec.weighted) {
            s = pick(2) ? fmt::format("Constant {:.6f}", std::uniform_real_distribution<double>(0, 10)(random))
                        : fmt::format("Linear {:.6f} {:.6f} {:.6f}", std::uniform_real_distribution<double>(-1, 1)(random),
                                      std::uniform_real_distribution<double>(-1, 1)(random),
                                      std::uniform_real_distribution<double>(0, 5)(random));
        } else {
            s = shape(random, 0, 10);
        }
        fcl += fmt::format("  TERM o{} := {};\n", t, s);
        fll += fmt::format("  term: o{} {}\n", t, s);
    }
    fcl += fmt::format("  METHOD : {};\n{}  DEFAULT := nan;\nEND_DEFUZZIFY\n", method[0],
                       spec.weighted ? "" : fmt::format("  ACCU : {};\n", accu[0]));
    fcl += fmt::format("RULEBLOCK rb\n  AND : {};\n  OR : {};\n  ACT : {};\n", conj[0], disj[0], impl[0]);
    fll += fmt::format("RuleBlock: rb\n  enabled: true\n  conjunction: {}\n  disjunction: {}\n  implication: {}\n"
                       "  activation: General\n",
                       conj[1], disj[1], spec.weighted ? "none" : impl[1]);
    for (int r = 0; r < 6; ++r) {
        const char* connective = pick(2) ? "and" : "or";
        const std::string hedge = pick(4) == 0 ? "very " : (pick(4) == 0 ? "not " : "");
        const std::string rule = fmt::format("if a is {}t{} {} b is t{} then y is o{}{}", hedge, pick(n_terms), connective,
                                             pick(n_terms), pick(n_terms), pick(3) == 0 ? " with 0.5" : "");
        fcl += fmt::format("  RULE {} : {}\n", r + 1, rule);
        fll += fmt::format("  rule: {}\n", rule);
    }
    fcl += "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    spec.fcl = fcl;
    spec.fll = fll;
    return spec;
}

std::vector<std::vector<double>> run_fuzzylite(const Spec& spec, const std::vector<std::pair<double, double>>& rows,
                                               const fs::path& dir) {
    fs::create_directories(dir);
    { std::ofstream(dir / "engine.fll") << spec.fll; }
    {
        std::ofstream data(dir / "inputs.fld");
        data << "a b\n";
        for (const auto& [a, b] : rows) data << fmt::format("{:.9f} {:.9f}\n", a, b);
    }
    const std::string command = fmt::format("'{}' -i '{}' -if fll -o '{}' -of fld -d '{}' -decimals 12 > '{}' 2>&1",
                                            FUZZYLITE_CLI, (dir / "engine.fll").string(), (dir / "out.fld").string(),
                                            (dir / "inputs.fld").string(), (dir / "log.txt").string());
    std::vector<std::vector<double>> result;
    if (std::system(command.c_str()) != 0) return result;
    std::ifstream out(dir / "out.fld");
    std::string line;
    std::getline(out, line); // header
    while (std::getline(out, line)) {
        std::istringstream fields(line);
        std::vector<double> row;
        for (std::string f; fields >> f;) row.push_back(std::strtod(f.c_str(), nullptr));
        if (!row.empty()) result.push_back(row);
    }
    return result;
}

CompiledEngine ours(const Spec& spec, std::uint32_t resolution) {
    SourceManager sources;
    DiagnosticBag diags;
    LoadOptions options;
    options.dialect = model::Dialect::fuzzylite;
    options.resolution = resolution;
    options.lint = false;
    auto engine = load_string(spec.fcl, "random.fcl", sources, diags, options);
    if (!engine) {
        std::ostringstream s;
        render_text(s, diags.diagnostics(), sources);
        throw std::runtime_error(s.str() + "\n" + spec.fcl);
    }
    return std::move(*engine);
}

/// True when the maximum is ambiguous for a sampled maximum search: fuzzylite counts samples
/// within its tolerance 1e-6 of the maximum as maximal, so when that band is wider than the
/// comparison tolerance, or split into several regions, its answer and the exact one may differ.
bool maxima_tie(const CompiledEngine& engine, const Workspace& ws, double lo, double hi, double tolerance) {
    constexpr int n = 100000;
    std::vector<double> mu(n + 1);
    double top = 0;
    for (int i = 0; i <= n; ++i) top = std::max(top, mu[i] = aggregated_membership(engine, ws, 0, lo + (hi - lo) * i / n));
    // the runs of samples within `gap` of the top: how many, and the widest
    const auto top_regions = [&](double gap) {
        int regions = 0;
        bool inside = false;
        double widest = 0, start = 0;
        for (int i = 0; i <= n; ++i) {
            const double x = lo + (hi - lo) * i / n;
            const bool near_top = mu[i] >= top - gap;
            if (near_top && !inside) {
                ++regions;
                start = x;
            }
            if (near_top) widest = std::max(widest, x - start);
            inside = near_top;
        }
        return std::pair{regions, widest};
    };
    const auto [regions, widest] = top_regions(1e-6);
    // A plateau reached exactly (min activation clips) is fine: its ends are sharp.
    const auto [exact_regions, exact_width] = top_regions(1e-12);
    return regions > 1 || exact_regions > 1 || widest - exact_width > tolerance;
}

/// True when fuzzylite's smallest/largest of maximum `theirs` differs from our exact `mine` only
/// by its 1e-6 comparisons. fuzzylite samples μ at the midpoints low + (i + ½)·dx and compares
/// each with the best sample so far within 1e-6, so on a strictly monotonic approach to the
/// maximum (a Sigmoid saturating at the range end) its strict `μ > best + 1e-6` search stops up
/// to 1e-6 below its best sample, and its `μ ≥ best − 1e-6` one goes on as far. That best sample
/// is at least the one nearest to `mine`: accept when every sample between the two answers is
/// within 1e-6 of it (and none above the exact maximum μ(mine)).
bool within_fuzzylite_band(const CompiledEngine& engine, const Workspace& ws, double low, double high,
                           std::uint32_t resolution, double mine, double theirs) {
    const double top = aggregated_membership(engine, ws, 0, mine);
    const double dx = (high - low) / resolution;
    const auto sample = [&](std::int64_t i) { return aggregated_membership(engine, ws, 0, low + (i + 0.5) * dx); };
    const auto nearest = [&](double x) {
        return std::clamp<std::int64_t>(std::llround((x - low) / dx - 0.5), 0, resolution - 1);
    };
    const std::int64_t i_mine = nearest(mine), i_theirs = nearest(theirs);
    const double best = sample(i_mine);
    for (std::int64_t i = std::min(i_mine, i_theirs); i <= std::max(i_mine, i_theirs); ++i) {
        const double mu = sample(i);
        if (mu < best - 1e-6 || mu > top + 1e-12) return false;
    }
    return true;
}

/// True when fuzzylite's smallest/largest of maximum `theirs` is what its sampled search makes of
/// our own aggregated set, and ours is the true end of the maximum. fuzzylite keeps a sample when
/// it is within 1e-6 of the best so far *and moves the best to it*, so on a slow descent (less
/// than 1e-6 per sample) its answer creeps away from the maximum, possibly to the range's end.
/// Our compatible mode runs the same search: when it gives `theirs`, the disagreement is that
/// creep. `mine` must still be a maximum: no sample above μ(mine), none equal beyond it.
bool fuzzylite_creep(const CompiledEngine& sampled, const CompiledEngine& exact, const Workspace& wx,
                     std::span<const double> in, double low, double high, std::uint32_t resolution, bool largest,
                     double mine, double theirs) {
    Workspace ws(sampled);
    double out[1];
    evaluate(sampled, in, out, ws);
    if (!(std::abs(out[0] - theirs) <= 1e-9 * (high - low))) return false;
    const double top = aggregated_membership(exact, wx, 0, mine);
    const double dx = (high - low) / resolution;
    for (std::uint32_t i = 0; i < resolution; ++i) {
        const double x = low + (i + 0.5) * dx;
        const double mu = aggregated_membership(exact, wx, 0, x);
        if (mu > top + 1e-12) return false;
        const bool beyond = largest ? x > mine + dx : x < mine - dx;
        if (beyond && mu >= top - 1e-12) return false;
    }
    return true;
}

} // namespace

class FuzzyliteDifferential : public ::testing::TestWithParam<int> {};

TEST_P(FuzzyliteDifferential, AgreesWithFuzzylite) {
    if (!have_fuzzylite()) GTEST_SKIP() << "Debian's fuzzylite CLI is not installed";
    const std::uint64_t seed = 1000 + GetParam();
    std::mt19937_64 random(seed * 7);
    std::vector<std::pair<double, double>> rows;
    for (int r = 0; r < 40; ++r)
        rows.emplace_back(std::uniform_real_distribution<double>(0, 10)(random),
                          std::uniform_real_distribution<double>(0, 10)(random));
    const fs::path dir = fs::temp_directory_path() / fmt::format("fuzzyc-diff-{}-{}", ::getpid(), seed);

    // 1. Same sampling: fuzzylite at 1000 samples against our compatible mode at 1000.
    const Spec sampled = generate(seed, 1000);
    const auto theirs = run_fuzzylite(sampled, rows, dir);
    ASSERT_EQ(theirs.size(), rows.size()) << "fuzzylite failed on\n" << sampled.fll;
    const CompiledEngine compat = ours(sampled, 1000);
    Workspace ws(compat);
    double out[1];
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const double in[] = {rows[r].first, rows[r].second};
        evaluate(compat, in, out, ws);
        const double expected = theirs[r].back();
        if (std::isnan(expected)) {
            EXPECT_TRUE(std::isnan(out[0])) << sampled.fcl << "row " << r;
        } else {
            // Weighted averages divide by the sum of the firing degrees: when that is tiny, the last-bit
            // differences of the norms' formulas are amplified, so they get a relative term too.
            const double tolerance = 1e-9 * 10 + (sampled.weighted ? 1e-8 * std::abs(expected) : 0.0);
            EXPECT_NEAR(out[0], expected, tolerance) << sampled.fcl << "row " << r;
        }
    }

    // 2. Exact against fuzzylite at 100000 samples (integral defuzzifiers only).
    if (sampled.weighted) return;
    const Spec fine = generate(seed, 100000);
    const auto reference = run_fuzzylite(fine, rows, dir);
    ASSERT_EQ(reference.size(), rows.size());
    const CompiledEngine exact = ours(fine, 0);
    Workspace wx(exact);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const double in[] = {rows[r].first, rows[r].second};
        evaluate(exact, in, out, wx);
        const double expected = reference[r].back();
        if (std::isnan(expected) || std::isnan(out[0])) {
            EXPECT_EQ(std::isnan(expected), std::isnan(out[0])) << fine.fcl << "row " << r;
            continue;
        }
        if (fine.defuzzifier.find("Maximum") != std::string::npos && maxima_tie(exact, wx, 0, 10, 1e-5 * 10)) continue;
        if ((fine.defuzzifier == "SmallestOfMaximum" || fine.defuzzifier == "LargestOfMaximum") &&
            (within_fuzzylite_band(exact, wx, 0, 10, 100000, out[0], expected) ||
             fuzzylite_creep(ours(fine, 100000), exact, wx, in, 0, 10, 100000,
                             fine.defuzzifier == "LargestOfMaximum", out[0], expected)))
            continue;
        EXPECT_NEAR(out[0], expected, 1e-5 * 10) << fine.fcl << "row " << r << " (" << fine.defuzzifier << "): a = "
                                                 << fmt::format("{:.17g}, b = {:.17g}", in[0], in[1]);
    }
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(RandomEngines, FuzzyliteDifferential, ::testing::Range(0, 60));
