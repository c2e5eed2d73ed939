# The `quadra` executable: one file per subcommand, main.cpp wires them to CLI11.
file(GLOB QUADRA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(quadra ${QUADRA_APP_SOURCES})
target_link_libraries(quadra PRIVATE quadra_fem quadra_mesh quadra_geometry CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS quadra RUNTIME DESTINATION bin)
