if(DFSI_WITH_CHOLMOD)
  add_executable(flow_step flow_step.cpp)
  target_link_libraries(flow_step PRIVATE dfsi_dev dfsi::cholmod)
  if(DFSI_WITH_PETSC)
    target_link_libraries(flow_step PRIVATE dfsi::petsc)
    target_compile_definitions(flow_step PRIVATE DFSI_HAVE_PETSC)
  endif()
endif()

add_executable(particle_terms particle_terms.cpp)
target_link_libraries(particle_terms PRIVATE dfsi_dev)

add_executable(accuracy_cost accuracy_cost.cpp)
target_link_libraries(accuracy_cost PRIVATE dfsi_dev)

add_executable(hydrodynamic_radius hydrodynamic_radius.cpp)
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(hydrodynamic_radius PRIVATE dfsi_dev CLI11::CLI11)

add_executable(sphere_studies sphere_studies.cpp)
target_link_libraries(sphere_studies PRIVATE dfsi_dev CLI11::CLI11)

add_executable(oscillating_study oscillating_study.cpp)
target_link_libraries(oscillating_study PRIVATE dfsi_dev CLI11::CLI11)

add_executable(fft_planning fft_planning.cpp)
target_link_libraries(fft_planning PRIVATE dfsi_dev)

add_executable(collision_scaling collision_scaling.cpp)
target_link_libraries(collision_scaling PRIVATE dfsi_dev)
