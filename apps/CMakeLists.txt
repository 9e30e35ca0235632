file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/apps/*.cpp")
add_executable(dctsync ${app_sources})
target_link_libraries(dctsync PRIVATE dctsync_reports CLI11::CLI11)
