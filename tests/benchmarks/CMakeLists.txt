# The benchmarks target: every tests/benchmarks/bench_*.cpp, each pairing cellframe with a
# baseline (raw Eigen, KDL) in the same binary. Run: cmake --build build --target benchmarks
# and then build/tests/benchmarks/bench_<name>. Not part of ctest: tests assert correctness only.
file(GLOB CELLFRAME_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_custom_target(benchmarks)
find_package(orocos_kdl QUIET)
foreach(src ${CELLFRAME_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE cellframe::cellframe benchmark::benchmark benchmark::benchmark_main)
  # No -march=native: the compiled library is built without it, and mixing Eigen objects of two
  # alignment settings across that boundary is undefined behaviour.
  if(orocos_kdl_FOUND AND name MATCHES "kdl")
    target_include_directories(${name} PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
  add_dependencies(benchmarks ${name})
endforeach()

# Compile time of the headers (docs/performance.md, "Compile time"): a script, not a test. Run with
# cmake --build build --target compile_time (not built by default, not part of `benchmarks`).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  get_target_property(CELLFRAME_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  add_custom_target(compile_time
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compile_time.py --cxx ${CMAKE_CXX_COMPILER}
            --flag=-std=c++20 --flag=-O0 --include ${CELLFRAME_EIGEN_INCLUDE} --include ${PROJECT_SOURCE_DIR}/include
            --include ${CELLFRAME_GENERATED_INCLUDE_DIR} --repeat 5
            Eigen/Dense cellframe/core/pose.hpp cellframe/cellframe.hpp
    COMMENT "Compile time of a program including <Eigen/Dense>, <cellframe/core/pose.hpp>, <cellframe/cellframe.hpp>"
    VERBATIM)
endif()

# End-to-end throughput of the CLI on large generated .LS programs (docs/performance.md, "CLI
# throughput"): a script, not a test. Run with cmake --build build --target cli_throughput.
if(Python3_Interpreter_FOUND AND TARGET cellframe_cli)
  add_custom_target(cli_throughput
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_throughput.py --cli $<TARGET_FILE:cellframe_cli>
    DEPENDS cellframe_cli
    COMMENT "Throughput of cellframe ls info / ls shift / ls shift --dry-run --json on 10,000 to 100,000 points"
    USES_TERMINAL
    VERBATIM)
endif()

# Throughput of the vectorised Python API against the C++ loop (docs/performance.md, "Python"):
# a script, not a test. Run with cmake --build build --target bench_python.
if(TARGET cellframe_python)
  add_custom_target(bench_python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
            ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py
    DEPENDS cellframe_python
    COMMENT "Pose @ N×3 points from Python against the C++ loop; the batch functions against Python loops"
    USES_TERMINAL
    VERBATIM)
endif()
