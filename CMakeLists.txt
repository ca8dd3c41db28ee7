cmake_minimum_required(VERSION 3.20)
project(zgear VERSION 0.1.2 LANGUAGES CXX)

# zgear: axisymmetric magnetostatic FEM and design tool for tubular linear magnetic gears.
# Licence: GPL-3.0-or-later (CGAL Mesh_2 and CHOLMOD Supernodal are GPL).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of the source tree: cmake -S . -B build")
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
# Eigen in CONFIG mode: CGAL's own FindEigen3 would otherwise win and define no target.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx NO_DEFAULT_PATH)
find_package(CGAL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(OpenMP)
include(SuiteSparse)

add_compile_options(-Wall -Wextra)
# Where the shipped data (B-H tables, material library) lives at run time.
set(ZGEAR_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

enable_testing()
add_subdirectory(mesh)
add_subdirectory(solver)
add_subdirectory(src)
add_subdirectory(optimize)
add_subdirectory(examples)
add_subdirectory(bench)
add_subdirectory(tests)
