add_library(spiralcool_export STATIC
  export_error.h
  output_dir.h
  output_dir.cpp
  tables.h
  tables.cpp
  report.h
  report.cpp
  ply.h
  ply.cpp
  step_part.h
  step_part.cpp
)
target_include_directories(spiralcool_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_export PUBLIC spiralcool_bending spiralcool_core nlohmann_json::nlohmann_json
  PRIVATE TKSTEP TKXSBase TKMesh TKTopAlgo TKBRep TKG3d TKMath TKernel)
# OpenCASCADE's targets carry no include directory (shared/design/occt-notes.md).
target_include_directories(spiralcool_export PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(spiralcool_export PRIVATE SPIRALCOOL_VERSION="${PROJECT_VERSION}")
target_compile_options(spiralcool_export PRIVATE ${SPIRALCOOL_WARNINGS})
