# The Python package `dctsync`: the native module _dctsync and the pure-Python layer over it,
# assembled in <build>/python/dctsync so that PYTHONPATH=<build>/python imports it.
set(dctsync_python_package "${CMAKE_BINARY_DIR}/python/dctsync")

pybind11_add_module(_dctsync MODULE src/module.cpp)
target_link_libraries(_dctsync PRIVATE dctsync_app)
set_target_properties(_dctsync PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${dctsync_python_package}")

file(GLOB dctsync_python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/dctsync/*")
foreach(source IN LISTS dctsync_python_sources)
  get_filename_component(name "${source}" NAME)
  configure_file("${source}" "${dctsync_python_package}/${name}" COPYONLY)
endforeach()

