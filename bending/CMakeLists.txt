add_library(spiralcool_bending STATIC
  tube_path.h
  tube_path.cpp
  heat.h
  heat.cpp
  flow.h
  flow.cpp
  block_fit.h
  block_fit.cpp
  bend_sequence.h
  bend_sequence.cpp
  tube_clearance.h
  tube_clearance.cpp
  arc_fit.h
  arc_fit.cpp
  rotary_fit.h
  rotary_fit.cpp
  legs.h
  legs.cpp
  channel_tubes.h
  channel_tubes.cpp
  machine_table.h
  machine_table.cpp
  tube_design.h
  tube_design.cpp
  tube_suggestion.h
  tube_suggestion.cpp
)

target_include_directories(spiralcool_bending PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_bending PUBLIC spiralcool_core PRIVATE TBB::tbb)
target_compile_options(spiralcool_bending PRIVATE ${SPIRALCOOL_WARNINGS})
