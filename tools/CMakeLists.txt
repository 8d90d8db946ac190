# The `lagr` program: one file per subcommand (cmd_*.cc), each registering itself
# with the CommandRegistry, so subcommands are added without touching main.cc.
file(GLOB LAGR_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(lagr ${LAGR_TOOL_SOURCES})
target_link_libraries(lagr PRIVATE sim vehicle perception planner CLI11::CLI11
                      nlohmann_json::nlohmann_json benchmark::benchmark SQLite::SQLite3
                      opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(lagr PRIVATE LAGR_SOURCE_DIR="${LAGR_SOURCE_DIR}")
