cmake_minimum_required(VERSION 3.25)
project(Glissade VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GLISSADE_BUILD_TESTS "Build tests" ON)
option(GLISSADE_BUILD_BENCHMARKS "Build benchmarks" ON)
option(GLISSADE_BUILD_GUI "Build the Qt desktop app and widgets" ON)
option(GLISSADE_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

# Our warnings only: third-party headers are included as SYSTEM.
add_library(glissade_warnings INTERFACE)
target_compile_options(glissade_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

set(GLISSADE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(widgets)
add_subdirectory(app)

if(GLISSADE_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(GLISSADE_BUILD_TESTS OR GLISSADE_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
