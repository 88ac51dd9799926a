fuzzy_add_test(syntax_test SOURCES parse_test.cpp error_test.cpp corpus_test.cpp golden_test.cpp)
