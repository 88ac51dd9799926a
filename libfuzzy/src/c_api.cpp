// SPDX-License-Identifier: MIT
// The C interface (include/fuzzy/fuzzy.h): thin wrappers that catch everything at the boundary.
#include <fuzzy/diagnostic_render.hpp>
#include <fuzzy/eval/evaluate.hpp>
#include <fuzzy/fuzzy.h>
#include <fuzzy/load.hpp>
#include <fuzzy/version.hpp>

#include <algorithm>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <optional>
#include <sstream>
#include <string>

struct fuzzy_engine {
    fuzzy::CompiledEngine engine;
};

struct fuzzy_workspace {
    // A copy shares the engine's immutable data: the workspace never dangles, and evaluate can
    // check that it is given the engine the workspace was made for.
    fuzzy::CompiledEngine engine;
    fuzzy::Workspace workspace;
};

namespace {

thread_local std::string last_error;

fuzzy_status fail(fuzzy_status status, std::string message, char* buffer = nullptr, std::size_t size = 0) noexcept {
    try {
        last_error = std::move(message);
    } catch (...) {
        last_error.clear();
    }
    if (buffer != nullptr && size > 0) {
        const std::size_t n = std::min(size - 1, last_error.size());
        std::memcpy(buffer, last_error.data(), n);
        buffer[n] = '\0';
    }
    return status;
}

fuzzy_status succeed(char* buffer = nullptr, std::size_t size = 0) noexcept {
    last_error.clear();
    if (buffer != nullptr && size > 0) buffer[0] = '\0';
    return FUZZY_OK;
}

// Runs `body` and turns any exception into a status: nothing crosses the C boundary.
template <class Body>
fuzzy_status guarded(Body&& body, char* buffer = nullptr, std::size_t size = 0) noexcept {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        return fail(FUZZY_ERROR_OUT_OF_MEMORY, "out of memory", buffer, size);
    } catch (const std::exception& e) {
        return fail(FUZZY_ERROR_INTERNAL, std::string("internal error: ") + e.what(), buffer, size);
    } catch (...) {
        return fail(FUZZY_ERROR_INTERNAL, "internal error: unknown exception", buffer, size);
    }
}

std::optional<fuzzy::LoadOptions> to_load_options(const fuzzy_load_options* options) {
    fuzzy::LoadOptions result;
    if (options == nullptr) return result;
    switch (options->dialect) {
    case FUZZY_DIALECT_IEC: result.dialect = fuzzy::model::Dialect::iec; break;
    case FUZZY_DIALECT_JFUZZYLOGIC: result.dialect = fuzzy::model::Dialect::jfuzzylogic; break;
    case FUZZY_DIALECT_FUZZYLITE: result.dialect = fuzzy::model::Dialect::fuzzylite; break;
    default: return std::nullopt;
    }
    result.resolution = options->resolution;
    result.lint = options->lint != 0;
    if (options->block != nullptr) result.block = options->block;
    return result;
}

template <class Load>
fuzzy_status load_with(Load&& load, const fuzzy_load_options* options, fuzzy_engine** engine, char* message,
                       std::size_t message_size) {
    if (engine == nullptr) return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'engine' is NULL", message, message_size);
    *engine = nullptr;
    const auto load_options = to_load_options(options);
    if (!load_options) return fail(FUZZY_ERROR_INVALID_ARGUMENT, "unknown dialect", message, message_size);
    fuzzy::SourceManager sources;
    fuzzy::DiagnosticBag diags;
    std::optional<fuzzy::CompiledEngine> compiled = load(sources, diags, *load_options);
    if (!compiled) {
        std::ostringstream text;
        fuzzy::render_text(text, diags.diagnostics(), sources);
        const bool unreadable = std::any_of(diags.diagnostics().begin(), diags.diagnostics().end(),
                                            [](const fuzzy::Diagnostic& d) { return d.id == fuzzy::DiagId::file_unreadable; });
        std::string rendered = text.str();
        if (rendered.empty()) rendered = "the rules could not be loaded";
        return fail(unreadable ? FUZZY_ERROR_FILE : FUZZY_ERROR_RULES, std::move(rendered), message, message_size);
    }
    *engine = new fuzzy_engine{std::move(*compiled)};
    return succeed(message, message_size);
}

fuzzy_status find_index(const fuzzy_engine* engine, const char* name, std::size_t* index, bool input) noexcept {
    return guarded([&]() -> fuzzy_status {
        if (engine == nullptr || name == nullptr || index == nullptr)
            return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'engine', 'name' or 'index' is NULL");
        const auto found = input ? engine->engine.find_input(name) : engine->engine.find_output(name);
        if (!found)
            return fail(FUZZY_ERROR_NOT_FOUND,
                        std::string(input ? "no input named '" : "no output named '") + name + "' in '" +
                            engine->engine.name() + "'");
        *index = *found;
        return succeed();
    });
}

} // namespace

