// SPDX-License-Identifier: MIT
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/load.hpp>
#include <fuzzy/semantic/check.hpp>
#include <fuzzy/syntax/parse.hpp>

#include <fmt/format.h>

#include <sstream>

namespace fuzzy {

std::optional<model::Library> load_model(const SourceFile& file, DiagnosticSink& sink, const LoadOptions& options) {
    auto document = syntax::parse(file, sink);
    if (!document) return std::nullopt;
    semantic::CheckOptions check_options;
    check_options.dialect = options.dialect;
    check_options.resolution = options.resolution;
    check_options.lint = options.lint;
    return semantic::check(*document, sink, check_options);
}

namespace {

std::optional<CompiledEngine> compile_from(const SourceFile& file, DiagnosticSink& sink, const LoadOptions& options) {
    auto library = load_model(file, sink, options);
    if (!library) return std::nullopt;
    const model::Engine* engine = nullptr;
    if (options.block.empty()) {
        if (!library->engines.empty()) engine = &library->engines.front();
    } else {
        engine = library->find(options.block);
    }
    if (engine == nullptr) {
        Diagnostic d = make_diagnostic(DiagId::unknown_variable, SourceSpan::file_only(file.id()),
                                       options.block.empty()
                                           ? std::string("the file has no function block")
                                           : fmt::format("no function block named '{}'", options.block));
        sink.report(std::move(d));
        return std::nullopt;
    }
    CompileOptions compile_options;
    compile_options.resolution = options.resolution;
    return compile(*engine, compile_options);
}

} // namespace

std::optional<CompiledEngine> load_file(const std::string& path, SourceManager& sources, DiagnosticSink& sink,
                                        const LoadOptions& options) {
    const SourceFile* file = sources.load(path);
    if (file == nullptr) {
        sink.report(make_diagnostic(DiagId::file_unreadable, {}, fmt::format("cannot read '{}'", path)));
        return std::nullopt;
    }
    return compile_from(*file, sink, options);
}

std::optional<CompiledEngine> load_string(std::string text, std::string name, SourceManager& sources,
                                          DiagnosticSink& sink, const LoadOptions& options) {
    return compile_from(sources.add(std::move(name), std::move(text)), sink, options);
}

CompiledEngine load_or_throw(const std::string& path, const LoadOptions& options) {
    SourceManager sources;
    DiagnosticBag bag;
    auto engine = load_file(path, sources, bag, options);
    if (!engine) {
        std::ostringstream text;
        render_text(text, bag.diagnostics(), sources);
        throw LoadError(text.str());
    }
    return std::move(*engine);
}

} // namespace fuzzy
