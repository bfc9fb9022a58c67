# step: everything OpenCASCADE does for SpiralCool — STEP parts read now; STEP/IGES writers, tube
# sweeps and hidden-line views later. The one target that includes OpenCASCADE; its headers stay in
# this folder's .cpp files.
add_library(spiralcool_step STATIC
  step_part.h
  step_part.cpp
  muted_messenger.h
  tube_solid.h
  tube_solid.cpp
  tube_step.h
  tube_views.h
  tube_views.cpp
  tube_step.cpp
)
target_include_directories(spiralcool_step PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_step PUBLIC spiralcool_core spiralcool_bending
  PRIVATE TKXDESTEP TKXDEIGES TKXCAF TKLCAF TKCAF TKSTEP TKIGES TKXSBase TKHLR TKBO TKOffset TKShHealing
          TKGeomAlgo TKGeomBase TKMesh TKTopAlgo TKBRep TKG3d TKG2d TKMath TKernel)
# OpenCASCADE's targets carry no include directory (shared/design/occt-notes.md); SYSTEM keeps its
# headers' warnings out of ours.
target_include_directories(spiralcool_step SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(spiralcool_step PRIVATE ${SPIRALCOOL_WARNINGS})
