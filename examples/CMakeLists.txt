# Small programs that print the figures quoted in docs/.
add_executable(bdm_accuracy bdm_accuracy.cpp)
target_link_libraries(bdm_accuracy PRIVATE spiralcool_core)
target_compile_options(bdm_accuracy PRIVATE ${SPIRALCOOL_WARNINGS})
add_executable(decomposition_table decomposition_table.cpp)
target_link_libraries(decomposition_table PRIVATE spiralcool_core)
target_compile_options(decomposition_table PRIVATE ${SPIRALCOOL_WARNINGS})
add_executable(holes_table holes_table.cpp)
target_link_libraries(holes_table PRIVATE spiralcool_core)
target_compile_options(holes_table PRIVATE ${SPIRALCOOL_WARNINGS})
# The library from a part to tube tables and STEP, as `spiralcool run` drives it (docs/guide.md).
add_executable(part_to_step part_to_step.cpp)
target_link_libraries(part_to_step PRIVATE spiralcool_step spiralcool_export spiralcool_bending
  spiralcool_core)
target_compile_options(part_to_step PRIVATE ${SPIRALCOOL_WARNINGS})
