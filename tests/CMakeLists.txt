find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per floor; each test file mirrors the library file it tests.
add_executable(core_tests
  core/mesh_test.cpp
  core/mesh_io_test.cpp
  core/boundary_distance_test.cpp
  core/contours_test.cpp
  core/spiral_test.cpp
)
target_link_libraries(core_tests PRIVATE spiralcool_core GTest::gtest_main)
target_compile_options(core_tests PRIVATE ${SPIRALCOOL_WARNINGS})
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
