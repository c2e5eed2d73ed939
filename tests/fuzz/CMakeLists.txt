# libFuzzer targets (QUADRA_FUZZ=ON, clang only): one per reader and one for the mesher.
#   cmake -S . -B build-fuzz -DQUADRA_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DQUADRA_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target fuzz_run            # every fuzzer, QUADRA_FUZZ_SECONDS each
#   cmake --build build-fuzz --target fuzz_run_mesh       # one of them
# Each fuzzer starts from its seed corpus tests/fuzz/corpus/<name>/ (read only) and keeps what it
# finds in <build>/fuzz/corpus/<name>/; crashes go to <build>/fuzz/artifacts/. See
# docs/robustness.md for the runs made and what they found.
set(QUADRA_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzzer runs in fuzz_run")
set(QUADRA_FUZZERS poly_txt triangle_poly geojson problem_json mesh)
add_custom_target(fuzz_run)
# The readers need only quadra_geometry, so they build (and start fuzzing) first.
set(QUADRA_FUZZ_LIB_poly_txt quadra_geometry)
set(QUADRA_FUZZ_LIB_triangle_poly quadra_geometry)
set(QUADRA_FUZZ_LIB_geojson quadra_geometry)
set(QUADRA_FUZZ_LIB_problem_json quadra_fem)
set(QUADRA_FUZZ_LIB_mesh quadra_mesh)
foreach(name ${QUADRA_FUZZERS})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzzer.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${QUADRA_FUZZ_LIB_${name}} nlohmann_json::nlohmann_json)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(fuzz_${name} PRIVATE
                             QUADRA_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_BINARY_DIR}/fuzz)
  # A dictionary of the format's words, where there is one (tests/fuzz/<name>.dict).
  set(dict)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_custom_target(fuzz_run_${name}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${work}/corpus/${name} ${work}/artifacts
    COMMAND ${CMAKE_COMMAND} -E env
            LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp
            $<TARGET_FILE:fuzz_${name}> ${work}/corpus/${name}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
            -max_total_time=${QUADRA_FUZZ_SECONDS} -timeout=30 -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${work}/artifacts/${name}- ${dict}
    DEPENDS fuzz_${name}
    USES_TERMINAL
    COMMENT "fuzzing ${name} for ${QUADRA_FUZZ_SECONDS} s")
  add_dependencies(fuzz_run fuzz_run_${name})
endforeach()
