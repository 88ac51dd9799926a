// SPDX-License-Identifier: MIT
// The sampled (resolution > 0) defuzzifiers against the real fuzzylite 6.0 command-line tool.
// Each engine feeds the input values straight through as rule degrees (term `id` is Ramp 0 1),
// so a data row is the list of activation degrees. Skipped when `fuzzylite` is not on PATH.

#include "eval/defuzzify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fuzzy::eval {
namespace {

using model::Defuzzifier;
using model::SNorm;
using model::TNorm;

bool have_fuzzylite() { return std::system("command -v fuzzylite > /dev/null 2>&1") == 0; }

const std::vector<std::pair<TNorm, const char*>> implications{
    {TNorm::minimum, "Minimum"}, {TNorm::product, "AlgebraicProduct"},
    {TNorm::bounded_difference, "BoundedDifference"}, {TNorm::drastic_product, "DrasticProduct"},
    {TNorm::einstein_product, "EinsteinProduct"}, {TNorm::hamacher_product, "HamacherProduct"},
    {TNorm::nilpotent_minimum, "NilpotentMinimum"}};
const std::vector<std::pair<SNorm, const char*>> aggregations{
    {SNorm::maximum, "Maximum"}, {SNorm::algebraic_sum, "AlgebraicSum"}, {SNorm::bounded_sum, "BoundedSum"},
    {SNorm::drastic_sum, "DrasticSum"}, {SNorm::einstein_sum, "EinsteinSum"}, {SNorm::hamacher_sum, "HamacherSum"},
    {SNorm::nilpotent_maximum, "NilpotentMaximum"}, {SNorm::normalized_sum, "NormalizedSum"},
    {SNorm::unbounded_sum, "UnboundedSum"}};
const std::vector<std::pair<Defuzzifier, const char*>> defuzzifiers{
    {Defuzzifier::centroid, "Centroid"}, {Defuzzifier::bisector, "Bisector"},
    {Defuzzifier::smallest_of_maximum, "SmallestOfMaximum"}, {Defuzzifier::largest_of_maximum, "LargestOfMaximum"},
    {Defuzzifier::mean_of_maximum, "MeanOfMaximum"}};

// The output terms, in the model and in FLL (vertices kept off the sample grid).
const model::Membership t1 = model::Triangle{1.3, 3.3, 6.1};
const model::Membership t2 = model::Trapezoid{2.7, 4.1, 5.9, 8.3};
const model::Membership t3 = model::Gaussian{6.2, 1.1};
const model::Membership t4 = model::Bell{7.7, 1.2, 2.5};
const char* const terms_fll =
    "  term: t1 Triangle 1.3 3.3 6.1\n  term: t2 Trapezoid 2.7 4.1 5.9 8.3\n"
    "  term: t3 Gaussian 6.2 1.1\n  term: t4 Bell 7.7 1.2 2.5\n";
constexpr std::uint32_t resolution = 100;
constexpr int inputs = 5; // rules: a→t1, b→t2, c→t3, d→t4, e→t1 (a term twice)

std::vector<Activated> activated(const std::vector<double>& row) {
    return {{&t1, 1, row[0]}, {&t2, 1, row[1]}, {&t3, 1, row[2]}, {&t4, 1, row[3]}, {&t1, 1, row[4]}};
}

TEST(FuzzyliteCli, SampledDefuzzifiersReproduceFuzzylite60) {
    if (!have_fuzzylite()) GTEST_SKIP() << "the fuzzylite command-line tool is not installed";
    std::string name = "fuzzyc_numerics_";
    name += std::to_string(std::random_device{}());
    const auto dir = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(dir);

    // data rows: random degrees, plus ties that make plateaus
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.05, 0.95);
    std::vector<std::vector<double>> rows;
    for (int k = 0; k < 12; ++k) {
        std::vector<double> r(inputs);
        for (double& v : r) v = u(rng);
        rows.push_back(r);
    }
    rows.push_back({0.5, 0.5, 0.5, 0.5, 0.5});
    rows.push_back({0.3, 0.7, 0.7, 0.2, 0.9});
    {
        std::ofstream data(dir / "in.fld");
        data.precision(17);
        data << "a b c d e\n";
        for (const auto& r : rows) {
            for (int i = 0; i < inputs; ++i) data << (i ? " " : "") << r[static_cast<std::size_t>(i)];
            data << "\n";
        }
    }

