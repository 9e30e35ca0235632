# A project of its own that uses an installed dctsync: cmake -DCMAKE_PREFIX_PATH=<prefix> -S . -B build
cmake_minimum_required(VERSION 3.25)
project(dctsync_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(dctsync CONFIG REQUIRED)
add_executable(closed_loop_normal closed_loop_normal.cpp)
target_link_libraries(closed_loop_normal PRIVATE dctsync::sim)
