/* SPDX-License-Identifier: MIT */
#ifndef FUZZY_FUZZY_H
#define FUZZY_FUZZY_H

/*
 * The C interface of libfuzzy, for C controllers and other languages' FFIs (docs/embedding.md).
 *
 *   fuzzy_engine* engine = NULL;
 *   char message[1024];
 *   if (fuzzy_engine_load_file("rules/tipper.fcl", NULL, &engine, message, sizeof message) != FUZZY_OK) {
 *       fputs(message, stderr);   // the rendered diagnostics, as the fuzzyc CLI prints them
 *       return 1;
 *   }
 *   size_t service, food, tip;
 *   fuzzy_engine_find_input(engine, "service", &service);   // look names up once
 *   fuzzy_engine_find_input(engine, "food", &food);
 *   fuzzy_engine_find_output(engine, "tip", &tip);
 *   fuzzy_workspace* ws = NULL;
 *   fuzzy_workspace_create(engine, &ws);                     // one per thread
 *   double in[2], out[1];
 *   in[service] = 3.0; in[food] = 7.0;
 *   fuzzy_evaluate(engine, in, 2, out, 1, ws);
 *   fuzzy_workspace_free(ws);
 *   fuzzy_engine_free(engine);
 *
 * Rules of the boundary:
 * - No C++ exception ever crosses it: every function catches everything and returns a status.
 * - Every failing call stores its message for the calling thread (fuzzy_last_error); the functions
 *   that take a `message` buffer also copy it there, truncated to `message_size` bytes and always
 *   NUL-terminated (a NULL buffer or a size of 0 is allowed).
 * - An engine is immutable: any number of threads may evaluate one engine at the same time, each
 *   with its own workspace. A workspace is used by one thread at a time.
 * - A workspace keeps what it needs of its engine alive, but it must only be passed to
 *   fuzzy_evaluate together with the engine it was created for.
 * - Strings returned by the library are UTF-8 and stay valid as long as the object they came from.
 */

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fuzzy_engine fuzzy_engine;
typedef struct fuzzy_workspace fuzzy_workspace;

typedef enum fuzzy_status {
    FUZZY_OK = 0,
    FUZZY_ERROR_INVALID_ARGUMENT = 1, /* a NULL pointer, an unknown dialect, a workspace of another engine */
    FUZZY_ERROR_FILE = 2,             /* the rule file cannot be read */
    FUZZY_ERROR_RULES = 3,            /* the rules have errors: the message holds the rendered diagnostics */
    FUZZY_ERROR_NOT_FOUND = 4,        /* no input or output with that name */
    FUZZY_ERROR_SIZE = 5,             /* an array length differs from the engine's input or output count */
    FUZZY_ERROR_OUT_OF_MEMORY = 6,
    FUZZY_ERROR_INTERNAL = 7          /* a bug in libfuzzy: please report it with the message */
} fuzzy_status;

typedef enum fuzzy_dialect {
    FUZZY_DIALECT_IEC = 0,         /* IEC 61131-7 */
    FUZZY_DIALECT_JFUZZYLOGIC = 1, /* jFuzzyLogic's meaning where the dialects disagree */
    FUZZY_DIALECT_FUZZYLITE = 2    /* fuzzylite's meaning where the dialects disagree */
} fuzzy_dialect;

typedef struct fuzzy_load_options {
    int dialect; /* a fuzzy_dialect value; FUZZY_DIALECT_IEC by default (an int, so any value a caller
                    passes is defined to read: unknown values are FUZZY_ERROR_INVALID_ARGUMENT) */
    uint32_t resolution;   /* fuzzylite-compatible sampling of integral defuzzifiers; 0 = exact (default) */
    const char* block;     /* which FUNCTION_BLOCK to compile; NULL or "" = the first (default) */
    int lint;              /* non-zero: run the lint checks (default 1); warnings never stop loading */
} fuzzy_load_options;

/* Fills `options` with the defaults. Passing NULL options to the load functions means the same. */
void fuzzy_load_options_init(fuzzy_load_options* options);

/* Parses, checks and compiles a rule file. On success *engine receives a new engine (free it with
 * fuzzy_engine_free); on failure *engine is set to NULL and `message` receives the diagnostics. */
fuzzy_status fuzzy_engine_load_file(const char* path, const fuzzy_load_options* options, fuzzy_engine** engine,
                                    char* message, size_t message_size);
/* The same from `length` bytes of text in memory; `name` names it in diagnostics (NULL = "<string>"). */
fuzzy_status fuzzy_engine_load_string(const char* text, size_t length, const char* name,
                                      const fuzzy_load_options* options, fuzzy_engine** engine, char* message,
                                      size_t message_size);
/* Frees an engine (NULL is allowed). */
void fuzzy_engine_free(fuzzy_engine* engine);

/* The function block's name. */
const char* fuzzy_engine_name(const fuzzy_engine* engine);
size_t fuzzy_engine_input_count(const fuzzy_engine* engine);
size_t fuzzy_engine_output_count(const fuzzy_engine* engine);
/* Names in the order of the evaluate arrays; NULL when the index is out of range. */
const char* fuzzy_engine_input_name(const fuzzy_engine* engine, size_t index);
const char* fuzzy_engine_output_name(const fuzzy_engine* engine, size_t index);
/* Index of an input (output) by name, for the evaluate arrays; FUZZY_ERROR_NOT_FOUND when absent. */
fuzzy_status fuzzy_engine_find_input(const fuzzy_engine* engine, const char* name, size_t* index);
fuzzy_status fuzzy_engine_find_output(const fuzzy_engine* engine, const char* name, size_t* index);

/* Scratch memory for evaluating `engine` (allocated once, here). */
fuzzy_status fuzzy_workspace_create(const fuzzy_engine* engine, fuzzy_workspace** workspace);
/* Frees a workspace (NULL is allowed). */
void fuzzy_workspace_free(fuzzy_workspace* workspace);
/* Forgets the previous outputs (outputs with DEFAULT := NC start from their default again). */
void fuzzy_workspace_reset(fuzzy_workspace* workspace);

/* Evaluates: `inputs` in input order (input_count values), `outputs` in output order. Allocates
 * nothing. An output whose rules do not fire gets its DEFAULT (NaN unless the file gives one). */
fuzzy_status fuzzy_evaluate(const fuzzy_engine* engine, const double* inputs, size_t input_count, double* outputs,
                            size_t output_count, fuzzy_workspace* workspace);

/* The message of the calling thread's last failed call ("" when none); valid until its next call. */
const char* fuzzy_last_error(void);
/* A short English description of a status, e.g. "the rules have errors"; "unknown status" for any
   other value (an int, so any value a caller passes is defined to read, in C and in C++). */
const char* fuzzy_status_string(int status);
/* The library version, e.g. "0.1.0". */
const char* fuzzy_version_string(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* FUZZY_FUZZY_H */
