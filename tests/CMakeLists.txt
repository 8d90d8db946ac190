# GoogleTest suites, one executable per layer, every test registered with CTest.
# Tests that take minutes carry the label `long` (still run by the README command).
include(GoogleTest)

# lagr_add_test_suite(NAME [WHOLE] [COST_S S] [LAUNCHER program] libs... [LABELS l1 l2]):
# tests/NAME/*_test.cc as one executable. Each gtest case is its own CTest test, except with
# WHOLE: then the executable is one CTest test, so a suite-wide fixture (a whole course run
# that several cases inspect) runs once; LAUNCHER (WHOLE only) runs it under a program
# that sets up what it needs (tools/slurm/local_cluster.sh). COST_S, its rough duration in seconds, makes a
# parallel ctest start it first even on a fresh clone (no timings recorded yet), so
# the long suites do not end up running last, side by side.
# `lagr_short_checks` builds what the tests not labelled long need (their suites,
# the fuzz targets and the program): the sanitized stage of .ci/run builds only it.
add_custom_target(lagr_short_checks)
add_dependencies(lagr_short_checks lagr)

function(lagr_add_test_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 SUITE "WHOLE" "COST_S;LAUNCHER" "LABELS")
  set(ARGN ${SUITE_UNPARSED_ARGUMENTS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cc
                                      ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_helpers.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  lagr_include_root(${name}_tests PRIVATE tests/${name})
  target_compile_definitions(${name}_tests PRIVATE LAGR_SOURCE_DIR="${LAGR_SOURCE_DIR}"
                             LAGR_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(labels ${name} ${SUITE_LABELS})
  if(NOT "long" IN_LIST labels)
    add_dependencies(lagr_short_checks ${name}_tests)
  endif()
  if(SUITE_WHOLE)
    add_test(NAME ${name} COMMAND ${SUITE_LAUNCHER} $<TARGET_FILE:${name}_tests> WORKING_DIRECTORY ${LAGR_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES TIMEOUT 1800 LABELS "${labels}")
    if(SUITE_COST_S)
      set_tests_properties(${name} PROPERTIES COST ${SUITE_COST_S})
    endif()
  else()
    # PROPERTIES is a flat key-value list: a list value needs its ';' escaped,
    # or its second label would be read as a property name and lost.
    string(REPLACE ";" "\\;" labels "${labels}")
    gtest_discover_tests(${name}_tests WORKING_DIRECTORY ${LAGR_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS "${labels}")
  endif()
endfunction()

# Running programs from tests (tests/support/program_run.h), for the suites that run `lagr`.
add_library(lagr_test_support STATIC support/program_run.cc support/background_program.cc)
target_link_libraries(lagr_test_support PUBLIC GTest::gtest)
lagr_include_root(lagr_test_support PUBLIC tests/support)
target_compile_definitions(lagr_test_support PRIVATE LAGR_SOURCE_DIR="${LAGR_SOURCE_DIR}"
                           LAGR_BINARY_DIR="${CMAKE_BINARY_DIR}")

lagr_add_test_suite(common lagr_common)
lagr_add_test_suite(sim lagr_sim opencv_core opencv_imgcodecs)
lagr_add_test_suite(vehicle lagr_vehicle lagr_drive)
lagr_add_test_suite(perception lagr_perception opencv_core opencv_imgproc opencv_imgcodecs)
lagr_add_test_suite(planner lagr_planner opencv_core opencv_imgcodecs)
lagr_add_test_suite(onboard lagr_onboard)
lagr_add_test_suite(tools lagr_course lagr_eval lagr_replay lagr_drive lagr_test_support)
# Whole courses through the whole stack: minutes, not seconds.
lagr_add_test_suite(course WHOLE COST_S 230 lagr_course lagr_eval lagr_replay LABELS long)
# The default course in all three modes (tests/barrier/barrier_course_test.cc):
# its own CTest test, so that `ctest -j2` runs it beside the course suite.
lagr_add_test_suite(barrier WHOLE COST_S 400 lagr_course LABELS long)
# Real `lagr course` processes killed with SIGKILL, a physics failure provoked
# in a real Bullet world, a course's arrival judged by the truth (tests/durability/).
lagr_add_test_suite(durability WHOLE COST_S 130 lagr_course lagr_replay lagr_test_support LABELS long)
add_dependencies(durability_tests lagr)
# Learn mode finding out that tall grass is passable (tests/tall_grass/).
lagr_add_test_suite(tall_grass WHOLE COST_S 300 lagr_course LABELS long)
# Terrain that is not flat: ridge, ford and hills, learn and geometry mode (tests/relief/).
lagr_add_test_suite(relief WHOLE COST_S 400 lagr_course LABELS long)
# Sweeps: the statistics (tests/stats/), the experiment files, cells and
# summary (tests/sweep/, seconds; it runs `lagr` for refused and timed-out cells).
# Generated worlds, loaded by the real loader and checked on their true maps
# (tests/generate/; it also runs `lagr generate` and `lagr check`).
lagr_add_test_suite(generate lagr_generate lagr_sim lagr_test_support)
add_dependencies(generate_tests lagr)
lagr_add_test_suite(stats lagr_stats)
lagr_add_test_suite(sweep lagr_sweep lagr_test_support)
add_dependencies(sweep_tests lagr)
# experiments/smoke.yaml swept locally (tests/sweep_smoke/), then the same
# cells as a Slurm job array on a one-node cluster (tests/slurm/, under
# tools/slurm/local_cluster.sh, which exits 77 -- skipped -- where it cannot
# run a cluster, i.e. not as root; under CI=true that is a failure instead).
# The Slurm test compares its cells with the local sweep's, so it requires it.
lagr_add_test_suite(sweep_smoke WHOLE COST_S 200 lagr_sweep lagr_test_support LABELS sweep long)
add_dependencies(sweep_smoke_tests lagr)
set_tests_properties(sweep_smoke PROPERTIES FIXTURES_SETUP smoke_sweep)
# A sweep of task eval for real: two `lagr eval` cells, the summary against
# their eval.json (tests/eval_sweep/, about 2 minutes).
lagr_add_test_suite(eval_sweep WHOLE COST_S 130 lagr_sweep lagr_test_support LABELS sweep long)
add_dependencies(eval_sweep_tests lagr)
lagr_add_test_suite(slurm WHOLE COST_S 150 LAUNCHER ${LAGR_SOURCE_DIR}/tools/slurm/local_cluster.sh
                    lagr_sweep lagr_test_support LABELS sweep long)
add_dependencies(slurm_tests lagr)
set_tests_properties(slurm PROPERTIES FIXTURES_REQUIRED smoke_sweep SKIP_RETURN_CODE 77)

# The tools suite runs the `lagr` program itself (tests/tools/drive_command_test.cc).
add_dependencies(tools_tests lagr)

# ---- Fuzz targets (tests/fuzz/, docs/fuzzing.md) --------------------------------
# lagr_fuzz_target(NAME libs...): tests/fuzz/fuzz_NAME.cc, whose entry point is
# LLVMFuzzerTestOneInput, as the program fuzz_NAME. With LAGR_FUZZ it links
# libFuzzer (tests/fuzz/fuzz.sh BUILD SECONDS fuzzes with it); otherwise a main
# that runs the inputs it is given. Either way the test fuzz.NAME.Corpus runs it
# once on every input of its committed corpus and its seeds, so an input a
# fuzzer once crashed on stays a regression test in every build.
function(lagr_fuzz_target name)
  add_executable(fuzz_${name} fuzz/fuzz_${name}.cc)
  add_dependencies(lagr_short_checks fuzz_${name})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  lagr_include_root(fuzz_${name} PRIVATE tests/fuzz)
  if(LAGR_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE fuzz/replay_inputs_main.cc)
  endif()
  add_test(NAME fuzz.${name}.Corpus COMMAND bash ${LAGR_SOURCE_DIR}/tests/fuzz/fuzz.sh ${CMAKE_BINARY_DIR} 0 ${name})
  set_tests_properties(fuzz.${name}.Corpus PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

lagr_fuzz_target(world lagr_sim)
lagr_fuzz_target(config lagr_onboard lagr_vehicle)
lagr_fuzz_target(memory lagr_perception lagr_planner)
lagr_fuzz_target(robot_log lagr_log SQLite::SQLite3)
lagr_fuzz_target(experiment lagr_sweep lagr_onboard lagr_eval)

# ---- The architecture, enforced by the build --------------------------------
# No test greps the sources: the build refuses what the architecture forbids.
#  1. At configure time, the link closure of every onboard library and of the
#     replay is walked, and a simulator, Bullet or OSMesa target in it stops
#     the configuration.
#  2. Probes: for each rule, a file that includes a header of the library it
#     links must compile, and the same file including a header the library must
#     not reach must fail to compile for exactly that reason (tests named
#     architecture.*). The probes are built by the tests, not by `all`.
function(lagr_link_closure target out)
  set(seen ${${out}})
  foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libs ${target} ${prop})
    if(NOT libs)
      continue()
    endif()
    foreach(lib ${libs})
      if(TARGET ${lib} AND NOT lib IN_LIST seen)
        list(APPEND seen ${lib})
        lagr_link_closure(${lib} seen)
      endif()
    endforeach()
  endforeach()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

foreach(target lagr_perception lagr_planner lagr_onboard lagr_log lagr_replay)
  set(closure "")
  lagr_link_closure(${target} closure)
  foreach(forbidden lagr_sim lagr_vehicle bullet_system PkgConfig::OSMESA)
    if(forbidden IN_LIST closure)
      message(FATAL_ERROR "${target} links ${forbidden}: the onboard software and the replay must not "
                          "link the simulator, Bullet or OSMesa (docs/ARCHITECTURE.md)")
    endif()
  endforeach()
endforeach()

# lagr_architecture_probe(NAME LIBRARY OWN_HEADER FORBIDDEN_HEADER)
function(lagr_architecture_probe name library own forbidden)
  foreach(variant allowed refused)
    add_executable(probe_${name}_${variant} EXCLUDE_FROM_ALL architecture/probe.cc)
    target_link_libraries(probe_${name}_${variant} PRIVATE ${library})
    target_compile_definitions(probe_${name}_${variant} PRIVATE LAGR_PROBE_OWN_HEADER="${own}")
  endforeach()
  target_compile_definitions(probe_${name}_refused PRIVATE LAGR_PROBE_FORBIDDEN_HEADER="${forbidden}")
  add_test(NAME architecture.${name}.Allowed
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target probe_${name}_allowed)
  add_test(NAME architecture.${name}.Refused
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target probe_${name}_refused)
  # Refused only for the right reason: the forbidden header is not found (in
  # gcc's words or clang's).
  string(REPLACE "." "\\." escaped "${forbidden}")
  set(pattern "${escaped}: No such file or directory|'${escaped}' file not found")
  set_tests_properties(architecture.${name}.Refused PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
  # One build of the tree at a time (ninja does not share a build folder).
  set_tests_properties(architecture.${name}.Allowed architecture.${name}.Refused PROPERTIES
                       RESOURCE_LOCK lagr_build_tree LABELS architecture)
endfunction()

lagr_architecture_probe(OnboardWithoutSimulator lagr_onboard "vehicle/onboard/onboard_stack.h" "sim/world/world.h")
lagr_architecture_probe(OnboardWithoutGroundTruth lagr_onboard "vehicle/onboard/onboard_stack.h" "sim/truth/ground_truth.h")
lagr_architecture_probe(OnboardWithoutVehicleModel lagr_onboard "vehicle/onboard/onboard_stack.h" "vehicle/model/simulated_robot.h")
lagr_architecture_probe(OnboardWithoutBullet lagr_onboard "vehicle/onboard/onboard_stack.h" "btBulletDynamicsCommon.h")
lagr_architecture_probe(PerceptionWithoutPlanner lagr_perception "perception/learner/traversability_learner.h" "planner/world_model/world_model.h")
lagr_architecture_probe(PlannerWithoutPerception lagr_planner "planner/driving/navigator.h" "perception/learner/model_library.h")
# The interface links lagr_common (the robot description's settings) and nothing of either side.
lagr_architecture_probe(InterfaceWithoutSimulator lagr_interface "vehicle/interface/robot_description.h" "sim/world/world.h")
lagr_architecture_probe(ReplayWithoutSimulator lagr_replay "tools/replay/replay.h" "sim/world/world.h")

# OSMesa's header is on the system include path, so its rule is the link line:
# onboard code that calls OSMesa does not link.
add_executable(probe_OnboardCallsOsMesa_refused EXCLUDE_FROM_ALL architecture/probe.cc)
target_link_libraries(probe_OnboardCallsOsMesa_refused PRIVATE lagr_onboard)
target_compile_definitions(probe_OnboardCallsOsMesa_refused PRIVATE
                           LAGR_PROBE_OWN_HEADER="vehicle/onboard/onboard_stack.h" LAGR_PROBE_CALL_OSMESA)
add_test(NAME architecture.OnboardCallsOsMesa.Refused
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target probe_OnboardCallsOsMesa_refused)
set_tests_properties(architecture.OnboardCallsOsMesa.Refused PROPERTIES
                     PASS_REGULAR_EXPRESSION "undefined reference to .OSMesaGetCurrentContext"
                     RESOURCE_LOCK lagr_build_tree LABELS architecture)

# What the onboard link line holds: the allowed onboard probe, linked, needs no
# Bullet and no OSMesa shared library.
add_test(NAME architecture.OnboardLinksNoBulletNorOsMesa
         COMMAND sh -c "${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target probe_OnboardWithoutSimulator_allowed >/dev/null && \
readelf -d ${CMAKE_BINARY_DIR}/bin/probe_OnboardWithoutSimulator_allowed | tee /dev/stderr | grep -Ei 'NEEDED.*(Bullet|LinearMath|OSMesa)' && exit 1 || exit 0")
set_tests_properties(architecture.OnboardLinksNoBulletNorOsMesa PROPERTIES RESOURCE_LOCK lagr_build_tree LABELS architecture)

# The installed program runs a course with the source and build trees out of
# reach, with the build tree's results (tests/install/installed_lagr_test.sh).
add_test(NAME install.InstalledLagrRunsWithoutTheSourceTree
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_lagr_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install.InstalledLagrRunsWithoutTheSourceTree PROPERTIES
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600 LABELS install)
