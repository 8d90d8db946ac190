# planner (onboard): world-model cost map kept across runs, OMPL planning,
# path following and bumper reflexes. Sees only the robot interface, never sim/.
file(GLOB LAGR_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(planner STATIC ${LAGR_PLANNER_SOURCES})
target_link_libraries(planner PUBLIC interface ompl_system PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
