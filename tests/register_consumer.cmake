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

# The Python module as installed: `cmake --install` into a private prefix, then `import cellframe`
# from there (PYTHONPATH=<prefix>/<site-packages>) with the interpreter it was built for.
if(CELLFRAME_PYTHON_BUILT)
  add_test(NAME consumer_python
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer-python -DMODE=python
                   -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_INSTALL_DIR=${CELLFRAME_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_python PROPERTIES LABELS "install;python" TIMEOUT 600)
endif()
