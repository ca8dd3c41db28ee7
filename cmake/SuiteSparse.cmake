# SuiteSparse 5.12 (Debian 12) ships neither a CMake config nor a pkg-config file:
# locate CHOLMOD and its helpers by hand and wrap them in an imported target.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_ss_libs cholmod amd colamd camd ccolamd suitesparseconfig)
set(SUITESPARSE_LIBRARIES "")
foreach(lib ${_ss_libs})
  find_library(SS_${lib}_LIBRARY NAMES ${lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SS_${lib}_LIBRARY})
endforeach()
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
add_library(SuiteSparse::CHOLMOD INTERFACE IMPORTED)
set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${SUITESPARSE_LIBRARIES};${LAPACK_LIBRARIES};${BLAS_LIBRARIES}")
