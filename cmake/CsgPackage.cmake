# `cmake --install`: csgc, the runtime headers and the config package that
# gives outside projects find_package(csgc) (cmake/package/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CSG_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/csgc")

function(csg_install_package)
  install(TARGETS csgc RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/runtime/include/csg" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/package/csgcConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/package/csgcConfig.cmake"
    INSTALL_DESTINATION "${CSG_PACKAGE_DIR}"
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/package/csgcConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/package/csgcConfig.cmake"
    "${PROJECT_BINARY_DIR}/package/csgcConfigVersion.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/package/csgcAddKernel.cmake"
    DESTINATION "${CSG_PACKAGE_DIR}")
endfunction()
