# Install rules and the CMake/pkg-config package of libfuzzy (tests/package/ consumes the result).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FUZZY_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzy CACHE STRING
    "Where fuzzyConfig.cmake is installed, relative to the prefix")
mark_as_advanced(FUZZY_CMAKE_INSTALL_DIR)

# Everything a consumer builds against is the component fuzzy_development
# (cmake --install build --component fuzzy_development installs just that).
install(TARGETS fuzzy EXPORT fuzzyTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fuzzy_development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fuzzy_development
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT fuzzy_development
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT fuzzy_development)
install(EXPORT fuzzyTargets NAMESPACE fuzzy:: DESTINATION ${FUZZY_CMAKE_INSTALL_DIR} COMPONENT fuzzy_development)

# A static libfuzzy exports its compiled private dependencies as $<LINK_ONLY:...>: the config file
# must find them (header-only ones are BUILD_INTERFACE-only and never reach consumers).
get_target_property(fuzzy_type fuzzy TYPE)
if(fuzzy_type STREQUAL "STATIC_LIBRARY")
  set(FUZZY_STATIC ON)
else()
  set(FUZZY_STATIC OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/fuzzyConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fuzzyConfig.cmake INSTALL_DESTINATION ${FUZZY_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fuzzyConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fuzzyConfig.cmake ${PROJECT_BINARY_DIR}/fuzzyConfigVersion.cmake
        DESTINATION ${FUZZY_CMAKE_INSTALL_DIR} COMPONENT fuzzy_development)

# pkg-config: a static libfuzzy needs fmt, the C++ runtime and threads when linked by a C program
# (`pkg-config --libs --static`). The C++ runtime is the one of the compiler that built libfuzzy
# (libstdc++ for GCC, libc++ for clang -stdlib=libc++, ...): the libraries the C++ driver links
# implicitly and the C driver does not. It stays in Libs.private, so a shared libfuzzy, or a C++
# program linked by its own C++ driver, never sees it.
if(FUZZY_STATIC)
  set(FUZZY_PC_REQUIRES_PRIVATE "fmt")
  set(fuzzy_cxx_runtime ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
  if(fuzzy_cxx_runtime AND CMAKE_C_IMPLICIT_LINK_LIBRARIES)
    list(REMOVE_ITEM fuzzy_cxx_runtime ${CMAKE_C_IMPLICIT_LINK_LIBRARIES})
  endif()
  list(APPEND fuzzy_cxx_runtime m) # libfuzzy's own use of libm
  list(REMOVE_DUPLICATES fuzzy_cxx_runtime)
  set(FUZZY_PC_LIBS_PRIVATE "")
  foreach(lib IN LISTS fuzzy_cxx_runtime)
    if(lib MATCHES "^-" OR IS_ABSOLUTE "${lib}")
      string(APPEND FUZZY_PC_LIBS_PRIVATE " ${lib}")
    else()
      string(APPEND FUZZY_PC_LIBS_PRIVATE " -l${lib}")
    endif()
  endforeach()
  string(APPEND FUZZY_PC_LIBS_PRIVATE " ${CMAKE_THREAD_LIBS_INIT}")
  string(STRIP "${FUZZY_PC_LIBS_PRIVATE}" FUZZY_PC_LIBS_PRIVATE)
else()
  set(FUZZY_PC_REQUIRES_PRIVATE "")
  set(FUZZY_PC_LIBS_PRIVATE "")
endif()
# Relocatable: the prefix is found from where the .pc file is (cmake --install --prefix works).
file(RELATIVE_PATH FUZZY_PC_UP /fuzzy-prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /fuzzy-prefix)
string(REGEX REPLACE "/$" "" FUZZY_PC_UP "${FUZZY_PC_UP}")
set(FUZZY_PC_PREFIX "\${pcfiledir}/${FUZZY_PC_UP}")
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(FUZZY_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  set(FUZZY_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(FUZZY_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(FUZZY_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/tools/cmake/fuzzy.pc.in ${PROJECT_BINARY_DIR}/fuzzy.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fuzzy.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT fuzzy_development)
