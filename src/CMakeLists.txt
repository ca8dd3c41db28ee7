# zgear_core: the gear model, dynamics, reports and the command-line commands.
file(GLOB_RECURSE ZGEAR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ZGEAR_CORE_SOURCES EXCLUDE REGEX ".*/cli/main\\.cpp$")
add_library(zgear_core STATIC ${ZGEAR_CORE_SOURCES})
target_include_directories(zgear_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(zgear_core PUBLIC ZGEAR_DATA_DIR="${ZGEAR_DATA_DIR}")
target_link_libraries(zgear_core PUBLIC zgear_solver zgear_mesh yaml-cpp nlohmann_json::nlohmann_json
  CLI11::CLI11 fmt::fmt PkgConfig::CAIRO NLopt::nlopt_cxx)

add_executable(zgear cli/main.cpp)
target_link_libraries(zgear PRIVATE zgear_core zgear_optimize)  # zgear_optimize: optimize/
set_target_properties(zgear PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
