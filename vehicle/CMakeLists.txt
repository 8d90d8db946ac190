# vehicle: the skid-steer LAGR model in Bullet, its navigation sensors, and the
# pose filter (which itself uses only interface types).
file(GLOB LAGR_VEHICLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(vehicle STATIC ${LAGR_VEHICLE_SOURCES})
target_link_libraries(vehicle PUBLIC interface sim)
