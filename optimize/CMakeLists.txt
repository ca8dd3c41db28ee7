# optimize/: NLopt sizing of gears and batch runs (issue 5), with their command-line commands.
# Kept out of src/ so that zgear_core (which globs src/) stays free of the optimiser.
file(GLOB_RECURSE ZGEAR_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(zgear_optimize STATIC ${ZGEAR_OPTIMIZE_SOURCES})
target_include_directories(zgear_optimize PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zgear_optimize PUBLIC zgear_core NLopt::nlopt_cxx)

# MPI (OpenMPI from Debian) for `mpirun -n N zgear batch`; the build works without it.
option(ZGEAR_WITH_MPI "distribute batch items over MPI ranks when MPI is found" ON)
if(ZGEAR_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(zgear_optimize PUBLIC MPI::MPI_CXX)
    target_compile_definitions(zgear_optimize PRIVATE ZGEAR_HAVE_MPI=1)
    set(ZGEAR_MPIEXEC "${MPIEXEC_EXECUTABLE}" PARENT_SCOPE)
  endif()
endif()
