# The examples run as tests too (from the repository root, as their comments say).
foreach(example embed_example embed_c_example)
  if(TARGET ${example})
    add_test(NAME examples.${example} COMMAND ${example} rules/tipper.fcl WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(examples.${example} PROPERTIES PASS_REGULAR_EXPRESSION "tip = 11\\.7015706806")
  endif()
endforeach()

if(NOT FUZZY_INSTALL)
  return()
endif()
# The package test: install this build into a scratch prefix, build tests/package/consumer/ against
# it with find_package(fuzzy CONFIG REQUIRED), run it; then compile the C example with pkg-config.
find_program(FUZZY_PKG_CONFIG pkg-config)
add_test(NAME package.install_and_consume
         COMMAND ${CMAKE_COMMAND}
                 -DFUZZY_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DFUZZY_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONFIG=$<CONFIG>
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DC_COMPILER=${CMAKE_C_COMPILER}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DC_FLAGS=${CMAKE_C_FLAGS}"
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -DPKG_CONFIG=${FUZZY_PKG_CONFIG}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_package_test.cmake)
set_tests_properties(package.install_and_consume PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

