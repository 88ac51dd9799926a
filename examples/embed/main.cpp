// SPDX-License-Identifier: MIT
// Embedding libfuzzy: load a rule file, look the variables up by name once, evaluate by index.
// Run from the repository root:  build/examples/embed/embed_example [rules/tipper.fcl]
#include <fuzzy/fuzzy.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : "rules/tipper.fcl";

    // 1. The non-throwing path. Mistakes in the file are data: a list of diagnostics with
    //    locations, rendered like a compiler's. Warnings are rendered too; only errors fail.
    fuzzy::SourceManager sources;
    fuzzy::DiagnosticBag diagnostics;
    std::optional<fuzzy::CompiledEngine> loaded = fuzzy::load_file(path, sources, diagnostics);
    fuzzy::render_text(std::cerr, diagnostics.diagnostics(), sources);
    if (!loaded) return 1;
    const fuzzy::CompiledEngine& engine = *loaded;

    // 2. Look the variables up once, outside the control loop; evaluate() works with indexes.
    const std::optional<std::size_t> service = engine.find_input("service");
    const std::optional<std::size_t> food = engine.find_input("food");
    const std::optional<std::size_t> tip = engine.find_output("tip");
    if (!service || !food || !tip) {
        std::cerr << path << ": expected inputs 'service' and 'food' and an output 'tip'\n";
        return 1;
    }

    // 3. One Workspace per thread (the engine itself is immutable and shared). evaluate() is
    //    noexcept and allocates nothing.
    fuzzy::Workspace workspace{engine};
    std::vector<double> in(engine.input_count()), out(engine.output_count());
    std::printf("%s: %zu inputs, %zu outputs\n", engine.name().c_str(), engine.input_count(), engine.output_count());
    for (const double quality : {0.0, 3.0, 5.0, 8.0, 10.0}) {
        in[*service] = quality;
        in[*food] = 7.0;
        fuzzy::evaluate(engine, in, out, workspace);
        std::printf("service = %4.1f  food = %4.1f  ->  tip = %.10f\n", in[*service], in[*food], out[*tip]);
    }

    // 4. The throwing path, for programs where a broken rule file is fatal anyway: LoadError's
    //    what() is the rendered diagnostics.
    try {
        const fuzzy::CompiledEngine again = fuzzy::load_or_throw(path);
        std::printf("load_or_throw: '%s' loaded again\n", again.name().c_str());
        const fuzzy::CompiledEngine missing = fuzzy::load_or_throw(path + ".missing");
    } catch (const fuzzy::LoadError& e) {
        std::printf("load_or_throw threw fuzzy::LoadError:\n%s", e.what());
    }

    // 5. What a mistake looks like: the same diagnostics `fuzzyc check` prints.
    fuzzy::DiagnosticBag broken_diagnostics;
    const auto broken = fuzzy::load_string("FUNCTION_BLOCK broken\n"
                                           "VAR_INPUT x : REAL; END_VAR\n"
                                           "VAR_OUTPUT y : REAL; END_VAR\n"
                                           "FUZZIFY x TERM low := (0, 1) (1, 0); END_FUZZIFY\n"
                                           "DEFUZZIFY y TERM a := 1; METHOD : COGS; END_DEFUZZIFY\n"
                                           "RULEBLOCK r RULE 1 : IF x IS lwo THEN y IS a; END_RULEBLOCK\n"
                                           "END_FUNCTION_BLOCK\n",
                                           "broken.fcl", sources, broken_diagnostics);
    std::printf("a broken rule file gives %zu error(s):\n", broken_diagnostics.error_count());
    fuzzy::render_text(std::cout, broken_diagnostics.diagnostics(), sources);
    return broken ? 1 : 0;
}
