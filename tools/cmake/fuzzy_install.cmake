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

# pkg-config: a static libfuzzy needs fmt, the C++ runtime and threads when linked by a C program.
if(FUZZY_STATIC)
  set(FUZZY_PC_REQUIRES_PRIVATE "fmt")
  set(FUZZY_PC_LIBS_PRIVATE "-lstdc++ -lm ${CMAKE_THREAD_LIBS_INIT}")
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
