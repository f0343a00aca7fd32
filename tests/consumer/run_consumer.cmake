# cmake -P script run by ctest: installs the already-built cellframe into a private prefix and
# builds the consumer against it (MODE=find_package or MODE=pkg-config), or builds the consumer
# with add_subdirectory of the source tree (MODE=add_subdirectory); then runs it.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR MODE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

# The parent build's compiler launcher (ccache), if any, so that a rebuild of unchanged sources is quick.
set(launcher_arg)
if(DEFINED LAUNCHER AND NOT LAUNCHER STREQUAL "")
  set(launcher_arg -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()

if(MODE STREQUAL "python")
  # the README's acceptance line, against the installed module only (not build/python)
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
  set(site ${prefix}/${PYTHON_INSTALL_DIR})
  if(NOT EXISTS ${site}/cellframe.pyi)
    message(FATAL_ERROR "the install lacks the type stubs ${site}/cellframe.pyi")
  endif()
  set(ENV{PYTHONPATH} ${site})
  execute_process(COMMAND ${PYTHON} -c
                    "import cellframe; print(cellframe.__file__); print(cellframe.Pose.from_xyzwpr(550,0,300,180,0,90))"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "import cellframe from ${site} failed (${rc}):\n${out}\n${err}")
  endif()
  string(FIND "${out}" "${site}/cellframe." at_file)
  string(FIND "${out}" "Pose(x=550.000, y=0.000, z=300.000, w=180.000, p=0.000, r=90.000)" at_pose)
  if(at_file EQUAL -1 OR at_pose EQUAL -1)
    message(FATAL_ERROR "the installed module did not print what the README says, or came from elsewhere:\n${out}")
  endif()
  message(STATUS "${out}")
  return()
endif()

if(MODE STREQUAL "add_subdirectory")
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build -DCELLFRAME_SOURCE_DIR=${SOURCE_DIR}
      ${launcher_arg})
else()
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
  foreach(f include/cellframe/cellframe.hpp include/cellframe/version.hpp lib/cmake/cellframe/cellframeConfig.cmake
            lib/cmake/cellframe/cellframeConfigVersion.cmake lib/pkgconfig/cellframe.pc
            share/doc/cellframe/README.md share/doc/cellframe/docs/cli.md share/doc/cellframe/docs/fanuc-ls.md)
    if(NOT EXISTS ${prefix}/${f})
      message(FATAL_ERROR "the install lacks ${f}")
    endif()
  endforeach()
endif()

if(MODE STREQUAL "find_package" AND EXISTS ${prefix}/bin/cellframe)
  # the installed tool finds the installed documentation pages
  execute_process(COMMAND ${prefix}/bin/cellframe help OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  string(FIND "${out}" "in ${prefix}/share/doc/cellframe/docs" at)
  if(NOT rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "the installed cellframe does not find its docs in ${prefix}/share/doc/cellframe/docs:\n${out}")
  endif()
endif()

if(MODE STREQUAL "find_package")
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
      ${launcher_arg})
endif()

if(MODE STREQUAL "pkg-config")
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  execute_process(COMMAND pkg-config --cflags --libs cellframe OUTPUT_VARIABLE flags RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config does not find cellframe in ${prefix}/lib/pkgconfig")
  endif()
  separate_arguments(flags UNIX_COMMAND "${flags}")
  file(MAKE_DIRECTORY ${WORK_DIR}/build)
  # the .pc file does not force a language standard: the consumer chooses one (C++20 or later)
  run(c++ -std=c++20 ${SOURCE_DIR}/tests/consumer/main.cpp ${flags} -o ${WORK_DIR}/build/consumer)
else()
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2 --target consumer)
endif()
run(${WORK_DIR}/build/consumer)
