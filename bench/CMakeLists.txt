# Benchmarks: built, not run by the test suite. Run them by hand (see README).
file(GLOB ZGEAR_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${ZGEAR_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE zgear_core)
endforeach()
# bench_optimize: the optimiser's headers, the source tree (designs/) and the zgear executable.
target_link_libraries(bench_optimize PRIVATE zgear_optimize)
target_compile_definitions(bench_optimize PRIVATE ZGEAR_SOURCE_DIR_BENCH="${CMAKE_SOURCE_DIR}")
add_dependencies(bench_optimize zgear)
target_link_libraries(bench_sizing_algorithms PRIVATE zgear_optimize)
target_compile_definitions(bench_sizing_algorithms PRIVATE ZGEAR_SOURCE_DIR_BENCH="${CMAKE_SOURCE_DIR}")
