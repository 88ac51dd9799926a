add_executable(fuzzyc main.cpp common.cpp check_command.cpp eval_command.cpp explain_command.cpp plot_command.cpp
               bench_command.cpp compile_command.cpp convert_command.cpp
               fmt_command.cpp)
target_link_libraries(fuzzyc PRIVATE fuzzy::fuzzy CLI11::CLI11 svgplot fmt::fmt nlohmann_json::nlohmann_json fuzzy_warnings)

# `fuzzyc bench --vs-fuzzylite` links Debian's fuzzylite when present (benchmarks only, never the library).
find_library(FUZZYLITE_LIBRARY NAMES fuzzylite)
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h)
if(FUZZYLITE_LIBRARY AND FUZZYLITE_INCLUDE_DIR)
  target_compile_definitions(fuzzyc PRIVATE FUZZYC_WITH_FUZZYLITE)
  target_include_directories(fuzzyc SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
  target_link_libraries(fuzzyc PRIVATE ${FUZZYLITE_LIBRARY})
endif()

if(FUZZY_INSTALL)
  install(TARGETS fuzzyc RUNTIME DESTINATION bin)
endif()
