cmake_minimum_required(VERSION 3.25)
project(plowshare VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PLOWSHARE_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(PLOWSHARE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PLOWSHARE_BUILD_BENCH "Build the benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(PLOWSHARE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The sanitizer build is Debug on purpose (CGAL assertions on); CGAL need not warn about it.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Every room is one library; a room only sees the rooms before it in the data flow:
# geometry (CGAL, assimp) | dem (engine, nothing of plowshares) -> design (studies, CLI).
add_subdirectory(geometry)
add_subdirectory(dem)
add_subdirectory(design)

if(PLOWSHARE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLOWSHARE_BUILD_BENCH AND NOT PLOWSHARE_SANITIZE)
  add_subdirectory(bench)
endif()
