# One GoogleTest binary; ctest runs each test case separately (parallel with -j).
file(GLOB ZGEAR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(zgear_tests ${ZGEAR_TESTS} fuzz/fuzz_targets.cpp)
target_include_directories(zgear_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zgear_tests PRIVATE zgear_core zgear_optimize GTest::gtest_main)
# The headers nearly every test parses (GoogleTest, Eigen, JSON, fmt, yaml-cpp: ~3 s of a test
# file's 3-5 s), parsed once for the target.
target_precompile_headers(zgear_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <Eigen/Sparse> <nlohmann/json.hpp>
  <fmt/format.h> <yaml-cpp/yaml.h> <cmath> <filesystem> <fstream> <sstream> <string> <vector>)
target_compile_definitions(zgear_tests PRIVATE
  ZGEAR_EXE="$<TARGET_FILE:zgear>" ZGEAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(zgear_tests zgear)
include(GoogleTest)
gtest_discover_tests(zgear_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1;OMP_WAIT_POLICY=passive;OPENBLAS_NUM_THREADS=1")
# `mpirun -n 2 zgear batch` is tested when the build found MPI (optimize/CMakeLists.txt).
if(ZGEAR_MPIEXEC)
  target_compile_definitions(zgear_tests PRIVATE ZGEAR_MPIEXEC="${ZGEAR_MPIEXEC}")
endif()

# The mutation fuzzer over every input reader (tests/fuzz/; a long campaign: .ci/fuzz).
add_executable(fuzz_readers fuzz/fuzz_readers.cpp fuzz/fuzz_targets.cpp)
target_include_directories(fuzz_readers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fuzz_readers PRIVATE zgear_core zgear_optimize)
target_compile_definitions(fuzz_readers PRIVATE ZGEAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
