# export: the plain formats SpiralCool writes (CSV, PLY, JSON, the SVG maps), all or nothing. No OpenCASCADE here:
# STEP lives in step/.
add_library(spiralcool_export STATIC
  export_error.h
  output_dir.h
  output_dir.cpp
  tables.h
  tables.cpp
  report.h
  report.cpp
  bend_report.h
  bend_report.cpp
  ply.h
  ply.cpp
  surface_map.h
  surface_map.cpp
  svg_text.h
  drawing_sheet.h
  drawing_sheet.cpp
  mold_overview.h
  mold_overview.cpp
  report_page.h
  report_page.cpp
  tube_drawing.h
  tube_drawing.cpp
)
target_include_directories(spiralcool_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_export PUBLIC spiralcool_bending spiralcool_core nlohmann_json::nlohmann_json)
target_compile_definitions(spiralcool_export PRIVATE SPIRALCOOL_VERSION="${PROJECT_VERSION}")
target_compile_options(spiralcool_export PRIVATE ${SPIRALCOOL_WARNINGS})
