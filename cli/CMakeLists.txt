add_library(spiralcool_cli STATIC
  commands.h
  commands.cpp
  console.h
  console.cpp
  job_file.h
  job_file.cpp
  version.cpp
)
target_include_directories(spiralcool_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_cli PUBLIC spiralcool_export spiralcool_step_loader CLI11::CLI11 tomlplusplus::tomlplusplus)
target_compile_definitions(spiralcool_cli PRIVATE SPIRALCOOL_VERSION="${PROJECT_VERSION}")
target_compile_options(spiralcool_cli PRIVATE ${SPIRALCOOL_WARNINGS})
# --version reads OpenVDB's and TBB's version headers (headers only: nothing of theirs is linked
# here beyond what core already links).
target_include_directories(spiralcool_cli SYSTEM PRIVATE ${OpenVDB_INCLUDE_DIR}
  $<TARGET_PROPERTY:TBB::tbb,INTERFACE_INCLUDE_DIRECTORIES>)

add_executable(spiralcool main.cpp)
target_link_libraries(spiralcool PRIVATE spiralcool_cli)
target_compile_options(spiralcool PRIVATE ${SPIRALCOOL_WARNINGS})
# The contract places the tool at build/spiralcool.
set_target_properties(spiralcool PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
