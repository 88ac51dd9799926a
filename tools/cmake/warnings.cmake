add_library(fuzzy_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(fuzzy_warnings INTERFACE -Wall -Wextra -Wpedantic)
endif()
