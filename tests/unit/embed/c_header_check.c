/* SPDX-License-Identifier: MIT */
/* Proves fuzzy.h is C99 (compiled as C with -Wpedantic) and that the C ABI links from C. */
#include <fuzzy/fuzzy.h>

#include <string.h>

int fuzzy_c_header_check(const char* path, double service, double food, double* tip) {
    fuzzy_load_options options;
    fuzzy_engine* engine = NULL;
    fuzzy_workspace* workspace = NULL;
    double in[2];
    size_t i_service = 0, i_food = 0, i_tip = 0;
    int result = 1;
    fuzzy_load_options_init(&options);
    if (fuzzy_engine_load_file(path, &options, &engine, NULL, 0) != FUZZY_OK) return 1;
    if (fuzzy_engine_find_input(engine, "service", &i_service) == FUZZY_OK &&
        fuzzy_engine_find_input(engine, "food", &i_food) == FUZZY_OK &&
        fuzzy_engine_find_output(engine, "tip", &i_tip) == FUZZY_OK && i_tip == 0 &&
        fuzzy_workspace_create(engine, &workspace) == FUZZY_OK) {
        in[i_service] = service;
        in[i_food] = food;
        if (fuzzy_evaluate(engine, in, 2, tip, 1, workspace) == FUZZY_OK && strlen(fuzzy_last_error()) == 0) result = 0;
    }
    fuzzy_workspace_free(workspace);
    fuzzy_engine_free(engine);
    return result;
}
