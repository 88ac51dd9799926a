// SPDX-License-Identifier: MIT
// Built against an installed libfuzzy only: proves the headers, the library and fuzzyConfig.cmake
// are complete. Usage: consumer rules/tipper.fcl
#include <fuzzy/fuzzy.h>
#include <fuzzy/fuzzy.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer TIPPER.fcl\n");
        return 2;
    }
    try {
        const fuzzy::CompiledEngine engine = fuzzy::load_or_throw(argv[1]);
        const auto service = engine.find_input("service"), food = engine.find_input("food");
        const auto tip = engine.find_output("tip");
        if (!service || !food || !tip) return 1;
        fuzzy::Workspace ws{engine};
        std::vector<double> in(engine.input_count()), out(engine.output_count());
        in[*service] = 3;
        in[*food] = 7;
        fuzzy::evaluate(engine, in, out, ws);
        const double expected = 11.7015706806;
        std::printf("fuzzy %s: tip = %.10f\n", std::string(fuzzy::version_string).c_str(), out[*tip]);
        if (!(std::fabs(out[*tip] - expected) <= 1e-9)) {
            std::fprintf(stderr, "expected %.10f\n", expected);
            return 1;
        }
    } catch (const fuzzy::LoadError& e) {
        std::fprintf(stderr, "%s", e.what());
        return 1;
    }
    // The C interface is in the package too.
    if (std::string(fuzzy_version_string()) != fuzzy::version_string) return 1;
    return 0;
}
