# sim: world files, the Bullet world, the OSMesa renderer and ground truth.
file(GLOB LAGR_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sim STATIC ${LAGR_SIM_SOURCES})
target_link_libraries(sim PUBLIC interface bullet_system PkgConfig::OSMESA
                      PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(sim PRIVATE GL_GLEXT_PROTOTYPES)
target_compile_definitions(sim PRIVATE LAGR_SOURCE_DIR="${LAGR_SOURCE_DIR}")
