# sources of the eval stage (relative to libfuzzy/)
list(APPEND FUZZY_SOURCES
  src/eval/membership.cpp
  src/eval/defuzzify.cpp
  src/eval/defuzzify_pl.cpp
  src/eval/defuzzify_curved.cpp
  src/eval/model_functions.cpp
  src/eval/evaluate_table.cpp)

# The curved defuzzifier is one large translation unit. At GCC's default budget for inlining across
# a unit (inline-unit-growth, 40 %) the budget ran out, and which of its helpers were inlined moved
# with unrelated code: rounds 6 and 8 of docs/performance.md ("Curved shapes") lost 130 to 700
# instructions per evaluation on the envelope engines to changes in the sums. A budget it does not
# exhaust keeps the choices to GCC's per-function limits.
set_source_files_properties(src/eval/defuzzify_curved.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:--param=inline-unit-growth=400>")
