cmake_minimum_required(VERSION 3.25)
project(lagr VERSION 0.1.0 LANGUAGES C CXX)

# lagr: a physics-simulated testbed of the DARPA LAGR robot with the learner in
# the loop. The libraries and what each may link are declared together below
# ("The architecture"); docs/ARCHITECTURE.md draws the same picture.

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
option(LAGR_FUZZ "Link the fuzz targets in tests/fuzz with libFuzzer and instrument every library for it (clang)" OFF)

add_compile_options(-Wall -Wextra)
if(LAGR_WERROR)
  add_compile_options(-Werror)
endif()
if(LAGR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# One build serves both the sanitized tests and the fuzzers (docs/fuzzing.md):
# the libraries carry libFuzzer's coverage hooks, which cost the tests little,
# and only the fuzz targets link libFuzzer itself (tests/CMakeLists.txt).
if(LAGR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LAGR_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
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

# ---- Include roots -------------------------------------------------------------
# A library's headers are reachable only through an include root of its own: a
# folder in the build tree holding one symbolic link, named like the source
# folder, to that folder. lagr_perception's root holds perception/ -> the
# source's perception/, so "perception/learner/model_library.h" resolves for
# whoever links lagr_perception, and "sim/world/world.h" resolves only for who
# links lagr_sim. The repository root is on no include path, so what a library
# may include is exactly what it links: the onboard libraries cannot include the
# simulator, and a file that tries does not compile (tests/architecture).
function(lagr_include_root target scope folder)
  string(REPLACE "/" "_" tag ${folder})
  set(root ${CMAKE_BINARY_DIR}/include/${tag})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT IS_SYMLINK ${root}/${folder})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} ${root})
endfunction()

# lagr_library(NAME FOLDER [PUBLIC libs...] [PRIVATE libs...]): every .cc under
# FOLDER (recursively) as the static library NAME, whose include root is FOLDER.
function(lagr_library name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.cc)
  if(sources)
    add_library(${name} STATIC ${sources})
    lagr_include_root(${name} PUBLIC ${folder})
    target_link_libraries(${name} ${ARGN})
  else()
    add_library(${name} INTERFACE)
    lagr_include_root(${name} INTERFACE ${folder})
    string(REPLACE "PUBLIC" "INTERFACE" links "${ARGN}")
    target_link_libraries(${name} ${links})
  endif()
endfunction()

# ---- The architecture ------------------------------------------------------------
# Plumbing with no robot in it: strict YAML, config errors, whole-file writes,
# byte codec, hashes, seeded streams, data files.
lagr_library(lagr_common tools/common PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt)
# The version and commit the binary was built from (tools/common/build_info.h),
# regenerated at every build, rewritten only when it changes.
set(LAGR_BUILD_INFO_CC ${CMAKE_BINARY_DIR}/generated/build_info.cc)
add_custom_target(lagr_build_info_source
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${LAGR_BUILD_INFO_CC}
                          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/tools/cmake/build_info.cmake
                  BYPRODUCTS ${LAGR_BUILD_INFO_CC}
                  COMMENT "lagr build info")
add_library(lagr_build_info STATIC ${LAGR_BUILD_INFO_CC})
add_dependencies(lagr_build_info lagr_build_info_source)
target_link_libraries(lagr_build_info PUBLIC lagr_common)
# The robot interface: what the onboard software receives and sends.
# The robot interface: what the onboard software receives and sends, and the
# robot's description both sides read (its settings use lagr_common's decoder).
lagr_library(lagr_interface vehicle/interface PUBLIC Eigen3::Eigen lagr_common)

# The onboard software: sees the interface, never the simulator or ground truth.
# Its link lines hold no Bullet, no OSMesa and no sim/ (tests/architecture).
lagr_library(lagr_perception perception            # pose filter, stereo range, obstacles, the learner
             PUBLIC lagr_interface lagr_common opencv_core opencv_imgproc opencv_calib3d)
