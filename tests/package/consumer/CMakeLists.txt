# A separate project, built by tests/package/run_package_test.cmake against an installed libfuzzy.
cmake_minimum_required(VERSION 3.25)
project(fuzzy_consumer LANGUAGES C CXX)

find_package(fuzzy 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fuzzy::fuzzy)

# The C example of the source tree (examples/embed_c/main.c), built as a C program.
set(FUZZY_EXAMPLE_C "" CACHE FILEPATH "examples/embed_c/main.c of the libfuzzy sources")
if(FUZZY_EXAMPLE_C)
  add_executable(consumer_c ${FUZZY_EXAMPLE_C})
  set_target_properties(consumer_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_link_libraries(consumer_c PRIVATE fuzzy::fuzzy)
endif()
