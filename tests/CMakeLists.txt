# Tests mirror the sources: tests/<lib>/<name>_test.cpp. One gtest binary per library.
include(GoogleTest)
set(QUADRA_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(QUADRA_TEST_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
find_program(QUADRA_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(QUADRA_MESHCHECK ${PROJECT_SOURCE_DIR}/tests/tools/meshcheck.py)

foreach(lib geometry mesh fem apps)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/*_test.cpp)
  if(srcs)
    add_executable(${lib}_tests ${srcs})
    target_link_libraries(${lib}_tests PRIVATE quadra_fem quadra_mesh quadra_geometry GTest::gtest_main
                          nlohmann_json::nlohmann_json)
    target_include_directories(${lib}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${lib}_tests PRIVATE
      QUADRA_TEST_DATA_DIR="${QUADRA_TEST_DATA_DIR}"
      QUADRA_TEST_SOURCE_DIR="${QUADRA_TEST_SOURCE_DIR}"
      QUADRA_PYTHON3="${QUADRA_PYTHON3}"
      QUADRA_MESHCHECK="${QUADRA_MESHCHECK}"
      QUADRA_EXE="$<TARGET_FILE:quadra>")
    add_dependencies(${lib}_tests quadra)
    set(env "")
    if(QUADRA_SANITIZE)
      # Heavy tests run at smaller sizes under ASan + UBSan (e.g. the 1e5-vertex rings).
      target_compile_definitions(${lib}_tests PRIVATE QUADRA_SANITIZED_TESTS)
      set(env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
    endif()
    gtest_discover_tests(${lib}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "${env}")
  endif()
endforeach()

# fem_tests: the P1 reference solver on a CGAL triangulation (tests/fem/p1_reference.cpp), an oracle.
if(TARGET fem_tests)
  target_sources(fem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fem/p1_reference.cpp)
  target_link_libraries(fem_tests PRIVATE CGAL::CGAL)
endif()

# mesh_tests: the DCEL pictures are decoded with cairo (tests/mesh/io/dcel_picture_test.cpp).
if(TARGET mesh_tests)
  target_link_libraries(mesh_tests PRIVATE PkgConfig::CAIRO)
endif()

# apps_tests: Quadra Studio's API is tested in-process (apps/studio_api.cpp, apps/isolated_call.cpp).
if(TARGET apps_tests)
  target_sources(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/studio_api.cpp
                                    ${PROJECT_SOURCE_DIR}/apps/isolated_call.cpp)
  target_include_directories(apps_tests PRIVATE ${PROJECT_SOURCE_DIR})
  # The sweep's Pareto front (tests/apps/sweep_pareto_test.cpp) lives in the plot code (cairo).
  target_sources(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/plot_sweep.cpp)
  # quadra bench's fit of Gmsh's size to the target count (tests/apps/size_fit_test.cpp).
  target_sources(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/size_fit.cpp)
  target_sources(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/startup_environment.cpp)
  target_link_libraries(apps_tests PRIVATE PkgConfig::CAIRO)
endif()

# The studio end to end in Debian's headless Chromium (playwright-core from tests/web/, installed
# by ./setup.sh test). Skipped with a message when node, chromium or playwright-core is missing.
find_program(QUADRA_NODE node)
find_program(QUADRA_CHROMIUM chromium PATHS /usr/bin)
if(QUADRA_NODE AND QUADRA_CHROMIUM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/web/node_modules/playwright-core)
  add_test(NAME studio_e2e
           COMMAND ${QUADRA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/studio_e2e.mjs
                   $<TARGET_FILE:quadra> ${CMAKE_BINARY_DIR}/screenshots)
  set_tests_properties(studio_e2e PROPERTIES TIMEOUT 180 ENVIRONMENT "CHROMIUM=${QUADRA_CHROMIUM}")
else()
  message(STATUS "studio_e2e not registered: needs node, chromium and tests/web/node_modules (./setup.sh test installs them)")
endif()
