# quadra_fem: bilinear heat conduction on quad meshes, isotherms.
file(GLOB QUADRA_FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(quadra_fem STATIC ${QUADRA_FEM_SOURCES})
target_link_libraries(quadra_fem PUBLIC quadra_mesh Eigen3::Eigen)
