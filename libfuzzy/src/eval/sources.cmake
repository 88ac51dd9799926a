# sources of the eval stage (relative to libfuzzy/)
list(APPEND FUZZY_SOURCES
  src/eval/membership.cpp
  src/eval/defuzzify.cpp
  src/eval/defuzzify_pl.cpp
  src/eval/defuzzify_curved.cpp
  src/eval/model_functions.cpp
  src/eval/evaluate_table.cpp)
