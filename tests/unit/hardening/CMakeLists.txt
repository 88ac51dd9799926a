fuzzy_add_test(hardening_test SOURCES hardening_test.cpp)
