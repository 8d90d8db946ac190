# tools/: the `lagr` program.
#  - `tooling`: the wiring between simulator, onboard software and ground truth
#    (course runner, logs, evaluation, reports), as a library so tests/tools can
#    test it: every tools/*.cc except main.cc, cmd_*.cc and bench_*.cc.
#  - `lagr`: main.cc plus one file per subcommand (cmd_*.cc) and benchmark
#    (bench_*.cc), each registering itself, so adding one never touches main.cc.
file(GLOB LAGR_TOOL_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
file(GLOB LAGR_TOOL_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc
                                              ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc
                                              ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
set(LAGR_TOOLING_SOURCES ${LAGR_TOOL_ALL})
list(REMOVE_ITEM LAGR_TOOLING_SOURCES ${LAGR_TOOL_COMMANDS})

add_library(tooling STATIC ${LAGR_TOOLING_SOURCES})
target_link_libraries(tooling PUBLIC sim vehicle perception planner CLI11::CLI11
                      nlohmann_json::nlohmann_json SQLite::SQLite3
                      opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(tooling PUBLIC LAGR_SOURCE_DIR="${LAGR_SOURCE_DIR}")

add_executable(lagr ${LAGR_TOOL_COMMANDS})
target_link_libraries(lagr PRIVATE tooling benchmark::benchmark)
