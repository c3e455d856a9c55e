find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2's main, compiled once for every test executable (it takes half a minute).
add_library(dfsi_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(dfsi_catch_main PUBLIC Catch2::Catch2)

# What scripts/test.sh builds: the executables of the tests it runs and what they call, not the
# examples, benchmarks and studies (scripts/setup.sh with no target builds those too).
add_custom_target(dfsi_tests)

# One executable per label (Catch2 v2's discovery keeps a single label per executable).
# usage: dfsi_test(<name> <label> [LOCK <resource>] <source> ...); tests that share a LOCK do not
# run at the same time under ctest -j.
function(dfsi_test name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "LOCK" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS} $<TARGET_OBJECTS:dfsi_catch_main>)
  target_link_libraries(${name} PRIVATE dfsi_dev Catch2::Catch2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(_lock)
  if(arg_LOCK)
    set(_lock RESOURCE_LOCK ${arg_LOCK})
  endif()
  catch_discover_tests(${name} PROPERTIES LABELS ${label} ${_lock}
                       ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
  if(NOT label STREQUAL study)
    add_dependencies(dfsi_tests ${name})
  endif()
endfunction()

dfsi_test(dfsi_unit unit
          unit/bdf/bdf_test.cpp unit/grid/boundary_test.cpp unit/grid/sampling_test.cpp unit/linalg/linalg_test.cpp
          unit/io/io_test.cpp unit/flow/flow_errors_test.cpp unit/flow/checkpoint_test.cpp
          unit/geometry/shapes_test.cpp unit/rigid/rigid_test.cpp unit/spm/spm_test.cpp
          unit/diagnostics/diagnostics_test.cpp unit/coupling/relaxation_test.cpp
          unit/solver/solver_test.cpp unit/sim/ghost_test.cpp unit/parallel/decomposition_test.cpp
          unit/collision/contact_test.cpp unit/collision/soft_sphere_test.cpp
          unit/collision/wet_contact_test.cpp unit/collision/potential_test.cpp
          unit/collision/simplified_spring_test.cpp unit/collision/pseudo_pressure_test.cpp)
if(DFSI_WITH_SCENE)
  dfsi_test(dfsi_unit_scene unit LOCK dfsi_run unit/scene/scene_test.cpp unit/scene/units_test.cpp unit/scene/broken_scenes_test.cpp)
  target_link_libraries(dfsi_unit_scene PRIVATE dfsi::scene)
  target_compile_definitions(dfsi_unit_scene PRIVATE DFSI_RUN="$<TARGET_FILE:dfsi-run>")
  add_dependencies(dfsi_unit_scene dfsi-run)
  add_dependencies(dfsi_tests dfsi-run)
endif()
dfsi_test(dfsi_convergence convergence
          convergence/taylor_green_test.cpp convergence/ethier_steinman_test.cpp convergence/sim_couette_test.cpp)
dfsi_test(dfsi_validation validation
          validation/cavity_test.cpp validation/channel_test.cpp validation/cylinder_test.cpp
          validation/settling_disk_test.cpp validation/stability_map_test.cpp validation/hydrodynamic_radius_test.cpp
          validation/terminal_velocity_test.cpp)
# Runs of minutes, by hand: ctest -L study
dfsi_test(dfsi_study study study/disk_pile_test.cpp)
if(DFSI_WITH_CHOLMOD)
  dfsi_test(dfsi_unit_cholmod unit-cholmod unit/linalg/cholmod_test.cpp)
  target_link_libraries(dfsi_unit_cholmod PRIVATE dfsi::cholmod)
  target_link_libraries(dfsi_convergence PRIVATE dfsi::cholmod)
  target_compile_definitions(dfsi_convergence PRIVATE DFSI_HAVE_CHOLMOD)
endif()

if(DFSI_WITH_PETSC)
  dfsi_test(dfsi_unit_petsc unit-petsc unit/linalg/petsc_test.cpp)
  target_link_libraries(dfsi_unit_petsc PRIVATE dfsi::petsc)
endif()

add_subdirectory(packaging)

# Every C++ source formatted as .clang-format says (clang-format is a package of scripts/setup.sh).
find_program(DFSI_CLANG_FORMAT clang-format)
if(DFSI_CLANG_FORMAT)
  add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
  set_tests_properties(format PROPERTIES LABELS packaging)
else()
  message(STATUS "clang-format not found: no format test")
endif()

if(DFSI_WITH_SCENE)
  # dfsi-run killed with SIGKILL halfway and restarted ends with the uninterrupted trajectory
  add_test(NAME dfsi_run.restart_after_sigkill
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validation/dfsi_run_restart.sh $<TARGET_FILE:dfsi-run>
                   ${PROJECT_SOURCE_DIR}/examples/05-settling-disk/settling_disk.toml ${CMAKE_CURRENT_BINARY_DIR}/dfsi_run_restart
                   0.3)  # to t = 0.3, the fall: the whole scene would take three times as long
  set_tests_properties(dfsi_run.restart_after_sigkill PROPERTIES LABELS validation RESOURCE_LOCK dfsi_run)
  # Every shipped scene runs to a shortened end (a few steps; the whole runs are the examples'
  # READMEs'): scene file and end time.
  foreach(_scene 04-cylinder/cylinder.toml:0.3 04-cylinder/schafer_turek_2d1.toml:0.05
                 05-settling-disk/settling_disk.toml:0.01 06-rotating-ellipse/rotating_ellipse.toml:0.2
                 09-disk-in-channel/disk_in_channel.toml:0.1 10-settling-sphere/settling_sphere.toml:0.1
                 12-bump-channel/bump_channel.toml:0.3)
    string(REPLACE ":" ";" _parts ${_scene})
    list(GET _parts 0 _file)
    list(GET _parts 1 _end)
    get_filename_component(_name ${_file} NAME_WE)
    add_test(NAME scene.${_name}
             COMMAND dfsi-run --end ${_end} --output ${CMAKE_CURRENT_BINARY_DIR}/scenes/${_name}
                     ${PROJECT_SOURCE_DIR}/examples/${_file})
    set_tests_properties(scene.${_name} PROPERTIES LABELS validation RESOURCE_LOCK dfsi_run
                         ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
  endforeach()
endif()
