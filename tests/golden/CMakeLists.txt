# Golden tests: each folder holds inputs, their expected outputs and a runner
# (FUZZY_UPDATE_GOLDEN=1 rewrites the expected files; review the diff).
file(GLOB golden_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${golden_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
