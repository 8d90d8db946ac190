# perception (onboard): stereo range, obstacle detection, the paper's learner,
# classification beyond stereo. Sees only the robot interface, never sim/.
file(GLOB LAGR_PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(perception STATIC ${LAGR_PERCEPTION_SOURCES})
target_link_libraries(perception PUBLIC interface opencv_core opencv_imgproc opencv_calib3d)
