# The entry points (apps/entry/) are a library of their own: the executable and the Python module call them.
file(GLOB_RECURSE entry_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/apps/entry/*.cpp")
add_library(dctsync_app STATIC ${entry_sources})
target_link_libraries(dctsync_app PUBLIC dctsync_reports)
dctsync_position_independent(dctsync_app)

file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/apps/*.cpp")
add_executable(dctsync ${app_sources})
target_link_libraries(dctsync PRIVATE dctsync_app CLI11::CLI11)
