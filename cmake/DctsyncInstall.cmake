# `cmake --install`: the libraries as dctsync::design, dctsync::sim, dctsync::optimize,
# dctsync::reports (dctsyncConfig.cmake finds their Debian dependencies), the headers under
# include/dctsync, dctsync.pc, the executable, the Python package and the examples (docs/install.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# `cmake --install` and `cpack` take the build as it is (build first) instead of building every
# target, the tests included.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(DCTSYNC_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/dctsync" CACHE STRING "Where dctsyncConfig.cmake goes")
set(DCTSYNC_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE STRING "Where the Python package goes (Debian layout)")

set(dctsync_libraries dctsync_design dctsync_sim dctsync_optimize dctsync_reports)
foreach(library IN LISTS dctsync_libraries)
  string(REPLACE "dctsync_" "" export_name "${library}")
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${export_name})
  # Headers are included by their path from the repository root, installed below include/dctsync.
  target_include_directories(${library} INTERFACE "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/dctsync>")
endforeach()
install(TARGETS ${dctsync_libraries} EXPORT dctsyncTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
# Every header of the libraries: they include one another, so a public one needs the rest.
foreach(dir design sim optimize reports)
  install(DIRECTORY "${CMAKE_SOURCE_DIR}/${dir}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/dctsync/${dir}"
          COMPONENT development FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT dctsyncTargets NAMESPACE dctsync:: DESTINATION "${DCTSYNC_INSTALL_CMAKEDIR}" COMPONENT development)
configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/dctsyncConfig.cmake.in"
                              "${CMAKE_BINARY_DIR}/dctsyncConfig.cmake" INSTALL_DESTINATION "${DCTSYNC_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/dctsyncConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/dctsyncConfig.cmake" "${CMAKE_BINARY_DIR}/dctsyncConfigVersion.cmake"
        DESTINATION "${DCTSYNC_INSTALL_CMAKEDIR}" COMPONENT development)
file(RELATIVE_PATH dctsync_pc_to_prefix "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")  # relocatable: "../.."
configure_file("${CMAKE_SOURCE_DIR}/cmake/dctsync.pc.in" "${CMAKE_BINARY_DIR}/dctsync.pc" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/dctsync.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig" COMPONENT development)

install(TARGETS dctsync RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY "${CMAKE_SOURCE_DIR}/examples/" DESTINATION "${CMAKE_INSTALL_DOCDIR}/examples" COMPONENT runtime)
if(TARGET _dctsync)
  install(TARGETS _dctsync LIBRARY DESTINATION "${DCTSYNC_INSTALL_PYTHONDIR}/dctsync" COMPONENT runtime)
  install(DIRECTORY "${CMAKE_SOURCE_DIR}/python/dctsync/" DESTINATION "${DCTSYNC_INSTALL_PYTHONDIR}/dctsync"
          COMPONENT runtime PATTERN "__pycache__" EXCLUDE)
endif()

# `cpack -G DEB`: one package with all of it; the shared-library dependencies come from
# dpkg-shlibdeps, the rest are named here.
set(CPACK_PACKAGE_NAME dctsync)
set(CPACK_PACKAGE_VENDOR "dctsync")
set(CPACK_PACKAGE_CONTACT "dctsync maintainers <dctsync@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Design, simulation and tuning workbench for a DCT synchronizer")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.9), python3-numpy")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "cmake, pkg-config, g++, libeigen3-dev, nlohmann-json3-dev, libnlopt-cxx-dev, coinor-libipopt-dev, python3-matplotlib")
set(CPACK_GENERATOR DEB)
include(CPack)
