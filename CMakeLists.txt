cmake_minimum_required(VERSION 3.16)
project(dfsi VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Resolved particulate flows: Smoothed Profile and sharp-interface methods")

# Tests, examples and benchmarks are on only when dfsi is the top-level project.
set(_dfsi_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_dfsi_top ON)
endif()
option(DFSI_WITH_CHOLMOD "Build the CHOLMOD (SuiteSparse) backend dfsi::cholmod" ON)
option(DFSI_WITH_PETSC "Build the PETSc backend dfsi::petsc" OFF)
option(DFSI_BUILD_TESTS "Build the tests" ${_dfsi_top})
option(DFSI_BUILD_EXAMPLES "Build the examples" ${_dfsi_top})
option(DFSI_BUILD_BENCHMARKS "Build the benchmarks" ${_dfsi_top})
option(DFSI_WERROR "Warnings as errors in dfsi's own programs and libraries (CI sets it)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(FFTW3 REQUIRED)

# Core: header only (Eigen, fmt, FFTW for the default FFT backend).
add_library(dfsi INTERFACE)
add_library(dfsi::dfsi ALIAS dfsi)
target_compile_features(dfsi INTERFACE cxx_std_17)
target_include_directories(dfsi INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dfsi INTERFACE Eigen3::Eigen fmt::fmt FFTW3::fftw3)
set(_dfsi_targets dfsi)
set(_dfsi_find_modules cmake/FindFFTW3.cmake)

# The case definitions (include/dfsi/cases) and the published reference data the examples ship:
# read from the source tree in a build, from share/dfsi/examples once installed.
add_library(dfsi_cases INTERFACE)
add_library(dfsi::cases ALIAS dfsi_cases)
set_target_properties(dfsi_cases PROPERTIES EXPORT_NAME cases)
target_link_libraries(dfsi_cases INTERFACE dfsi)
target_compile_definitions(
  dfsi_cases INTERFACE DFSI_CASES_DATA_DIR="$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/examples>$<INSTALL_INTERFACE:$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/dfsi/examples>")
list(APPEND _dfsi_targets dfsi_cases)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dfsi/examples FILES_MATCHING PATTERN "*.csv" PATTERN "*.dat")

if(DFSI_WITH_CHOLMOD)
  find_package(CHOLMOD REQUIRED)
  add_library(dfsi_cholmod INTERFACE)
  add_library(dfsi::cholmod ALIAS dfsi_cholmod)
  set_target_properties(dfsi_cholmod PROPERTIES EXPORT_NAME cholmod)
  target_link_libraries(dfsi_cholmod INTERFACE dfsi CHOLMOD::cholmod)
  list(APPEND _dfsi_targets dfsi_cholmod)
  list(APPEND _dfsi_find_modules cmake/FindCHOLMOD.cmake)
endif()

if(DFSI_WITH_PETSC)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
  find_package(MPI REQUIRED COMPONENTS CXX)  # Debian's PETSc.pc leaves out the MPI headers
  # Shared, so that PETSc and MPI stay private: consumers need neither their headers nor a
  # find_package of them.
  add_library(dfsi_petsc SHARED src/petsc/petsc_solver.cpp)
  add_library(dfsi::petsc ALIAS dfsi_petsc)
  set_target_properties(dfsi_petsc PROPERTIES EXPORT_NAME petsc OUTPUT_NAME dfsi_petsc)
  target_link_libraries(dfsi_petsc PUBLIC dfsi PRIVATE PkgConfig::PETSC MPI::MPI_CXX)
  list(APPEND _dfsi_targets dfsi_petsc)
endif()

# Scene files (dfsi::scene and dfsi-run): built when toml++ and muParser are found, which only
# they need.
find_package(tomlplusplus 3 QUIET)
find_package(muparser QUIET)
if(tomlplusplus_FOUND AND muparser_FOUND)
  set(DFSI_WITH_SCENE ON CACHE INTERNAL "scene files built")
  add_library(dfsi_scene STATIC src/scene/scene.cpp src/scene/scene_run.cpp src/scene/scene_run_contact.cpp src/scene/scene_run_thesis_contact.cpp src/scene/scene_run_potential.cpp
                                src/scene/expression.cpp)
  add_library(dfsi::scene ALIAS dfsi_scene)
  set_target_properties(dfsi_scene PROPERTIES EXPORT_NAME scene POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(dfsi_scene PUBLIC dfsi PRIVATE tomlplusplus::tomlplusplus muparser::muparser)
  list(APPEND _dfsi_targets dfsi_scene)
  add_executable(dfsi-run src/scene/dfsi_run.cpp)
  target_link_libraries(dfsi-run PRIVATE dfsi_scene)
  install(TARGETS dfsi-run)
  foreach(_own dfsi_scene dfsi-run)
    target_compile_options(${_own} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${DFSI_WERROR}>:-Werror>)
  endforeach()
else()
  set(DFSI_WITH_SCENE OFF CACHE INTERNAL "scene files built")
  message(STATUS "dfsi: scene files (dfsi::scene, dfsi-run) off: toml++ ${tomlplusplus_FOUND}, muParser ${muparser_FOUND}")
endif()
if(TARGET dfsi_petsc)
  target_compile_options(dfsi_petsc PRIVATE -Wall -Wextra $<$<BOOL:${DFSI_WERROR}>:-Werror>)
endif()

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${_dfsi_targets} EXPORT dfsiTargets)
set(_dfsi_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/dfsi)
install(EXPORT dfsiTargets NAMESPACE dfsi:: DESTINATION ${_dfsi_cmake_dir})
configure_package_config_file(cmake/dfsiConfig.cmake.in ${PROJECT_BINARY_DIR}/dfsiConfig.cmake
                              INSTALL_DESTINATION ${_dfsi_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dfsiConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/dfsiConfig.cmake ${PROJECT_BINARY_DIR}/dfsiConfigVersion.cmake
              ${_dfsi_find_modules} DESTINATION ${_dfsi_cmake_dir})

if(DFSI_BUILD_TESTS OR DFSI_BUILD_EXAMPLES OR DFSI_BUILD_BENCHMARKS)
  set(DFSI_RESULTS_DIR_DEFAULT "${PROJECT_BINARY_DIR}/results")
  add_library(dfsi_dev INTERFACE)  # warnings and the default results folder for our own programs
  target_link_libraries(dfsi_dev INTERFACE dfsi dfsi_cases)
  target_compile_options(dfsi_dev INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${DFSI_WERROR}>:-Werror>)
  target_compile_definitions(dfsi_dev INTERFACE DFSI_RESULTS_DIR_DEFAULT="${DFSI_RESULTS_DIR_DEFAULT}"
                             DFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(DFSI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DFSI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(DFSI_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
