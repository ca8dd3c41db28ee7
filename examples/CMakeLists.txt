# MFEM-style examples: one concept per program, each run as a test.
file(GLOB ZGEAR_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ex*.cpp)
foreach(src ${ZGEAR_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE zgear_core)
  add_test(NAME example_${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_${name} PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1;OMP_WAIT_POLICY=passive;OPENBLAS_NUM_THREADS=1")
endforeach()
