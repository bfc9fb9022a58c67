find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per floor; each test file mirrors the library file it tests
# (core/surface/spiral.cpp → tests/core/surface/spiral_test.cpp).
add_executable(core_tests
  core/geometry_test.cpp
  core/check_test.cpp
  core/union_find_test.cpp
  core/stage_timer_test.cpp
  core/mesh/mesh_test.cpp
  core/mesh/mesh_io_test.cpp
  core/mesh/submesh_test.cpp
  core/mesh/closest_point_test.cpp
  core/mold/materials_test.cpp
  core/mold/design_rules_test.cpp
  core/mold/offset_surface_test.cpp
  core/mold/mold_halves_test.cpp
  core/mold/keep_outs_test.cpp
  core/mold/crease_split_test.cpp
  core/mold/part_pipeline_test.cpp
  core/samples/shapes_test.cpp
  core/samples/parts_test.cpp
  core/surface/boundary_distance_test.cpp
  core/surface/contours_test.cpp
  core/surface/rounded_levels_test.cpp
  core/surface/decomposition_test.cpp
  core/surface/spiral_test.cpp
  core/surface/winding_spiral_test.cpp
  core/surface/fermat_test.cpp
  core/surface/ring_path_test.cpp
  core/surface/bare_pockets_test.cpp
  core/surface/ridge_pass_test.cpp
  core/surface/axis_fairing_test.cpp
  core/surface/axis_quality_test.cpp
  core/surface/surface_pipeline_test.cpp
)
target_link_libraries(core_tests PRIVATE spiralcool_core GTest::gtest_main)
target_compile_options(core_tests PRIVATE ${SPIRALCOOL_WARNINGS})
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

add_executable(bending_tests
  bending/block_fit_test.cpp
  bending/heat_test.cpp
  bending/bend_sequence_test.cpp
  bending/tube_clearance_test.cpp
  bending/flow_test.cpp
  bending/tube_path_test.cpp
  bending/machine_table_test.cpp
  bending/arc_fit_test.cpp
  bending/rotary_fit_test.cpp
  bending/legs_test.cpp
  bending/tube_design_test.cpp
  bending/tube_suggestion_test.cpp
)
target_link_libraries(bending_tests PRIVATE spiralcool_bending GTest::gtest_main)
target_compile_options(bending_tests PRIVATE ${SPIRALCOOL_WARNINGS})
gtest_discover_tests(bending_tests DISCOVERY_TIMEOUT 60)

add_executable(export_tests
  export/report_page_test.cpp
  export/mold_overview_test.cpp
  export/tube_drawing_test.cpp
  export/output_dir_test.cpp
  export/tables_test.cpp
  export/ply_test.cpp
  export/surface_map_test.cpp
)
target_link_libraries(export_tests PRIVATE spiralcool_export GTest::gtest_main)
target_compile_options(export_tests PRIVATE ${SPIRALCOOL_WARNINGS})
gtest_discover_tests(export_tests DISCOVERY_TIMEOUT 60)

# The STEP fixtures are written with OpenCASCADE itself (tests/step/step_fixtures.h).
set(SPIRALCOOL_TEST_OCCT TKPrim TKSTEP TKXSBase TKTopAlgo TKBRep TKernel)

add_executable(step_tests step/step_part_test.cpp step/tube_step_test.cpp step/tube_views_test.cpp)
target_link_libraries(step_tests PRIVATE spiralcool_step GTest::gtest_main ${SPIRALCOOL_TEST_OCCT})
target_include_directories(step_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(step_tests PRIVATE ${SPIRALCOOL_WARNINGS})
gtest_discover_tests(step_tests DISCOVERY_TIMEOUT 60)

add_executable(cli_tests cli/cli_test.cpp cli/job_file_test.cpp cli/corpus_test.cpp)
target_link_libraries(cli_tests PRIVATE spiralcool_cli spiralcool_step spiralcool_bending spiralcool_core nlohmann_json::nlohmann_json
  GTest::gtest_main ${SPIRALCOOL_TEST_OCCT})
target_include_directories(cli_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(cli_tests PRIVATE SPIRALCOOL_EXE="$<TARGET_FILE:spiralcool>"
  SPIRALCOOL_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  SPIRALCOOL_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus"
  $<$<BOOL:${SPIRALCOOL_SANITIZE}>:SPIRALCOOL_SANITIZED>)
target_compile_options(cli_tests PRIVATE ${SPIRALCOOL_WARNINGS})
add_dependencies(cli_tests spiralcool)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

if(SPIRALCOOL_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(surface_bench bench/surface_bench.cpp)
  target_link_libraries(surface_bench PRIVATE spiralcool_core benchmark::benchmark)
  add_executable(bending_bench bench/bending_bench.cpp)
  target_link_libraries(bending_bench PRIVATE spiralcool_bending benchmark::benchmark)
  add_executable(checks_bench bench/checks_bench.cpp)
  target_link_libraries(checks_bench PRIVATE spiralcool_bending benchmark::benchmark)
endif()
