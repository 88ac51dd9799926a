# svgplot: a small dependency-free SVG plot writer shared by fuzzyc and auv-sim.
add_library(svgplot STATIC svgplot.cpp)
target_include_directories(svgplot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(svgplot PUBLIC cxx_std_20)
target_link_libraries(svgplot PRIVATE fmt::fmt fuzzy_warnings)
