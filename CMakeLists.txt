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
find_package(Qhull REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

set(GLISSADE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The version and the commit it was configured at, for --version ("unknown" outside git).
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE GLISSADE_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GLISSADE_COMMIT)
  set(GLISSADE_COMMIT unknown)
endif()
add_library(glissade_version INTERFACE)
target_compile_definitions(glissade_version INTERFACE GLISSADE_VERSION="${PROJECT_VERSION}"
  GLISSADE_COMMIT="${GLISSADE_COMMIT}")

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(widgets)
add_subdirectory(app)

include(GNUInstallDirs)
# Scenes name their robots as ../resources/robots/..., so both keep that layout under share/.
install(DIRECTORY scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/glissade)
install(DIRECTORY resources/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/glissade/resources)
install(FILES resources/glissade.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/icons/glissade.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# cpack -G DEB in the build folder: glissade_VERSION_amd64.deb, its library packages found
# by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME glissade)
set(CPACK_PACKAGE_VENDOR Glissade)
set(CPACK_PACKAGE_CONTACT "Glissade developers <glissade@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Whole-body walking motion planner for humanoid robots")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)

if(GLISSADE_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(GLISSADE_BUILD_TESTS OR GLISSADE_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
