# The installable package: libraries cautery::core and cautery::io, headers under
# include/cautery/ (cmake/stage_headers.cmake), cautery-config.cmake and its version file in
# lib/cmake/cautery/. The test `package.find_package` installs the build into a scratch prefix
# and builds and runs cmake/consumer/ against it with find_package(cautery).
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

install(TARGETS cautery_core cautery_io EXPORT cautery-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(CODE "set(SRC \"${PROJECT_SOURCE_DIR}\")
  set(DEST \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}\")
  file(MAKE_DIRECTORY \"\${DEST}/cautery/io\")")
install(SCRIPT ${CMAKE_CURRENT_LIST_DIR}/stage_headers.cmake)

set(cautery_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cautery)
install(EXPORT cautery-targets NAMESPACE cautery:: DESTINATION ${cautery_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cautery-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cautery-config.cmake INSTALL_DESTINATION ${cautery_cmake_dir})
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cautery-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cautery-config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/cautery-config-version.cmake DESTINATION ${cautery_cmake_dir})

# The consumer test needs a plain toolchain: the sanitizer build's archives would need the
# sanitizer runtimes in the consumer too, so it runs in the other builds.
if(CAUTERY_TESTS AND NOT CAUTERY_SANITIZE)
  add_test(NAME package.find_package
    COMMAND ${CMAKE_COMMAND}
      -DBUILD=${PROJECT_BINARY_DIR}
      -DWORK=${PROJECT_BINARY_DIR}/package-test
      -DCONSUMER=${CMAKE_CURRENT_LIST_DIR}/consumer
      -DCXX=${CMAKE_CXX_COMPILER}
      -DGENERATOR=${CMAKE_GENERATOR}
      -DVERSION=${PROJECT_VERSION}
      -P ${CMAKE_CURRENT_LIST_DIR}/package_test.cmake)
  set_tests_properties(package.find_package PROPERTIES LABELS unit TIMEOUT 300)
endif()
