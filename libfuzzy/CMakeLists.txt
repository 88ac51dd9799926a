add_library(fuzzy)
add_library(fuzzy::fuzzy ALIAS fuzzy)

# Each stage lists its own sources in src/<stage>/sources.cmake (FUZZY_SOURCES, relative to this dir).
set(FUZZY_SOURCES src/source.cpp src/diagnostic.cpp src/diagnostic_render.cpp src/model.cpp)
foreach(stage syntax semantic compile eval io)
  include(${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/sources.cmake OPTIONAL)
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/src/embed.cmake)
target_sources(fuzzy PRIVATE ${FUZZY_SOURCES})

file(GLOB_RECURSE FUZZY_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h ${CMAKE_CURRENT_SOURCE_DIR}/include/*.def)
target_sources(fuzzy PUBLIC FILE_SET HEADERS BASE_DIRS include FILES ${FUZZY_PUBLIC_HEADERS})
target_include_directories(fuzzy PRIVATE src)
target_compile_features(fuzzy PUBLIC cxx_std_20)
# Header-only private dependencies stay out of the exported interface. fmt and Threads are compiled
# libraries: a static libfuzzy exports them as $<LINK_ONLY:...>, so fuzzyConfig.cmake finds them.
target_link_libraries(fuzzy PRIVATE $<BUILD_INTERFACE:Boost::headers> fmt::fmt Threads::Threads
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:fuzzy_warnings>)
set_target_properties(fuzzy PROPERTIES POSITION_INDEPENDENT_CODE ON)
