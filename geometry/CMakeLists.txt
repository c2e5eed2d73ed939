# quadra_geometry: points, polygons, readers, validation (CGAL exact predicates inside .cpp files only).
file(GLOB QUADRA_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(quadra_geometry STATIC ${QUADRA_GEOMETRY_SOURCES})
target_include_directories(quadra_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(quadra_geometry PUBLIC Boost::boost PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json)
