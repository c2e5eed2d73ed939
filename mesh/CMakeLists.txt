# quadra_mesh: the DCEL, the direct quad mesher stages, quality, mesh io.
file(GLOB QUADRA_MESH_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(quadra_mesh STATIC ${QUADRA_MESH_SOURCES})
target_link_libraries(quadra_mesh PUBLIC quadra_geometry PRIVATE CGAL::CGAL PkgConfig::CAIRO)
# Threads: smoothing visits the nodes of one colour on several threads (mesh/smoothing.cpp).
find_package(Threads REQUIRED)
target_link_libraries(quadra_mesh PRIVATE Threads::Threads)
# The mesher takes square roots of sums of squares and never reads errno: without it the
# compiler emits the bare instruction (no check and library call per root) and may vectorize;
# the results are the same bits. Smoothing at 1e6 quads on norway: 11% faster.
target_compile_options(quadra_mesh PRIVATE -fno-math-errno)
# No fused multiply-adds: the mesh must be the same bits on every x86-64 build, and smoothing's
# two-lane evaluations (mesh/smoothing.cpp) must equal its one-by-one ones. The baseline target
# has no FMA anyway; this keeps it so under -march=native and the like.
target_compile_options(quadra_mesh PRIVATE -ffp-contract=off)