    int compared = 0;
    for (const auto& [implication, impl_name] : implications) {
        std::ostringstream fll;
        fll << "Engine: numerics\n";
        for (const char* in : {"a", "b", "c", "d", "e"})
            fll << "InputVariable: " << in << "\n  enabled: true\n  range: 0.000 1.000\n  term: id Ramp 0.000 1.000\n";
        std::vector<std::string> outputs;
        for (const auto& [acc, acc_name] : aggregations)
            for (const auto& [d, d_name] : defuzzifiers) {
                std::string y = "y";
                y += std::to_string(outputs.size());
                outputs.push_back(y);
                fll << "OutputVariable: " << y << "\n  enabled: true\n  range: 0.000 10.000\n"
                    << "  aggregation: " << acc_name << "\n  defuzzifier: " << d_name << " " << resolution
                    << "\n  default: nan\n  lock-previous: false\n" << terms_fll;
            }
        fll << "RuleBlock: rules\n  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n"
            << "  implication: " << impl_name << "\n  activation: General\n";
        const char* term_of[inputs] = {"t1", "t2", "t3", "t4", "t1"};
        const char* input_of[inputs] = {"a", "b", "c", "d", "e"};
        for (int r = 0; r < inputs; ++r) {
            fll << "  rule: if " << input_of[r] << " is id then ";
            for (std::size_t o = 0; o < outputs.size(); ++o)
                fll << (o ? " and " : "") << outputs[o] << " is " << term_of[r];
            fll << "\n";
        }
        { std::ofstream(dir / "engine.fll") << fll.str(); }
        const std::string cmd = "fuzzylite -i '" + (dir / "engine.fll").string() + "' -of fld -d '" +
                                (dir / "in.fld").string() + "' -decimals 17 -o '" + (dir / "out.fld").string() +
                                "' > /dev/null 2>&1";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

        std::ifstream out(dir / "out.fld");
        std::string header;
        std::getline(out, header);
        for (const auto& r : rows) {
            std::string line;
            ASSERT_TRUE(static_cast<bool>(std::getline(out, line)));
            std::istringstream fields(line);
            std::vector<double> values;
            std::string f;
            while (fields >> f) values.push_back(f == "nan" || f == "-nan" ? std::nan("") : std::stod(f));
            ASSERT_EQ(values.size(), static_cast<std::size_t>(inputs) + outputs.size()) << line;
            const auto terms = activated(r);
            std::vector<double> scratch(scratch_size(terms));
            std::size_t o = 0;
            for (const auto& [acc, acc_name] : aggregations)
                for (const auto& [d, d_name] : defuzzifiers) {
                    Aggregation agg;
                    agg.activation = implication;
                    agg.accumulation = acc;
                    agg.low = 0;
                    agg.high = 10;
                    agg.resolution = resolution;
                    const double ours = defuzzify(d, terms, agg, scratch);
                    const double theirs = values[static_cast<std::size_t>(inputs) + o++];
                    SCOPED_TRACE(::testing::Message() << impl_name << " " << acc_name << " " << d_name);
                    if (std::isnan(theirs)) {
                        EXPECT_TRUE(std::isnan(ours)) << ours;
                    } else {
                        EXPECT_NEAR(ours, theirs, 1e-12 * std::max(1.0, std::abs(theirs)));
                    }
                    ++compared;
                }
        }
    }
    EXPECT_EQ(compared, static_cast<int>(implications.size() * aggregations.size() * defuzzifiers.size() * rows.size()));
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace fuzzy::eval
