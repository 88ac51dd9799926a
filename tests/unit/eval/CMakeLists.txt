fuzzy_add_test(eval_membership_test SOURCES membership_test.cpp)
fuzzy_add_test(eval_fast_pow_test SOURCES fast_pow_test.cpp)
fuzzy_add_test(eval_norms_test SOURCES norms_test.cpp)
fuzzy_add_test(eval_defuzzify_test SOURCES defuzzify_test.cpp)
fuzzy_add_test(eval_defuzzify_pl_test SOURCES defuzzify_pl_test.cpp)
fuzzy_add_test(eval_defuzzify_curved_test SOURCES defuzzify_curved_test.cpp)
fuzzy_add_test(eval_fuzzylite_cli_test SOURCES fuzzylite_cli_test.cpp)

# Optional: compare shapes and sampled defuzzifiers with the fuzzylite 6 library itself
# (Debian's libfuzzylite-dev). Only this test links it.
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h)
find_library(FUZZYLITE_LIBRARY NAMES fuzzylite)
if(FUZZYLITE_INCLUDE_DIR AND FUZZYLITE_LIBRARY)
  fuzzy_add_test(eval_fuzzylite_library_test SOURCES fuzzylite_library_test.cpp LIBS ${FUZZYLITE_LIBRARY})
  target_include_directories(eval_fuzzylite_library_test SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
endif()
