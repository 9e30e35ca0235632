cmake_minimum_required(VERSION 3.25)
project(dctsync VERSION 0.1.0 LANGUAGES CXX)

# dctsync: design, simulation and tuning workbench for a DCT synchronizer (Gustavsson 2009).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DCTSYNC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DCTSYNC_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DCTSYNC_WITH_MPI "Build MPI execution of sweeps (needs OpenMPI)" OFF)
option(DCTSYNC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DCTSYNC_LTO "Link-time optimisation of Release builds" ON)

add_compile_options(-Wall -Wextra)
add_compile_definitions(DCTSYNC_VERSION="${PROJECT_VERSION}")
if(DCTSYNC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The plant's integrator calls many small functions of other files per step (the drag law, the
# detent table, the fork's friction); link-time optimisation inlines them: the closed loop runs
# ≈ 9 % faster with bitwise the same results (bench/RESULTS.md, ninth pass).
if(DCTSYNC_LTO AND NOT DCTSYNC_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT dctsync_ipo_supported OUTPUT dctsync_ipo_message LANGUAGES CXX)
  if(dctsync_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
  else()
    message(STATUS "Link-time optimisation is not available: ${dctsync_ipo_message}")
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
if(DCTSYNC_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# The Python module `dctsync` (python/): on by default where pybind11 is installed, off under the
# sanitizers (an instrumented module cannot load into an uninstrumented interpreter).
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
set(dctsync_python_default OFF)
if(pybind11_FOUND AND NOT DCTSYNC_SANITIZE)
  set(dctsync_python_default ON)
endif()
option(DCTSYNC_BUILD_PYTHON "Build the Python module dctsync (needs pybind11, Python 3, NumPy)" ${dctsync_python_default})
if(DCTSYNC_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "DCTSYNC_BUILD_PYTHON is ON but pybind11 was not found (Debian: pybind11-dev python3-dev)")
  endif()
endif()

include(cmake/DctsyncModule.cmake)

add_subdirectory(design)
add_subdirectory(sim)
add_subdirectory(optimize)
add_subdirectory(reports)
add_subdirectory(apps)
if(DCTSYNC_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/DctsyncInstall.cmake)

if(DCTSYNC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/package)
endif()

if(DCTSYNC_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()
