# The `quadra` executable: one file per subcommand, main.cpp wires them to CLI11.
file(GLOB QUADRA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(quadra ${QUADRA_APP_SOURCES})
find_package(Threads REQUIRED)
# cpp-httplib (quadra serve): Debian ships it compiled, found through pkg-config.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(quadra PRIVATE quadra_fem quadra_mesh quadra_geometry CLI11::CLI11
                      nlohmann_json::nlohmann_json Threads::Threads PkgConfig::CAIRO
                      PkgConfig::HTTPLIB)
# quadra serve finds the studio page (web/) and the samples (data/) in the source tree when run
# from the build tree, and under share/quadra when installed.
target_compile_definitions(quadra PRIVATE QUADRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          QUADRA_SHARE_DIR="${CMAKE_INSTALL_PREFIX}/share/quadra")

# Optional: Gmsh's C++ API (Debian: libgmsh-dev) for `quadra bench --with-gmsh`.
option(QUADRA_WITH_GMSH "Use Gmsh's C++ API in quadra bench when it is found" ON)
if(QUADRA_WITH_GMSH)
  find_path(QUADRA_GMSH_INCLUDE_DIR gmsh.h)
  find_library(QUADRA_GMSH_LIBRARY gmsh)
  if(QUADRA_GMSH_INCLUDE_DIR AND QUADRA_GMSH_LIBRARY)
    message(STATUS "Gmsh found: ${QUADRA_GMSH_LIBRARY} (quadra bench --with-gmsh)")
    # Gmsh goes into a module that quadra opens only for a Gmsh run (apps/gmsh_mesher.cpp):
    # linked into quadra, its 91 shared libraries cost every command 0.13 s of start-up.
    add_library(quadra_gmsh MODULE gmsh/gmsh_plugin.cpp)
    target_include_directories(quadra_gmsh PRIVATE ${PROJECT_SOURCE_DIR}
                                                   ${QUADRA_GMSH_INCLUDE_DIR})
    target_link_libraries(quadra_gmsh PRIVATE ${QUADRA_GMSH_LIBRARY})
    set_target_properties(quadra_gmsh PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                                 ${CMAKE_CURRENT_BINARY_DIR})
    add_dependencies(quadra quadra_gmsh)
    target_link_libraries(quadra PRIVATE ${CMAKE_DL_LIBS})
    target_compile_definitions(quadra PRIVATE QUADRA_HAVE_GMSH
                               QUADRA_GMSH_MODULE_DIR="${CMAKE_INSTALL_PREFIX}/lib/quadra")
    install(TARGETS quadra_gmsh LIBRARY DESTINATION lib/quadra)
  else()
    message(STATUS "Gmsh not found: quadra bench --with-gmsh will be refused")
  endif()
endif()
install(TARGETS quadra RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION share/quadra/web
        PATTERN "node_modules" EXCLUDE PATTERN "tests" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION share/quadra/data)
