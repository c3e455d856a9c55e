if(DFSI_WITH_CHOLMOD)
  add_test(NAME packaging.consumer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch)
  set_tests_properties(packaging.consumer PROPERTIES LABELS packaging)
endif()
