find_package(GTest REQUIRED)
include(GoogleTest)

# Where the shared corpus lives (conformance tests skip with a message when it is absent).
get_filename_component(FUZZY_DEFAULT_SHARED ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
set(FUZZY_SHARED_DIR ${FUZZY_DEFAULT_SHARED} CACHE PATH "The shared/ folder with corpus/ and auv/")

# Each test's time limit: a guard against hangs, not a speed check. The sanitizer builds
# (tools/sanitize.sh) raise it: ASan + UBSan run the CLI-over-the-corpus test 10-20x slower.
set(FUZZY_TEST_TIMEOUT 300 CACHE STRING "Seconds before ctest stops a test")

# fuzzy_add_test(NAME SOURCES... [LIBS ...]) — one gtest executable, discovered test by test.
function(fuzzy_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fuzzy::fuzzy GTest::gtest_main GTest::gmock fuzzy_warnings ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libfuzzy/src ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FUZZY_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FUZZY_SHARED_DIR="${FUZZY_SHARED_DIR}"
    FUZZY_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${FUZZY_TEST_TIMEOUT})
endfunction()

if(FUZZY_BUILD_TESTS)
  # Each area owns a CMakeLists.txt under unit/<area>/ (and golden/, conformance/, ...).
  file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/golden
       ${CMAKE_CURRENT_SOURCE_DIR}/conformance ${CMAKE_CURRENT_SOURCE_DIR}/oracle ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_SOURCE_DIR}/package)
  foreach(dir ${test_dirs})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
if(FUZZY_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
