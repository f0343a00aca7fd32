# The Python tests (tests/python/test_*.py, pytest) and the Python examples (examples/python/*.py),
# run with the interpreter the module is built for and PYTHONPATH=build/python. Label "python".
# When the module is not built, or pytest / numpy is missing, the test prints the reason and is
# reported as skipped (never silently absent, never a failure of the build).
if(CELLFRAME_PYTHON_BUILT)
  # The C++ side of the agreement test (tests/python/test_core_cpp_agreement.py).
  add_executable(python_cpp_reference ${CMAKE_CURRENT_SOURCE_DIR}/python/cpp_reference.cpp)
  target_link_libraries(python_cpp_reference PRIVATE cellframe::cellframe cellframe_warnings)
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.py ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES LABELS python SKIP_RETURN_CODE 77 TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CELLFRAME_TEST_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data;CELLFRAME_CPP_REFERENCE=$<TARGET_FILE:python_cpp_reference>")
  file(GLOB CELLFRAME_PYTHON_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  foreach(script ${CELLFRAME_PYTHON_EXAMPLES})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME example_python_${name} COMMAND ${Python3_EXECUTABLE} ${script})
    set_tests_properties(example_python_${name} PROPERTIES LABELS "example;python" SKIP_RETURN_CODE 77
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CELLFRAME_EXAMPLE_OUT=${PROJECT_BINARY_DIR}/examples/python-out")
  endforeach()
else()
  add_test(NAME python_tests COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: the Python module is not built: ${CELLFRAME_PYTHON_MISSING}")
  set_tests_properties(python_tests PROPERTIES LABELS python SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
