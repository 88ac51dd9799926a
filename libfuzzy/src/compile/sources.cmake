# sources of the compile stage and the compiled evaluator (relative to libfuzzy/)
list(APPEND FUZZY_SOURCES src/compile/compile.cpp src/compile/load.cpp src/eval/evaluate.cpp src/eval/workspace.cpp
     src/eval/kernels.cpp src/eval/inspect.cpp
     src/compile/lookup_table.cpp)
