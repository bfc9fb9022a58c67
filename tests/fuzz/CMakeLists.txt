# Fuzz targets (SPIRALCOOL_FUZZ=ON, clang only): one per reader, from fuzz_read.cpp. The whole
# build is instrumented for coverage (-fsanitize=fuzzer-no-link) with ASan and UBSan; the targets
# link libFuzzer's main. .ci/setup fuzz builds and runs them (docs/robustness.md).
foreach(format obj stl ply off)
  add_executable(fuzz_${format} fuzz_read.cpp)
  target_link_libraries(fuzz_${format} PRIVATE spiralcool_core)
  target_compile_definitions(fuzz_${format} PRIVATE SPIRALCOOL_FUZZ_MESH
                                                    SPIRALCOOL_FUZZ_FORMAT="${format}")
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_step fuzz_read.cpp)
target_link_libraries(fuzz_step PRIVATE spiralcool_step)
target_compile_definitions(fuzz_step PRIVATE SPIRALCOOL_FUZZ_STEP SPIRALCOOL_FUZZ_FORMAT="step")
target_link_options(fuzz_step PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_toml fuzz_read.cpp)
target_link_libraries(fuzz_toml PRIVATE spiralcool_cli)
target_compile_definitions(fuzz_toml PRIVATE SPIRALCOOL_FUZZ_JOB SPIRALCOOL_FUZZ_FORMAT="toml")
target_link_options(fuzz_toml PRIVATE -fsanitize=fuzzer)