lagr_library(lagr_planner planner                  # world model, planning, driving
             PUBLIC lagr_interface lagr_common ompl_system
             PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
lagr_library(lagr_onboard vehicle/onboard          # the onboard stack: all of the above, wired
             PUBLIC lagr_perception lagr_planner)

# The simulator: the world, Bullet, OSMesa, ground truth; and the simulated vehicle.
lagr_library(lagr_sim sim
             PUBLIC lagr_interface lagr_common bullet_system PkgConfig::OSMESA
             PRIVATE opencv_core opencv_imgproc opencv_imgcodecs spdlog::spdlog)
target_compile_definitions(lagr_sim PRIVATE GL_GLEXT_PROTOTYPES)
lagr_library(lagr_vehicle vehicle/model PUBLIC lagr_sim)

# Tools: robot logs and their replay (onboard software and log reader only),
# the course runner and everything it writes, evaluation, scripted drives.
lagr_library(lagr_log tools/log PUBLIC lagr_interface lagr_common
             PRIVATE SQLite::SQLite3 opencv_core opencv_imgproc opencv_imgcodecs)
lagr_library(lagr_replay tools/replay PUBLIC lagr_onboard lagr_log PRIVATE nlohmann_json::nlohmann_json)
lagr_library(lagr_course tools/course
             PUBLIC lagr_onboard lagr_vehicle lagr_log lagr_build_info nlohmann_json::nlohmann_json
             PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
lagr_library(lagr_eval tools/eval PUBLIC lagr_course)
lagr_library(lagr_drive tools/drive PUBLIC lagr_vehicle lagr_perception)
# Course generators: LAGR-style worlds from a family and a seed, written as
# world files; plain data and YAML, no simulator (sweeps generate worlds too).
lagr_library(lagr_generate tools/generate PUBLIC lagr_common)
# Sweeps: many courses as child processes, their statistics (bootstrap
# intervals of few runs) and the summary; no simulator in them.
lagr_library(lagr_stats tools/stats PUBLIC lagr_common)
lagr_library(lagr_sweep tools/sweep PUBLIC lagr_stats lagr_common lagr_generate nlohmann_json::nlohmann_json)

# The `lagr` program: main.cc, one file per subcommand (cmd_*.cc) and benchmark
# (tools/bench/bench_*.cc), each registering itself, so adding one never touches main.cc.
file(GLOB LAGR_PROGRAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/lagr/*.cc ${CMAKE_SOURCE_DIR}/tools/bench/*.cc)
add_executable(lagr ${LAGR_PROGRAM_SOURCES})
lagr_include_root(lagr PRIVATE tools/lagr)
lagr_include_root(lagr PRIVATE tools/bench)
target_link_libraries(lagr PRIVATE lagr_course lagr_eval lagr_replay lagr_drive lagr_sweep lagr_generate CLI11::CLI11
                      benchmark::benchmark)

# ---- Data files and the install ------------------------------------------------
# The program finds its data in share/lagr beside its bin/ (tools/common/data_dir.h).
# In the build tree, build/share/lagr links to the source tree's files, so an
# edit to a world takes effect without a rebuild; `cmake --install` copies them.
set(LAGR_DATA_ITEMS worlds assets vehicle/lagr.yaml planner/planner.yaml)
foreach(item ${LAGR_DATA_ITEMS})
  set(link ${CMAKE_BINARY_DIR}/share/lagr/${item})
  get_filename_component(parent ${link} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT IS_SYMLINK ${link})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${item} ${link} SYMBOLIC)
  endif()
endforeach()
install(TARGETS lagr RUNTIME DESTINATION bin)
install(DIRECTORY worlds assets DESTINATION share/lagr)
install(FILES vehicle/lagr.yaml DESTINATION share/lagr/vehicle)
install(FILES planner/planner.yaml DESTINATION share/lagr/planner)

enable_testing()
add_subdirectory(tests)
