cmake_minimum_required(VERSION 3.25)
project(exoservo VERSION 0.1.0 DESCRIPTION "Adaptive visual control of the ETS-MARSE exoskeleton"
        LANGUAGES CXX)

# C++17: ViSP 3.5's headers do not compile as C++20 (DESIGN.md, Conventions).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EXOSERVO_WERROR "Treat compiler warnings as errors" OFF)
option(EXOSERVO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(EXOSERVO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Off: every source on its own, which shows a file that compiles only thanks to a neighbour in its
# batch (a missing include, a helper it borrows).
option(EXOSERVO_UNITY_BUILD "Build modules, tests and the command line in unity batches" ON)
set(EXOSERVO_SANITIZERS "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

include(GNUInstallDirs)
include(cmake/ExoservoModule.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# apriltag's exported targets cannot be imported twice in one build: found once, here.
find_package(apriltag REQUIRED)

add_subdirectory(core)
add_subdirectory(kinematics)
add_subdirectory(vision)
add_subdirectory(datasets)
add_subdirectory(calibration)
add_subdirectory(adaptive)
add_subdirectory(control)
add_subdirectory(report)
add_subdirectory(session)
add_subdirectory(sim)
add_subdirectory(robotlink)
add_subdirectory(replay)
add_subdirectory(live)
add_subdirectory(robotsim)
add_subdirectory(calibrate)
add_subdirectory(apps)

if(EXOSERVO_BUILD_TESTS OR EXOSERVO_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)
endif()

if(EXOSERVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EXOSERVO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Package export: find_package(exoservo) gives exoservo::core, exoservo::kinematics, ...
include(CMakePackageConfigHelpers)
set(EXOSERVO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/exoservo)
install(EXPORT exoservoTargets NAMESPACE exoservo:: DESTINATION ${EXOSERVO_CMAKE_DIR})
configure_package_config_file(cmake/exoservoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/exoservoConfig.cmake INSTALL_DESTINATION ${EXOSERVO_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/exoservoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/exoservoConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/exoservoConfigVersion.cmake
        DESTINATION ${EXOSERVO_CMAKE_DIR})
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/exoservo/config)
