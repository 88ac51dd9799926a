// SPDX-License-Identifier: MIT
// libFuzzer entry point: any bytes through parse + check + compile + evaluate, in every FCL dialect
// and as FLL, FIS and JSON, with the diagnostics rendered as text and JSON. Must never crash, hang, leak or hit UB.
#include <fuzzy/fuzzy.h>
#include <fuzzy/fuzzy.hpp>
#include <fuzzy/io/load_any.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

void evaluate_everywhere(const fuzzy::CompiledEngine& engine, const std::uint8_t* data, std::size_t size) {
    fuzzy::Workspace ws(engine);
    std::vector<double> in(engine.input_count()), out(engine.output_count());
    const double specials[] = {0.0,
                               1.0,
                               -1.0,
                               0.5,
                               1e308,
                               -1e308,
                               std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
    const std::size_t n_specials = sizeof specials / sizeof specials[0];
    for (std::size_t round = 0; round < 12; ++round) {
        for (std::size_t i = 0; i < in.size(); ++i) {
            const std::uint8_t byte = size > 0 ? data[(round * 7 + i * 13) % size] : 0;
            // Mostly values spread over a plausible universe, sometimes the specials.
            in[i] = byte % 4 == 0 ? specials[byte % n_specials] : (static_cast<double>(byte) - 64.0) / 8.0;
        }
        fuzzy::evaluate(engine, in, out, ws);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    for (const auto dialect : {fuzzy::model::Dialect::iec, fuzzy::model::Dialect::jfuzzylogic,
                               fuzzy::model::Dialect::fuzzylite}) {
        fuzzy::SourceManager sources;
        fuzzy::DiagnosticBag diags;
        fuzzy::LoadOptions options;
        options.dialect = dialect;
        options.resolution = dialect == fuzzy::model::Dialect::fuzzylite ? 100 : 0;
        auto engine = fuzzy::load_string(text, "fuzz.fcl", sources, diags, options);
        std::ostringstream rendered;
        fuzzy::render_text(rendered, diags.diagnostics(), sources);
        (void)fuzzy::render_json(diags.diagnostics(), sources);
        if (engine) evaluate_everywhere(*engine, data, size);
    }
    // The other formats' readers, then compile and evaluate what they accept.
    for (const auto format : {fuzzy::io::Format::fll, fuzzy::io::Format::fis, fuzzy::io::Format::json}) {
        fuzzy::SourceManager sources;
        fuzzy::DiagnosticBag diags;
        const auto& file = sources.add("fuzz", text);
        auto library = fuzzy::io::load_any(file, diags, format);
        std::ostringstream rendered;
        fuzzy::render_text(rendered, diags.diagnostics(), sources);
        (void)fuzzy::render_json(diags.diagnostics(), sources);
        if (library)
            for (const auto& model : library->engines) evaluate_everywhere(fuzzy::compile(model), data, size);
    }
    // The C boundary: never throws, always a status.
    fuzzy_engine* engine = nullptr;
    char message[256];
    if (fuzzy_engine_load_string(text.data(), text.size(), "fuzz.fcl", nullptr, &engine, message, sizeof message) ==
        FUZZY_OK) {
        fuzzy_workspace* ws = nullptr;
        if (fuzzy_workspace_create(engine, &ws) == FUZZY_OK) {
            std::vector<double> in(fuzzy_engine_input_count(engine), 1.0), out(fuzzy_engine_output_count(engine));
            fuzzy_evaluate(engine, in.data(), in.size(), out.data(), out.size(), ws);
        }
        fuzzy_workspace_free(ws);
    }
    fuzzy_engine_free(engine);
    return 0;
}
