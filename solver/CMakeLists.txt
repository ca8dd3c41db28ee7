# zgear_solver: axisymmetric magnetostatic finite elements (no knowledge of gears).
add_library(zgear_solver STATIC
  bh_curve.cpp body_forces.cpp fe_space.cpp field_gram.cpp linear_solver.cpp local_correction.cpp
  magnet_working_points.cpp magnetostatic_system.cpp material_law.cpp newton_solver.cpp
  preconditioned_cg.cpp reference_element.cpp sparsity_pattern.cpp triangle_locator.cpp vtu_writer.cpp)
target_include_directories(zgear_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(zgear_solver PUBLIC zgear_mesh Eigen3::Eigen SuiteSparse::CHOLMOD)
if(OpenMP_CXX_FOUND)
  target_link_libraries(zgear_solver PUBLIC OpenMP::OpenMP_CXX)
endif()
