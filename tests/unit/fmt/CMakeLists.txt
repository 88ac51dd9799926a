fuzzy_add_test(fmt_test SOURCES fmt_test.cpp)
