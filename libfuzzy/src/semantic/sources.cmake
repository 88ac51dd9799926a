# sources of the semantic stage (relative to libfuzzy/)
list(APPEND FUZZY_SOURCES
  src/semantic/check.cpp
  src/semantic/context.cpp
  src/semantic/intervals.cpp
  src/semantic/lint.cpp
  src/semantic/model_lint.cpp
  src/semantic/names.cpp
  src/semantic/rules.cpp
  src/semantic/terms.cpp)
