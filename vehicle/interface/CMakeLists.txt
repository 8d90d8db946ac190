# The robot's interface: plain time-stamped data types for every sensor reading
# and command, plus shared plumbing (YAML decoding with file:line:key errors,
# whole-file writes). No Bullet, no OpenGL: perception/ and planner/ see only this.
file(GLOB LAGR_INTERFACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(interface STATIC ${LAGR_INTERFACE_SOURCES})
target_include_directories(interface PUBLIC ${LAGR_SOURCE_DIR})
target_link_libraries(interface PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt spdlog::spdlog)
