# cmake -P driver of the package test (see CMakeLists.txt next to it).
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " shown "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${shown}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# 1. Install the current build into a scratch prefix.
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
# Only the library's component: the test does not depend on which tools were built.
run(${CMAKE_COMMAND} --install ${FUZZY_BUILD_DIR} --prefix ${prefix} --component fuzzy_development ${config_args})
message(STATUS "installed into ${prefix}")

# 2. Configure and build the consumer against it, and nothing else of this source tree.
set(build_type ${CONFIG})
if(NOT build_type)
  set(build_type Release)
endif()
run(${CMAKE_COMMAND} -S ${FUZZY_SOURCE_DIR}/tests/package/consumer -B ${consumer_build} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=${build_type} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_C_FLAGS=${C_FLAGS}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}"
    -DFUZZY_EXAMPLE_C=${FUZZY_SOURCE_DIR}/examples/embed_c/main.c)
run(${CMAKE_COMMAND} --build ${consumer_build} ${config_args})

# 3. Run both programs on the tipper.
set(rules ${FUZZY_SOURCE_DIR}/rules/tipper.fcl)
find_program(cpp_consumer NAMES consumer PATHS ${consumer_build} ${consumer_build}/${build_type} NO_DEFAULT_PATH REQUIRED)
find_program(c_consumer NAMES consumer_c PATHS ${consumer_build} ${consumer_build}/${build_type} NO_DEFAULT_PATH REQUIRED)
run(${cpp_consumer} ${rules})
message(STATUS "consumer: ${run_output}")
run(${c_consumer} ${rules} 3 7)
if(NOT run_output MATCHES "tip = 11\\.7015706806")
  message(FATAL_ERROR "the C consumer printed:\n${run_output}")
endif()
message(STATUS "consumer_c: ${run_output}")

# 4. pkg-config: compile and link the C example with nothing but `pkg-config --cflags --libs --static fuzzy`.
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} "")
  file(GLOB_RECURSE pc_files ${prefix}/*/fuzzy.pc)
  list(GET pc_files 0 pc_file)
  get_filename_component(pc_dir ${pc_file} DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} ${pc_dir})
  run(${PKG_CONFIG} --cflags fuzzy)
  string(STRIP "${run_output}" cflags)
  run(${PKG_CONFIG} --libs --static fuzzy)
  string(STRIP "${run_output}" libs)
  separate_arguments(cflags UNIX_COMMAND "${cflags}")
  separate_arguments(libs UNIX_COMMAND "${libs}")
  separate_arguments(c_flags_list UNIX_COMMAND "${C_FLAGS} ${LINKER_FLAGS}")
  set(exe ${WORK_DIR}/pkgconfig_c_example)
  if(LINKER_FLAGS MATCHES "-fsanitize")
    # A sanitized libfuzzy also needs the sanitizers' C++ runtimes (UBSan's vptr check), which only
    # the C++ driver links: compile the C file as C, link with the C++ driver (docs/embedding.md).
    separate_arguments(cxx_flags_list UNIX_COMMAND "${CXX_FLAGS} ${LINKER_FLAGS}")
    run(${C_COMPILER} -std=c99 ${c_flags_list} ${cflags} -c ${FUZZY_SOURCE_DIR}/examples/embed_c/main.c -o ${exe}.o)
    run(${CXX_COMPILER} ${cxx_flags_list} ${exe}.o -o ${exe} ${libs})
  else()
    run(${C_COMPILER} -std=c99 ${c_flags_list} ${cflags} ${FUZZY_SOURCE_DIR}/examples/embed_c/main.c -o ${exe} ${libs})
  endif()
  run(${exe} ${rules} 3 7)
  if(NOT run_output MATCHES "tip = 11\\.7015706806")
    message(FATAL_ERROR "the pkg-config-built C example printed:\n${run_output}")
  endif()
  message(STATUS "pkg-config C example: ${run_output}")
else()
  message(STATUS "pkg-config not found: skipped the pkg-config build")
endif()
