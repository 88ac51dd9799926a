# libauv: the 6-DOF REMUS-100 vehicle, sensors, bottom profiles, controllers and simulator.
file(GLOB AUV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(AUV_SOURCES)
  add_library(auv ${AUV_SOURCES})
  add_library(fuzzy::auv ALIAS auv)
  target_include_directories(auv PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_compile_features(auv PUBLIC cxx_std_20)
  target_link_libraries(auv PUBLIC Eigen3::Eigen fuzzy::fuzzy PRIVATE nlohmann_json::nlohmann_json fmt::fmt fuzzy_warnings)
endif()
