# dctsync_position_independent(TARGET): a library the Python module links is compiled with -fPIC
# (only the libraries: the executables keep their flags and their cached objects).
function(dctsync_position_independent target)
  if(DCTSYNC_BUILD_PYTHON)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endfunction()

# dctsync_module(NAME DIR DEPS...): one library per top-level module, from every .cpp below DIR.
# Headers are included by their path from the repository root ("design/polynomial.hpp").
function(dctsync_module name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/${dir}/*.cpp")
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>")
    target_link_libraries(${name} PUBLIC ${ARGN})
    dctsync_position_independent(${name})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>")
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

# dctsync_test_suite(NAME DIR LIBS...): one GoogleTest executable from every .cpp below tests/DIR.
function(dctsync_test_suite name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/${dir}/*.cpp")
  if(sources)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE DCTSYNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               DCTSYNC_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()
