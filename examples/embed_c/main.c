/* SPDX-License-Identifier: MIT */
/* Embedding libfuzzy from C: load a rule file, look the variables up once, evaluate by index.
 * Run from the repository root:  build/examples/embed_c/embed_c_example [rules/tipper.fcl [service food]] */
#include <fuzzy/fuzzy.h>

#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
    const char* path = argc > 1 ? argv[1] : "rules/tipper.fcl";
    const double service_value = argc > 2 ? atof(argv[2]) : 3.0;
    const double food_value = argc > 3 ? atof(argv[3]) : 7.0;
    char message[4096];
    fuzzy_engine* engine = NULL;
    fuzzy_workspace* workspace = NULL;
    size_t service, food, tip;
    double in[2], out[1];
    fuzzy_status status;

    /* NULL options: the IEC dialect, exact defuzzification, the first function block. */
    status = fuzzy_engine_load_file(path, NULL, &engine, message, sizeof message);
    if (status != FUZZY_OK) {
        fprintf(stderr, "%s (%s)\n%s", path, fuzzy_status_string(status), message);
        return 1;
    }
    if (fuzzy_engine_find_input(engine, "service", &service) != FUZZY_OK ||
        fuzzy_engine_find_input(engine, "food", &food) != FUZZY_OK ||
        fuzzy_engine_find_output(engine, "tip", &tip) != FUZZY_OK || fuzzy_engine_input_count(engine) != 2 ||
        fuzzy_engine_output_count(engine) != 1) {
        fprintf(stderr, "%s: %s\n", path, fuzzy_last_error());
        fuzzy_engine_free(engine);
        return 1;
    }
    if (fuzzy_workspace_create(engine, &workspace) != FUZZY_OK) {
        fprintf(stderr, "%s\n", fuzzy_last_error());
        fuzzy_engine_free(engine);
        return 1;
    }

    in[service] = service_value;
    in[food] = food_value;
    status = fuzzy_evaluate(engine, in, 2, out, 1, workspace);
    if (status == FUZZY_OK)
        printf("%s: service = %g, food = %g -> tip = %.10f\n", fuzzy_engine_name(engine), in[service], in[food],
               out[tip]);
    else
        fprintf(stderr, "%s\n", fuzzy_last_error());

    /* The non-throwing path reports mistakes as rendered diagnostics in the message buffer. */
    {
        static const char broken[] = "FUNCTION_BLOCK broken\n"
                                     "VAR_INPUT x : REAL; END_VAR\n"
                                     "VAR_OUTPUT y : REAL; END_VAR\n"
                                     "FUZZIFY x TERM low := (0, 1) (1, 0); END_FUZZIFY\n"
                                     "DEFUZZIFY y TERM a := 1; METHOD : COGS; END_DEFUZZIFY\n"
                                     "RULEBLOCK r RULE 1 : IF x IS lwo THEN y IS a; END_RULEBLOCK\n"
                                     "END_FUNCTION_BLOCK\n";
        fuzzy_engine* bad = NULL;
        if (fuzzy_engine_load_string(broken, sizeof broken - 1, "broken.fcl", NULL, &bad, message, sizeof message) !=
            FUZZY_OK)
            printf("a broken rule file is reported, not fatal:\n%s", message);
        fuzzy_engine_free(bad);
    }

    fuzzy_workspace_free(workspace);
    fuzzy_engine_free(engine);
    return status == FUZZY_OK ? 0 : 1;
}