extern "C" {

void fuzzy_load_options_init(fuzzy_load_options* options) {
    if (options == nullptr) return;
    options->dialect = FUZZY_DIALECT_IEC;
    options->resolution = 0;
    options->block = nullptr;
    options->lint = 1;
}

fuzzy_status fuzzy_engine_load_file(const char* path, const fuzzy_load_options* options, fuzzy_engine** engine,
                                    char* message, size_t message_size) {
    return guarded(
        [&]() -> fuzzy_status {
            if (path == nullptr) {
                if (engine != nullptr) *engine = nullptr;
                return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'path' is NULL", message, message_size);
            }
            return load_with(
                [&](fuzzy::SourceManager& sources, fuzzy::DiagnosticBag& diags, const fuzzy::LoadOptions& o) {
                    return fuzzy::load_file(path, sources, diags, o);
                },
                options, engine, message, message_size);
        },
        message, message_size);
}

fuzzy_status fuzzy_engine_load_string(const char* text, size_t length, const char* name,
                                      const fuzzy_load_options* options, fuzzy_engine** engine, char* message,
                                      size_t message_size) {
    return guarded(
        [&]() -> fuzzy_status {
            if (text == nullptr && length > 0) {
                if (engine != nullptr) *engine = nullptr;
                return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'text' is NULL", message, message_size);
            }
            return load_with(
                [&](fuzzy::SourceManager& sources, fuzzy::DiagnosticBag& diags, const fuzzy::LoadOptions& o) {
                    return fuzzy::load_string(std::string(text == nullptr ? "" : text, length),
                                              name == nullptr ? "<string>" : name, sources, diags, o);
                },
                options, engine, message, message_size);
        },
        message, message_size);
}

void fuzzy_engine_free(fuzzy_engine* engine) { delete engine; }

const char* fuzzy_engine_name(const fuzzy_engine* engine) {
    return engine == nullptr ? nullptr : engine->engine.name().c_str();
}

size_t fuzzy_engine_input_count(const fuzzy_engine* engine) {
    return engine == nullptr ? 0 : engine->engine.input_count();
}

size_t fuzzy_engine_output_count(const fuzzy_engine* engine) {
    return engine == nullptr ? 0 : engine->engine.output_count();
}

const char* fuzzy_engine_input_name(const fuzzy_engine* engine, size_t index) {
    if (engine == nullptr || index >= engine->engine.input_count()) return nullptr;
    return engine->engine.input_name(index).c_str();
}

const char* fuzzy_engine_output_name(const fuzzy_engine* engine, size_t index) {
    if (engine == nullptr || index >= engine->engine.output_count()) return nullptr;
    return engine->engine.output_name(index).c_str();
}

fuzzy_status fuzzy_engine_find_input(const fuzzy_engine* engine, const char* name, size_t* index) {
    return find_index(engine, name, index, true);
}

fuzzy_status fuzzy_engine_find_output(const fuzzy_engine* engine, const char* name, size_t* index) {
    return find_index(engine, name, index, false);
}

fuzzy_status fuzzy_workspace_create(const fuzzy_engine* engine, fuzzy_workspace** workspace) {
    return guarded([&]() -> fuzzy_status {
        if (workspace == nullptr) return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'workspace' is NULL");
        *workspace = nullptr;
        if (engine == nullptr) return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'engine' is NULL");
        *workspace = new fuzzy_workspace{engine->engine, fuzzy::Workspace(engine->engine)};
        return succeed();
    });
}

void fuzzy_workspace_free(fuzzy_workspace* workspace) { delete workspace; }

void fuzzy_workspace_reset(fuzzy_workspace* workspace) {
    if (workspace != nullptr) workspace->workspace.reset();
}

fuzzy_status fuzzy_evaluate(const fuzzy_engine* engine, const double* inputs, size_t input_count, double* outputs,
                            size_t output_count, fuzzy_workspace* workspace) {
    return guarded([&]() -> fuzzy_status {
        if (engine == nullptr || workspace == nullptr)
            return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'engine' or 'workspace' is NULL");
        if (&workspace->engine.data() != &engine->engine.data())
            return fail(FUZZY_ERROR_INVALID_ARGUMENT, "the workspace was created for another engine");
        const fuzzy::CompiledEngine& e = engine->engine;
        if (input_count != e.input_count() || output_count != e.output_count())
            return fail(FUZZY_ERROR_SIZE, "expected " + std::to_string(e.input_count()) + " inputs and " +
                                              std::to_string(e.output_count()) + " outputs, got " +
                                              std::to_string(input_count) + " and " + std::to_string(output_count));
        if ((inputs == nullptr && input_count > 0) || (outputs == nullptr && output_count > 0))
            return fail(FUZZY_ERROR_INVALID_ARGUMENT, "'inputs' or 'outputs' is NULL");
        fuzzy::evaluate(e, {inputs, input_count}, {outputs, output_count}, workspace->workspace);
        return succeed();
    });
}

const char* fuzzy_last_error(void) { return last_error.c_str(); }

const char* fuzzy_status_string(int status) {
    // An int, not a fuzzy_status: C may pass any int, and in C++ an enum object holding a value
    // outside its enumerators' range is undefined behaviour (UBSan's -fsanitize=enum caught it).
    switch (status) {
    case FUZZY_OK: return "ok";
    case FUZZY_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case FUZZY_ERROR_FILE: return "the rule file cannot be read";
    case FUZZY_ERROR_RULES: return "the rules have errors";
    case FUZZY_ERROR_NOT_FOUND: return "no such variable";
    case FUZZY_ERROR_SIZE: return "wrong array size";
    case FUZZY_ERROR_OUT_OF_MEMORY: return "out of memory";
    case FUZZY_ERROR_INTERNAL: return "internal error";
    }
    return "unknown status";
}

const char* fuzzy_version_string(void) { return fuzzy::version_string.data(); }

} // extern "C"
