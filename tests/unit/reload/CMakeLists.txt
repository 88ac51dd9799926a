fuzzy_add_test(reload_test SOURCES reload_test.cpp)
