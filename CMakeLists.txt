cmake_minimum_required(VERSION 3.25)
project(lagr VERSION 0.1.0 LANGUAGES C CXX)

# lagr: a physics-simulated testbed of the DARPA LAGR robot with the learner in
# the loop. Layers (see docs/ARCHITECTURE.md):
#   vehicle/interface  plain robot-interface types and shared plumbing (no Bullet, no GL)
#   sim                world files, Bullet physics, OSMesa renderer, ground truth
#   vehicle            skid-steer LAGR model, its sensors, the pose filter
#   perception         onboard: stereo range, obstacle detection, the paper's learner
#   planner            onboard: world model, OMPL planning, path following, reflexes
#   tools              the `lagr` program (wires the layers; the only place truth meets the robot)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LAGR_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(LAGR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra)
if(LAGR_WERROR)
  add_compile_options(-Werror)
endif()
if(LAGR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Bit-identical results across runs need the same floating-point code every time;
# no -ffast-math anywhere.

# ---- Dependencies: Debian 12 packages installed by tools/setup.sh ----------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(Bullet REQUIRED)          # CMake's FindBullet: float build, absolute paths
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(SQLite3 REQUIRED)

# OMPL: its pkg-config adds -std=c++14 and its CMake config is fragile
# (../shared/dependency-notes.md), so take the header folder and library directly.
find_path(OMPL_INCLUDE_DIR ompl/config.h PATH_SUFFIXES ompl-1.5 REQUIRED)
find_library(OMPL_LIBRARY ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
add_library(ompl_system INTERFACE)
target_include_directories(ompl_system SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(ompl_system INTERFACE ${OMPL_LIBRARY} Boost::serialization Boost::filesystem Boost::system)

add_library(bullet_system INTERFACE)
target_include_directories(bullet_system SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(bullet_system INTERFACE ${BULLET_LIBRARIES})

set(LAGR_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

enable_testing()

add_subdirectory(vehicle/interface)
add_subdirectory(sim)
add_subdirectory(vehicle)
add_subdirectory(perception)
add_subdirectory(planner)
add_subdirectory(tools)
add_subdirectory(tests)
