add_library(spiralcool_core STATIC
  errors.h
  mesh.h
  mesh.cpp
  mesh_io.h
  mesh_io.cpp
  shapes.h
  shapes.cpp
  boundary_distance.h
  boundary_distance.cpp
  contours.h
  contours.cpp
  spiral.h
  spiral.cpp
  winding_spiral.h
  winding_spiral.cpp
  fermat.h
  fermat.cpp
  axis_fairing.h
  axis_fairing.cpp
  axis_quality.h
  axis_quality.cpp
  stage_timer.h
  surface_pipeline.h
  surface_pipeline.cpp
  submesh.h
  submesh.cpp
  union_find.h
  decomposition.h
  decomposition.cpp
  materials.h
  materials.cpp
  design_rules.h
  design_rules.cpp
  offset_surface.h
  offset_surface.cpp
  parts.h
  parts.cpp
  mold_halves.h
  mold_halves.cpp
  part_pipeline.h
  part_pipeline.cpp
  keep_outs.h
  keep_outs.cpp
)
target_include_directories(spiralcool_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_core PUBLIC Eigen3::Eigen OpenMeshCore PRIVATE OpenVDB::openvdb TBB::tbb)
target_compile_definitions(spiralcool_core PUBLIC _USE_MATH_DEFINES)
target_compile_options(spiralcool_core PRIVATE ${SPIRALCOOL_WARNINGS})
