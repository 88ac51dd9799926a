add_executable(embed_c_example main.c)
set_target_properties(embed_c_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(embed_c_example PRIVATE fuzzy::fuzzy fuzzy_warnings)
