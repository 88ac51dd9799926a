# libauv: the 6-DOF REMUS-100 vehicle, sensors, bottom profiles, controllers and simulator.
file(GLOB AUV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(AUV_SOURCES)
  add_library(auv ${AUV_SOURCES})
  add_library(fuzzy::auv ALIAS auv)
  target_include_directories(auv PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_compile_features(auv PUBLIC cxx_std_20)
  target_link_libraries(auv PUBLIC Eigen3::Eigen fuzzy::fuzzy PRIVATE nlohmann_json::nlohmann_json fmt::fmt fuzzy_warnings)
  # The vehicle data file is found next to the executable first; the source tree is the fallback.
  target_compile_definitions(auv PRIVATE AUV_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(FUZZY_INSTALL)
    install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/data/remus100.json DESTINATION share/fuzzyc/auv)
  endif()
endif()
