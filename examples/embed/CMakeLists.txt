add_executable(embed_example main.cpp)
target_link_libraries(embed_example PRIVATE fuzzy::fuzzy fuzzy_warnings)
