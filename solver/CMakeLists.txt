# zgear_solver: axisymmetric magnetostatic finite elements (no knowledge of gears).
file(GLOB ZGEAR_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(zgear_solver STATIC ${ZGEAR_SOLVER_SOURCES})
target_include_directories(zgear_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(zgear_solver PUBLIC zgear_mesh Eigen3::Eigen SuiteSparse::CHOLMOD)
if(OpenMP_CXX_FOUND)
  target_link_libraries(zgear_solver PUBLIC OpenMP::OpenMP_CXX)
endif()
