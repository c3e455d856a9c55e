if(DFSI_WITH_CHOLMOD)
  add_executable(flow_step flow_step.cpp)
  target_link_libraries(flow_step PRIVATE dfsi_dev dfsi::cholmod)
endif()
