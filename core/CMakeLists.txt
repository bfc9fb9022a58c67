# core: meshes, mold design and surface layout, in rooms by stage (docs/architecture.md).
# Depends on OpenMesh, Eigen, OpenVDB (offset and the embedded parts only), nanoflann; never on
# OpenCASCADE.
add_library(spiralcool_core STATIC
  check.h
  errors.h
  format.h
  geometry.h
  geometry.cpp
  point_tree.h
  stage_timer.h
  union_find.h
  # mesh/: the mesh type, readers and validation, submeshes
  mesh/mesh.h
  mesh/mesh.cpp
  mesh/closest_point.h
  mesh/closest_point.cpp
  mesh/mesh_io.h
  mesh/mesh_io.cpp
  mesh/submesh.h
  mesh/submesh.cpp
  mesh/face_front.h
  mesh/face_front.cpp
  # mold/: materials, design rules, offset, mold halves, keep-outs, the part pipeline
  mold/materials.h
  mold/materials.cpp
  mold/design_rules.h
  mold/design_rules.cpp
  mold/offset_surface.h
  mold/offset_surface.cpp
  mold/mold_halves.h
  mold/mold_halves.cpp
  mold/keep_outs.h
  mold/keep_outs.cpp
  mold/crease_split.h
  mold/crease_split.cpp
  mold/part_pipeline.h
  mold/part_pipeline.cpp
  # surface/: boundary distance, contours, decomposition, spirals, fairing, axis measures
  surface/bare_pockets.h
  surface/bare_pockets.cpp
  surface/boundary_distance.h
  surface/boundary_distance.cpp
  surface/contours.h
  surface/contours.cpp
  surface/rounded_levels.h
  surface/rounded_levels.cpp
  surface/decomposition.h
  surface/decomposition.cpp
  surface/spiral.h
  surface/spiral.cpp
  surface/winding_spiral.h
  surface/winding_spiral.cpp
  surface/fermat.h
  surface/fermat.cpp
  surface/ring_path.h
  surface/ring_path.cpp
  surface/ridge_pass.h
  surface/ridge_pass.cpp
  surface/axis_fairing.h
  surface/axis_fairing.cpp
  surface/axis_quality.h
  surface/axis_quality.cpp
  surface/surface_pipeline.h
  surface/surface_pipeline.cpp
  # samples/: the embedded parts and generated test shapes
  samples/parts.h
  samples/parts.cpp
  samples/shapes.h
  samples/shapes.cpp
)
target_include_directories(spiralcool_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_core PUBLIC Eigen3::Eigen OpenMeshCore
  PRIVATE OpenVDB::openvdb TBB::tbb nanoflann::nanoflann PkgConfig::CLP)
target_compile_definitions(spiralcool_core PUBLIC _USE_MATH_DEFINES)
target_compile_options(spiralcool_core PRIVATE ${SPIRALCOOL_WARNINGS})
