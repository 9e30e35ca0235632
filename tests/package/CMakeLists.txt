# Tests of what leaves the build tree: the Python package (pytest), the installed C++ package
# (a find_package consumer) and the .deb.
if(TARGET _dctsync)
  find_package(Python COMPONENTS Interpreter REQUIRED)
  # One ctest entry per test file, so that ctest -j runs them side by side.
  file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/python/tests/test_*.py")
  foreach(test IN LISTS python_tests)
    get_filename_component(name "${test}" NAME_WE)
    add_test(NAME Python.${name} COMMAND Python::Interpreter -m pytest -q -p no:cacheprovider "${test}"
             WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}/python/tests")
    set_tests_properties(Python.${name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DCTSYNC_EXE=$<TARGET_FILE:dctsync>;DCTSYNC_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg")
  endforeach()
endif()

# A consumer cannot link sanitizer-instrumented libraries without the sanitizer runtime.
if(DCTSYNC_SANITIZE)
  return()
endif()
add_test(NAME Package.FindPackageConsumer
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}"
                 "${CMAKE_BINARY_DIR}/package-tests/consumer")
add_test(NAME Package.Deb COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh" "${CMAKE_BINARY_DIR}"
                                  "${CMAKE_BINARY_DIR}/package-tests/deb" "${Python_EXECUTABLE}")
# Both install the whole build tree; they run one at a time (cpack installs into the build folder).
set_tests_properties(Package.FindPackageConsumer Package.Deb PROPERTIES TIMEOUT 900 RESOURCE_LOCK build_tree_install)
if(NOT TARGET _dctsync)
  set_tests_properties(Package.Deb PROPERTIES DISABLED TRUE)  # the .deb carries the Python module
endif()
