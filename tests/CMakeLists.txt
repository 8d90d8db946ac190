# GoogleTest suites, one executable per layer, every test registered with CTest.
# Tests that take minutes carry the label `long` (still run by the README command).
include(GoogleTest)

# lagr_add_test_suite(NAME [WHOLE] [COST_S S] libs... [LABELS l1 l2]): tests/NAME/*_test.cc
# as one executable. Each gtest case is its own CTest test, except with WHOLE: then the
# executable is one CTest test, so a suite-wide fixture (a whole course run that
# several cases inspect) runs once. COST_S, its rough duration in seconds, makes a
# parallel ctest start it first even on a fresh clone (no timings recorded yet), so
# the long suites do not end up running last, side by side.
function(lagr_add_test_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 SUITE "WHOLE" "COST_S" "LABELS")
  set(ARGN ${SUITE_UNPARSED_ARGUMENTS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cc
                                      ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_helpers.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name}_tests PRIVATE LAGR_SOURCE_DIR="${LAGR_SOURCE_DIR}"
                             LAGR_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(SUITE_WHOLE)
    add_test(NAME ${name} COMMAND ${name}_tests WORKING_DIRECTORY ${LAGR_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES TIMEOUT 1800 LABELS "${name};${SUITE_LABELS}")
    if(SUITE_COST_S)
      set_tests_properties(${name} PROPERTIES COST ${SUITE_COST_S})
    endif()
  else()
    gtest_discover_tests(${name}_tests WORKING_DIRECTORY ${LAGR_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS "${name};${SUITE_LABELS}")
  endif()
endfunction()

lagr_add_test_suite(interface interface)
lagr_add_test_suite(sim sim opencv_core opencv_imgcodecs)
lagr_add_test_suite(vehicle vehicle sim)
lagr_add_test_suite(perception perception opencv_core opencv_imgproc opencv_imgcodecs)
lagr_add_test_suite(planner planner opencv_core opencv_imgcodecs)
lagr_add_test_suite(tools tooling)
# Whole courses through the whole stack: minutes, not seconds.
lagr_add_test_suite(course WHOLE COST_S 110 tooling LABELS long)
# The default course in all three modes (tests/barrier/barrier_course_test.cc):
# its own CTest test, so that `ctest -j2` runs it beside the course suite.
lagr_add_test_suite(barrier WHOLE COST_S 400 tooling LABELS long)
# Learn mode finding out that tall grass is passable (tests/tall_grass/).
lagr_add_test_suite(tall_grass WHOLE COST_S 300 tooling LABELS long)

# The tools suite runs the `lagr` program itself (tests/tools/drive_command_test.cc).
add_dependencies(tools_tests lagr)
