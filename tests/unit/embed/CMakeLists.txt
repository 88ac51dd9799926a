fuzzy_add_test(c_api_test SOURCES c_api_test.cpp c_header_check.c)
set_source_files_properties(c_header_check.c PROPERTIES COMPILE_OPTIONS "-std=c99")
fuzzy_add_test(threads_test SOURCES threads_test.cpp)
