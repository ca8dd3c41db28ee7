# zgear_mesh: CGAL 2-D constrained Delaunay meshing behind a plain-vector interface.
# CGAL is linked PRIVATE: it sets -frounding-math and is slow to compile.
add_library(zgear_mesh STATIC size_field.cpp cgal_mesher.cpp sliding_band.cpp)
target_include_directories(zgear_mesh PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(zgear_mesh PRIVATE CGAL::CGAL)
set_target_properties(zgear_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
