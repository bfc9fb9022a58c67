add_library(spiralcool_core
  errors.h
  mesh.h
  mesh.cpp
)
target_include_directories(spiralcool_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spiralcool_core PUBLIC Eigen3::Eigen OpenMeshCore)
target_compile_definitions(spiralcool_core PUBLIC _USE_MATH_DEFINES)
target_compile_options(spiralcool_core PRIVATE ${SPIRALCOOL_WARNINGS})
