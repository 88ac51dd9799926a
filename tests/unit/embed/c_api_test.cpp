// SPDX-License-Identifier: MIT
// The C interface: statuses, messages, and that nothing throws across the boundary.
#include <fuzzy/fuzzy.h>
#include <fuzzy/version.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

extern "C" int fuzzy_c_header_check(const char* path, double service, double food, double* tip);

namespace {

const std::string tipper_path = std::string(FUZZY_SOURCE_DIR) + "/rules/tipper.fcl";

struct EngineDeleter {
    void operator()(fuzzy_engine* e) const { fuzzy_engine_free(e); }
};
struct WorkspaceDeleter {
    void operator()(fuzzy_workspace* w) const { fuzzy_workspace_free(w); }
};
using EnginePtr = std::unique_ptr<fuzzy_engine, EngineDeleter>;
using WorkspacePtr = std::unique_ptr<fuzzy_workspace, WorkspaceDeleter>;

EnginePtr load_tipper() {
    fuzzy_engine* engine = nullptr;
    char message[4096];
    const fuzzy_status status = fuzzy_engine_load_file(tipper_path.c_str(), nullptr, &engine, message, sizeof message);
    EXPECT_EQ(status, FUZZY_OK) << message;
    return EnginePtr(engine);
}

const char* broken = "FUNCTION_BLOCK b\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n"
                     "FUZZIFY x TERM low := (0, 1) (1, 0); END_FUZZIFY\n"
                     "DEFUZZIFY y TERM a := 1; METHOD : COGS; END_DEFUZZIFY\n"
                     "RULEBLOCK r RULE 1 : IF x IS lwo THEN y IS a; END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";

} // namespace

TEST(CApi, FromCEvaluatesTipper) {
    double tip = 0;
    ASSERT_EQ(fuzzy_c_header_check(tipper_path.c_str(), 3.0, 7.0, &tip), 0) << fuzzy_last_error();
    EXPECT_NEAR(tip, 11.7015706806, 1e-9);
}

TEST(CApi, NamesCountsAndLookup) {
    const EnginePtr engine = load_tipper();
    ASSERT_TRUE(engine);
    EXPECT_STREQ(fuzzy_engine_name(engine.get()), "tipper");
    ASSERT_EQ(fuzzy_engine_input_count(engine.get()), 2u);
    ASSERT_EQ(fuzzy_engine_output_count(engine.get()), 1u);
    EXPECT_STREQ(fuzzy_engine_input_name(engine.get(), 0), "service");
    EXPECT_STREQ(fuzzy_engine_input_name(engine.get(), 1), "food");
    EXPECT_STREQ(fuzzy_engine_output_name(engine.get(), 0), "tip");
    EXPECT_EQ(fuzzy_engine_input_name(engine.get(), 2), nullptr);
    EXPECT_EQ(fuzzy_engine_output_name(engine.get(), 1), nullptr);
    std::size_t index = 99;
    EXPECT_EQ(fuzzy_engine_find_input(engine.get(), "food", &index), FUZZY_OK);
    EXPECT_EQ(index, 1u);
    EXPECT_EQ(fuzzy_engine_find_output(engine.get(), "tip", &index), FUZZY_OK);
    EXPECT_EQ(index, 0u);
    EXPECT_EQ(fuzzy_engine_find_input(engine.get(), "tip", &index), FUZZY_ERROR_NOT_FOUND);
    EXPECT_NE(std::string(fuzzy_last_error()).find("'tip'"), std::string::npos) << fuzzy_last_error();
    EXPECT_EQ(fuzzy_engine_find_input(engine.get(), nullptr, &index), FUZZY_ERROR_INVALID_ARGUMENT);
}

