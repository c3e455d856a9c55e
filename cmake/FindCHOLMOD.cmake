# Finds CHOLMOD of SuiteSparse 5 (which ships no CMake config) and defines CHOLMOD::cholmod,
# carrying the SuiteSparse libraries it needs and BLAS/LAPACK (OpenBLAS on Debian when installed).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY NAMES cholmod)
find_library(SUITESPARSE_CONFIG_LIBRARY NAMES suitesparseconfig)
foreach(lib amd camd colamd ccolamd)
  string(TOUPPER ${lib} LIB)
  find_library(${LIB}_LIBRARY NAMES ${lib})
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR
                                  SUITESPARSE_CONFIG_LIBRARY AMD_LIBRARY COLAMD_LIBRARY)
if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::cholmod)
  find_package(BLAS QUIET)
  find_package(LAPACK QUIET)
  add_library(CHOLMOD::cholmod UNKNOWN IMPORTED)
  set(_cholmod_deps ${AMD_LIBRARY} ${CAMD_LIBRARY} ${COLAMD_LIBRARY} ${CCOLAMD_LIBRARY}
      ${SUITESPARSE_CONFIG_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES})
  set_target_properties(CHOLMOD::cholmod PROPERTIES IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
                        INTERFACE_LINK_LIBRARIES "${_cholmod_deps}")
endif()
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSE_CONFIG_LIBRARY AMD_LIBRARY
                 CAMD_LIBRARY COLAMD_LIBRARY CCOLAMD_LIBRARY)
