# sources of the embedding layer: the C interface and hot reload (relative to libfuzzy/)
list(APPEND FUZZY_SOURCES src/c_api.cpp src/reload.cpp)
