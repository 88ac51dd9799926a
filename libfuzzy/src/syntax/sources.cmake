# sources of the syntax stage (relative to libfuzzy/)
list(APPEND FUZZY_SOURCES src/syntax/parse.cpp src/syntax/prepare.cpp src/syntax/grammar.cpp)