TEST(CApi, EvaluateChecksItsArguments) {
    const EnginePtr engine = load_tipper();
    ASSERT_TRUE(engine);
    fuzzy_workspace* raw = nullptr;
    ASSERT_EQ(fuzzy_workspace_create(engine.get(), &raw), FUZZY_OK);
    const WorkspacePtr ws(raw);
    double in[2] = {3, 7}, out[1] = {0};
    EXPECT_EQ(fuzzy_evaluate(engine.get(), in, 2, out, 1, ws.get()), FUZZY_OK);
    EXPECT_NEAR(out[0], 11.7015706806, 1e-9);
    EXPECT_STREQ(fuzzy_last_error(), "");
    EXPECT_EQ(fuzzy_evaluate(engine.get(), in, 1, out, 1, ws.get()), FUZZY_ERROR_SIZE);
    EXPECT_NE(std::string(fuzzy_last_error()).find("expected 2 inputs"), std::string::npos);
    EXPECT_EQ(fuzzy_evaluate(engine.get(), nullptr, 2, out, 1, ws.get()), FUZZY_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(fuzzy_evaluate(nullptr, in, 2, out, 1, ws.get()), FUZZY_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(fuzzy_evaluate(engine.get(), in, 2, out, 1, nullptr), FUZZY_ERROR_INVALID_ARGUMENT);

    // A workspace made for another engine (even one from the same file) is refused.
    const EnginePtr other = load_tipper();
    EXPECT_EQ(fuzzy_evaluate(other.get(), in, 2, out, 1, ws.get()), FUZZY_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(fuzzy_last_error()).find("another engine"), std::string::npos);
}

TEST(CApi, WorkspaceOutlivesItsEngine) {
    EnginePtr engine = load_tipper();
    ASSERT_TRUE(engine);
    fuzzy_workspace* raw = nullptr;
    ASSERT_EQ(fuzzy_workspace_create(engine.get(), &raw), FUZZY_OK);
    const WorkspacePtr ws(raw);
    engine.reset();
    fuzzy_workspace_reset(ws.get()); // still valid memory
    SUCCEED();
}

TEST(CApi, BrokenRulesGiveRenderedDiagnostics) {
    fuzzy_engine* engine = reinterpret_cast<fuzzy_engine*>(&engine); // must be overwritten with NULL
    char message[4096];
    const fuzzy_status status =
        fuzzy_engine_load_string(broken, std::strlen(broken), "broken.fcl", nullptr, &engine, message, sizeof message);
    EXPECT_EQ(status, FUZZY_ERROR_RULES);
    EXPECT_EQ(engine, nullptr);
    const std::string text = message;
    EXPECT_NE(text.find("broken.fcl:6:"), std::string::npos) << text;
    EXPECT_NE(text.find("error:"), std::string::npos) << text;
    EXPECT_EQ(text, std::string(fuzzy_last_error()));
}

TEST(CApi, MessageIsTruncatedAndTerminated) {
    fuzzy_engine* engine = nullptr;
    char message[8];
    std::memset(message, 'x', sizeof message);
    EXPECT_EQ(fuzzy_engine_load_string(broken, std::strlen(broken), "broken.fcl", nullptr, &engine, message, 8),
              FUZZY_ERROR_RULES);
    EXPECT_EQ(std::strlen(message), 7u);
    EXPECT_EQ(std::string(fuzzy_last_error()).substr(0, 7), std::string(message));
    // No buffer at all is fine too.
    EXPECT_EQ(fuzzy_engine_load_string(broken, std::strlen(broken), nullptr, nullptr, &engine, nullptr, 0),
              FUZZY_ERROR_RULES);
    EXPECT_NE(std::string(fuzzy_last_error()).find("<string>"), std::string::npos) << fuzzy_last_error();
}

TEST(CApi, MissingFileAndBadArguments) {
    fuzzy_engine* engine = nullptr;
    char message[1024];
    EXPECT_EQ(fuzzy_engine_load_file("/nonexistent/rules.fcl", nullptr, &engine, message, sizeof message),
              FUZZY_ERROR_FILE);
    EXPECT_NE(std::string(message).find("/nonexistent/rules.fcl"), std::string::npos) << message;
    EXPECT_EQ(fuzzy_engine_load_file(nullptr, nullptr, &engine, message, sizeof message), FUZZY_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(fuzzy_engine_load_file(tipper_path.c_str(), nullptr, nullptr, message, sizeof message),
              FUZZY_ERROR_INVALID_ARGUMENT);
    fuzzy_load_options options;
    fuzzy_load_options_init(&options);
    options.dialect = 42;
    EXPECT_EQ(fuzzy_engine_load_file(tipper_path.c_str(), &options, &engine, message, sizeof message),
              FUZZY_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(engine, nullptr);
    options.dialect = FUZZY_DIALECT_IEC;
    options.block = "nosuchblock";
    EXPECT_EQ(fuzzy_engine_load_file(tipper_path.c_str(), &options, &engine, message, sizeof message),
              FUZZY_ERROR_RULES);
    EXPECT_NE(std::string(message).find("nosuchblock"), std::string::npos) << message;
    fuzzy_engine_free(nullptr);
    fuzzy_workspace_free(nullptr);
    fuzzy_workspace_reset(nullptr);
    EXPECT_EQ(fuzzy_engine_input_count(nullptr), 0u);
    EXPECT_EQ(fuzzy_workspace_create(nullptr, nullptr), FUZZY_ERROR_INVALID_ARGUMENT);
}

TEST(CApi, ResolutionOptionSelectsSampling) {
    fuzzy_load_options options;
    fuzzy_load_options_init(&options);
    options.resolution = 100;
    fuzzy_engine* raw = nullptr;
    ASSERT_EQ(fuzzy_engine_load_file(tipper_path.c_str(), &options, &raw, nullptr, 0), FUZZY_OK) << fuzzy_last_error();
    const EnginePtr engine(raw);
    fuzzy_workspace* ws_raw = nullptr;
    ASSERT_EQ(fuzzy_workspace_create(engine.get(), &ws_raw), FUZZY_OK);
    const WorkspacePtr ws(ws_raw);
    double in[2] = {3, 7}, out[1];
    ASSERT_EQ(fuzzy_evaluate(engine.get(), in, 2, out, 1, ws.get()), FUZZY_OK);
    // fuzzylite 6.0 at 100 midpoint samples (the same number as tests/conformance/engine_test.cpp).
    EXPECT_NEAR(out[0], 11.7021031208, 1e-9);
}

TEST(CApi, StatusStringsAndVersion) {
    EXPECT_STREQ(fuzzy_status_string(FUZZY_OK), "ok");
    EXPECT_STREQ(fuzzy_status_string(FUZZY_ERROR_RULES), "the rules have errors");
    EXPECT_STREQ(fuzzy_status_string(99), "unknown status");
    EXPECT_STREQ(fuzzy_status_string(-1), "unknown status");
    EXPECT_EQ(std::string(fuzzy_version_string()), std::string(fuzzy::version_string));
}
