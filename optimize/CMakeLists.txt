# optimize/: NLopt sizing of gears and batch runs (issue 5), apart from src/ so that the gear
# model's layers stay free of the optimiser. Two libraries with their sources listed: the
# sizing itself (driving zgear_gear; its reports through zgear_report) and its commands.
add_library(zgear_sizing STATIC
  candidate.cpp evaluation.cpp feasibility_restoration.cpp optimizer.cpp pareto.cpp search_context.cpp
  sizing_cache.cpp
  sizing_report.cpp sizing_spec.cpp tolerance.cpp)
target_include_directories(zgear_sizing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zgear_sizing PUBLIC zgear_report zgear_gear NLopt::nlopt_cxx nlohmann_json::nlohmann_json
  fmt::fmt yaml-cpp)

# `zgear optimize` and `zgear batch` (the batch's MPI ranks among them).
add_library(zgear_optimize_commands STATIC
  cli/batch_items.cpp cli/batch_mpi.cpp cli/cmd_batch.cpp cli/cmd_optimize.cpp cli/mpi_ranks.cpp
  cli/optimize_ranks.cpp)
target_link_libraries(zgear_optimize_commands PUBLIC zgear_sizing zgear_cli CLI11::CLI11)

# Both, for the executable, the tests and the benchmarks.
add_library(zgear_optimize INTERFACE)
target_link_libraries(zgear_optimize INTERFACE zgear_optimize_commands zgear_sizing)

# MPI (OpenMPI from Debian) for `mpirun -n N zgear batch`; the build works without it.
option(ZGEAR_WITH_MPI "distribute batch items over MPI ranks when MPI is found" ON)
if(ZGEAR_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(zgear_optimize_commands PUBLIC MPI::MPI_CXX)
    target_compile_definitions(zgear_optimize_commands PRIVATE ZGEAR_HAVE_MPI=1)
    set(ZGEAR_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)
  endif()
endif()
