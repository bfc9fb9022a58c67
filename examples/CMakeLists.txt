# Small programs that print the figures quoted in docs/.
add_executable(bdm_accuracy bdm_accuracy.cpp)
target_link_libraries(bdm_accuracy PRIVATE spiralcool_core)
target_compile_options(bdm_accuracy PRIVATE ${SPIRALCOOL_WARNINGS})
add_executable(decomposition_table decomposition_table.cpp)
target_link_libraries(decomposition_table PRIVATE spiralcool_core)
target_compile_options(decomposition_table PRIVATE ${SPIRALCOOL_WARNINGS})
