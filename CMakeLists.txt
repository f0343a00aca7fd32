cmake_minimum_required(VERSION 3.25)
project(cellframe VERSION 0.2.0 DESCRIPTION "Frame math of industrial robot programming" LANGUAGES CXX)

# A default build type only when cellframe is the top-level project: a consumer using
# add_subdirectory keeps its own.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CELLFRAME_BUILD_TESTS "Build the tests (GoogleTest)" ${PROJECT_IS_TOP_LEVEL})
option(CELLFRAME_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(CELLFRAME_BUILD_BENCHMARKS "Build the benchmarks target (Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(CELLFRAME_BUILD_CLI "Build and install the cellframe command-line tool (needs CLI11, nlohmann-json)" ${PROJECT_IS_TOP_LEVEL})
option(CELLFRAME_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev; on when pybind11 is found)" ${PROJECT_IS_TOP_LEVEL})
option(CELLFRAME_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CELLFRAME_INSTALL "Generate the install target" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(CELLFRAME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- library: header-mostly, compiled parts in src/ (the CLI in src/cli/ and the Python module in
# src/python/ are separate) ------------------------------------------------------------------------
file(GLOB_RECURSE CELLFRAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER CELLFRAME_SOURCES EXCLUDE REGEX "/src/(cli|python)/")
file(GLOB_RECURSE CELLFRAME_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/cellframe/*.hpp)
# The version header, generated from project(VERSION) above: the one place the version is written.
set(CELLFRAME_GENERATED_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
configure_file(cmake/version.hpp.in ${CELLFRAME_GENERATED_INCLUDE_DIR}/cellframe/version.hpp @ONLY)
add_library(cellframe ${CELLFRAME_SOURCES} ${CELLFRAME_HEADERS} ${CELLFRAME_GENERATED_INCLUDE_DIR}/cellframe/version.hpp)
add_library(cellframe::cellframe ALIAS cellframe)
set_target_properties(cellframe PROPERTIES EXPORT_NAME cellframe POSITION_INDEPENDENT_CODE ON)
target_compile_features(cellframe PUBLIC cxx_std_20)
target_include_directories(cellframe PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CELLFRAME_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cellframe PUBLIC Eigen3::Eigen)
# parse_ls reads /MN and /POS of a large program on two threads (src/fanuc/ls_read.cpp)
find_package(Threads REQUIRED)
target_link_libraries(cellframe PUBLIC Threads::Threads)

# Warnings as errors for the project's own code only (not imposed on users).
add_library(cellframe_warnings INTERFACE)
target_compile_options(cellframe_warnings INTERFACE -Wall -Wextra -Wconversion -Wshadow -Werror
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string operator+ at -O2
  # (GCC bug 105329); the warning is off for GCC 12 only.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
target_link_libraries(cellframe PRIVATE $<BUILD_INTERFACE:cellframe_warnings>)

# ---- command-line tool -------------------------------------------------------------------------
file(GLOB CELLFRAME_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
if(CELLFRAME_BUILD_CLI AND CELLFRAME_CLI_SOURCES)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(Threads REQUIRED)  # the progress line of long commands (src/cli/progress.cpp)
  add_executable(cellframe_cli ${CELLFRAME_CLI_SOURCES})
  set_target_properties(cellframe_cli PROPERTIES OUTPUT_NAME cellframe)
  target_link_libraries(cellframe_cli PRIVATE cellframe::cellframe CLI11::CLI11 nlohmann_json::nlohmann_json cellframe_warnings)
  target_link_libraries(cellframe_cli PRIVATE Threads::Threads)
  # `cellframe help PAGE` reads the installed docs next to the executable, or this source tree's
  target_compile_definitions(cellframe_cli PRIVATE CELLFRAME_INSTALL_DOCDIR="${CMAKE_INSTALL_DOCDIR}"
                                                   CELLFRAME_SOURCE_DOCS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/docs")
endif()

# ---- Python module `cellframe` (pybind11) ---------------------------------------------------------
# Built into build/python/ (PYTHONPATH=build/python), installed into the interpreter's
# site-packages under the install prefix (docs/python.md).
set(CELLFRAME_PYTHON_BUILT OFF)
if(CELLFRAME_BUILD_PYTHON AND CELLFRAME_SANITIZE)
  # An ASan-instrumented module cannot be loaded into the uninstrumented interpreter (the ASan
  # runtime must come first): the sanitizer build leaves the module out and its tests say so.
  set(CELLFRAME_PYTHON_MISSING "not built in the sanitizer build (CELLFRAME_SANITIZE): an ASan module does not load into an uninstrumented python3")
  message(STATUS "cellframe: the Python module is not built: ${CELLFRAME_PYTHON_MISSING}")
elseif(CELLFRAME_BUILD_PYTHON)
  # Debian's interpreter (/usr/bin/python3, with python3-numpy, -scipy and -pytest) unless
  # -DPython3_EXECUTABLE=... names another: a pyenv or virtualenv python earlier in PATH would
  # otherwise be found first, and the module would not import into /usr/bin/python3.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    file(GLOB CELLFRAME_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/python/*.cpp)
    # NO_EXTRAS: no link-time optimisation and no strip. LTO of the pybind11 code took minutes of
    # link time on two cores and gains nothing measurable: the vectorised loops (Pose @ N×3 and
    # the batch functions) sit in one translation unit each, next to the library code they call.
    pybind11_add_module(cellframe_python MODULE NO_EXTRAS ${CELLFRAME_PYTHON_SOURCES})
    set_target_properties(cellframe_python PROPERTIES OUTPUT_NAME cellframe
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
    target_link_libraries(cellframe_python PRIVATE cellframe::cellframe cellframe_warnings)
    # The type stubs next to the module, in the build tree as in the install (editors find them).
    add_custom_command(TARGET cellframe_python POST_BUILD
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/src/python/cellframe.pyi
                               ${CMAKE_CURRENT_BINARY_DIR}/python/cellframe.pyi
                       VERBATIM)
    # site-packages relative to the prefix, as the interpreter searches it (Debian: lib/python3.X/dist-packages);
    # set here, before tests/ (the install test reads it) and the install rules
    execute_process(COMMAND ${Python3_EXECUTABLE} -c
                      "import sys, sysconfig; v = '%d.%d' % sys.version_info[:2]; d = 'lib/python%s/dist-packages' % v; print(d if any(p.endswith(d) for p in sys.path) else sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '/', 'base': '/'}).lstrip('/'))"
                    OUTPUT_VARIABLE CELLFRAME_PYTHON_SITEARCH OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(CELLFRAME_PYTHON_INSTALL_DIR "${CELLFRAME_PYTHON_SITEARCH}" CACHE STRING
        "Where cmake --install puts the Python module, relative to the prefix")
    set(CELLFRAME_PYTHON_BUILT ON)
  else()
    set(CELLFRAME_PYTHON_MISSING "pybind11 (Debian pybind11-dev) or the Python development files (python3-dev) were not found: install them and reconfigure")
    message(STATUS "cellframe: the Python module is not built: ${CELLFRAME_PYTHON_MISSING}")
  endif()
else()
  set(CELLFRAME_PYTHON_MISSING "CELLFRAME_BUILD_PYTHON is OFF: configure with -DCELLFRAME_BUILD_PYTHON=ON")
endif()

# ---- examples, tests, benchmarks -----------------------------------------------------------------
if(CELLFRAME_BUILD_TESTS)
  enable_testing()
endif()
if(CELLFRAME_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CELLFRAME_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(CELLFRAME_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(tests/benchmarks)
  else()
    message(STATUS "cellframe: Google Benchmark not found, the benchmarks target is not built")
  endif()
endif()

# ---- install: headers, library, CMake package, pkg-config ---------------------------------------
if(CELLFRAME_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/cellframe DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${CELLFRAME_GENERATED_INCLUDE_DIR}/cellframe/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cellframe)
  install(TARGETS cellframe EXPORT cellframeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(CELLFRAME_PYTHON_BUILT)
    install(TARGETS cellframe_python LIBRARY DESTINATION ${CELLFRAME_PYTHON_INSTALL_DIR})
    install(FILES src/python/cellframe.pyi DESTINATION ${CELLFRAME_PYTHON_INSTALL_DIR})
  endif()
  if(TARGET cellframe_cli)
    install(TARGETS cellframe_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  # the documentation next to the tool and the headers: share/doc/cellframe/{README.md, CHANGELOG.md, docs/*.md}
  install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
  set(CELLFRAME_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cellframe)
  install(EXPORT cellframeTargets NAMESPACE cellframe:: DESTINATION ${CELLFRAME_CMAKE_DIR})
  configure_package_config_file(cmake/cellframeConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/cellframeConfig.cmake INSTALL_DESTINATION ${CELLFRAME_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cellframeConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cellframeConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/cellframeConfigVersion.cmake
          DESTINATION ${CELLFRAME_CMAKE_DIR})
  file(RELATIVE_PATH CELLFRAME_PC_TO_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
  configure_file(cmake/cellframe.pc.in ${CMAKE_CURRENT_BINARY_DIR}/cellframe.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cellframe.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
