# step: everything OpenCASCADE does for SpiralCool — STEP parts read, STEP/IGES written, tubes
# swept, hidden-line views. The one target that links OpenCASCADE; its headers stay in this
# folder's .cpp files. It is a plugin (step_api.h): libspiralcool_step.so beside build/spiralcool,
# loaded by spiralcool_step_loader at first use, so that commands without CAD never load
# OpenCASCADE. Tests and the example link it directly.
add_library(spiralcool_step SHARED
  step_plugin.cpp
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
set_target_properties(spiralcool_step PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The copies of core and bending inside the plugin stay its own: only step's functions are seen.
target_link_options(spiralcool_step PRIVATE -Wl,--exclude-libs,ALL)

# The loader: the plugin's table through dlopen, and OpenCASCADE's version from its header alone.
add_library(spiralcool_step_loader STATIC step_api.h step_api.cpp)
target_include_directories(spiralcool_step_loader PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(spiralcool_step_loader SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(spiralcool_step_loader PUBLIC spiralcool_core spiralcool_bending ${CMAKE_DL_LIBS})
target_compile_options(spiralcool_step_loader PRIVATE ${SPIRALCOOL_WARNINGS})
# Whatever loads the plugin is built with it.
add_dependencies(spiralcool_step_loader spiralcool_step)
