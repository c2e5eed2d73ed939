# Benchmarks (Google Benchmark): speed goals live here, reported with numbers in docs/benchmarks.md.
find_package(benchmark REQUIRED)
file(GLOB QUADRA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${QUADRA_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE quadra_fem quadra_mesh quadra_geometry benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE QUADRA_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
