# libFuzzer target over parse + check + compile + evaluate (FUZZY_BUILD_FUZZERS, clang only).
# The whole build is instrumented: libfuzzy for coverage and ASan/UBSan, every executable links the
# sanitizer runtimes. tools/fuzz.sh configures a separate build directory for it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FUZZY_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()
set(FUZZY_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(fuzzy PRIVATE -fsanitize=fuzzer-no-link ${FUZZY_SANITIZERS})
target_link_options(fuzzy INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)

add_executable(fuzz_load fuzz_load.cpp)
target_compile_options(fuzz_load PRIVATE -fsanitize=fuzzer ${FUZZY_SANITIZERS})
target_link_options(fuzz_load PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_load PRIVATE fuzzy::fuzzy fuzzy_warnings)
