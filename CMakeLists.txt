cmake_minimum_required(VERSION 3.16)
project(prompts_to_pavement)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra)
# A multiply and an add stay two roundings on every target, so that the loops compiled for
# AVX2 and AVX-512 as well (src/control/batch_loop.hpp) compute what the generic build does.
add_compile_options(-ffp-contract=off)

# Modules of the ROS-free core, in dependency order. Each one lives in cmake/<module>.cmake,
# which declares its library, its gtest suites and its benchmarks.
set(P2P_CORE_MODULES package bt monitor geometry world perception sim planning control nav agents offline verify library repair runner eval)

# ROS message/service/action generation must precede catkin_package().
include(cmake/ros_interfaces.cmake)

find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

include_directories(include)

find_package(Threads REQUIRED)
# Benchmarks are built on demand (scripts/bench), never as part of the default build.
find_package(benchmark QUIET)
include(cmake/p2p_helpers.cmake)

foreach(module ${P2P_CORE_MODULES} ros)
  include(cmake/${module}.cmake)
endforeach()

install(DIRECTORY launch config prompts trees DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
