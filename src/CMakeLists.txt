# src/: the gear model and what it feeds, one static library per directory, each with its
# sources listed (no globs: a new file is placed in a layer on purpose). Dependencies point
# one way, each layer linking only the layers below it:
#   zgear_common  <- zgear_model <- zgear_study <- zgear_gear <- zgear_report <- zgear_tva
#   <- zgear_cli (the commands) <- the zgear executable (cli/main.cpp).
# mesh/ and solver/ sit below zgear_model (they know nothing of gears).
add_library(zgear_common STATIC common/task_graph.cpp)
target_include_directories(zgear_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(zgear_common PUBLIC ZGEAR_DATA_DIR="${ZGEAR_DATA_DIR}")

# Regions models (rectangles in the r-z plane), materials and their YAML.
add_library(zgear_model STATIC model/material_library.cpp model/regions_model.cpp model/yaml_access.cpp)
target_link_libraries(zgear_model PUBLIC zgear_common zgear_solver yaml-cpp fmt::fmt)

# Studies on a regions model: one solve, the sliding-band sweep, eddy damping.
add_library(zgear_study STATIC study/eddy_damping.cpp study/magnetostatic_study.cpp study/sliding_study.cpp
  study/solution_transfer.cpp)
target_link_libraries(zgear_study PUBLIC zgear_model zgear_solver zgear_mesh)

# The tubular gear: design YAML, its expansion into a regions model, and the analysis.
add_library(zgear_gear STATIC
  gear/amplitude_curve.cpp gear/any_model.cpp gear/convergence_check.cpp gear/curve_sampling.cpp
  gear/design_overrides.cpp gear/device_static_test.cpp gear/force_curve.cpp gear/gear_analysis.cpp
  gear/gear_analysis_effective.cpp gear/gear_analysis_fast.cpp gear/gear_analysis_input.cpp
  gear/gear_analysis_summary.cpp gear/gear_design.cpp gear/gear_equilibrium.cpp gear/gear_expand.cpp
  gear/gear_materials.cpp gear/local_stiffness.cpp gear/mirror_symmetry.cpp gear/regions_yaml.cpp
  gear/sensitivity.cpp)
target_link_libraries(zgear_gear PUBLIC zgear_study zgear_model zgear_common fmt::fmt yaml-cpp)

# Reports: JSON, CSV, Markdown, PNG plots and field maps, written atomically.
add_library(zgear_report STATIC
  report/atomic_file.cpp report/content_hash.cpp report/damping_report.cpp report/field_map.cpp
  report/convergence_report.cpp report/gear_plots.cpp report/gear_report.cpp report/line_plot.cpp report/sensitivity_report.cpp
  report/solve_report.cpp)
target_link_libraries(zgear_report PUBLIC zgear_gear zgear_study nlohmann_json::nlohmann_json fmt::fmt PRIVATE PkgConfig::CAIRO)

# The absorber's dynamics (Z-TVA and classic TVA on a host) and their reports.
add_library(zgear_tva STATIC
  tva/coupled_response.cpp tva/host.cpp tva/optimum_tuning.cpp tva/parameter_file.cpp tva/peak_search.cpp
  tva/sizing.cpp tva/tva_report.cpp tva/tva_study.cpp tva/ztva_alone.cpp tva/ztva_parameters.cpp)
target_link_libraries(zgear_tva PUBLIC zgear_report zgear_model NLopt::nlopt_cxx nlohmann_json::nlohmann_json
  fmt::fmt yaml-cpp)

# The command-line commands (parse, one library call, write, print).
add_library(zgear_cli STATIC
  cli/cmd_analyze.cpp cli/cmd_expand.cpp cli/cmd_export.cpp cli/cmd_solve.cpp cli/cmd_sweep.cpp
  cli/cmd_tva.cpp cli/cmd_validate.cpp cli/command_suggestion.cpp cli/damping_options.cpp
  cli/gear_analysis_options.cpp cli/output_check.cpp cli/progress.cpp)
target_link_libraries(zgear_cli PUBLIC zgear_tva zgear_report zgear_gear CLI11::CLI11 nlohmann_json::nlohmann_json
  fmt::fmt yaml-cpp)

# Everything of src/ at once, for the tests, the examples and the benchmarks.
add_library(zgear_core INTERFACE)
target_link_libraries(zgear_core INTERFACE zgear_cli)

add_executable(zgear cli/main.cpp)
target_link_libraries(zgear PRIVATE zgear_cli zgear_optimize)  # zgear_optimize: optimize/
set_target_properties(zgear PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
