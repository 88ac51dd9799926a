if(TARGET auv)
  fuzzy_add_test(auv_vehicle_test SOURCES vehicle_test.cpp LIBS auv)
  fuzzy_add_test(auv_mission_test SOURCES mission_test.cpp LIBS auv)
endif()
