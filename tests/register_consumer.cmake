# Consumer tests: a tiny program built against the installed package (find_package, pkg-config)
# and through add_subdirectory. Labelled "install" (they install into a private prefix).
foreach(mode find_package pkg-config add_subdirectory)
  add_test(NAME consumer_${mode}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer-${mode} -DMODE=${mode}
                   "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_${mode} PROPERTIES LABELS install TIMEOUT 600)
endforeach()
