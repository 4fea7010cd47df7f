cmake_minimum_required(VERSION 3.25)
project(tremor VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Tremor propagation in the upper limb and the design of suppression interventions")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Options are on by default only when this is the top-level project.
set(_tremor_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_tremor_top ON)
endif()
option(TREMOR_BUILD_TESTS "Build the unit tests" ${_tremor_top})
option(TREMOR_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ${_tremor_top})
option(TREMOR_PYTHON "Build the Python module tremor (pybind11, NumPy; scripts/install-python.sh installs it)" OFF)
option(TREMOR_NATIVE "Compile for the build machine's instruction set (-march=native)" OFF)
# Checked builds, each in a build folder of its own (scripts/test-sanitizers.sh, scripts/test-fuzz.sh):
option(TREMOR_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (-O1, assertions on, baseline SIMD kernels only)" OFF)
option(TREMOR_FUZZ "Build only the loaders (io and the files of the layers below that they call) and their libFuzzer harnesses (Clang)" OFF)
if(TREMOR_SANITIZE AND TREMOR_FUZZ)
  message(FATAL_ERROR "TREMOR_SANITIZE and TREMOR_FUZZ are separate builds: configure each in its own build folder")
endif()

set(TREMOR_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
if(TREMOR_SANITIZE)
  # -O1 after the build type's flags wins; assertions (Eigen's index checks) stay on unless
  # NDEBUG comes from the build type. -g1 (line tables) is all the reports' stack traces need and
  # compiles faster than -g. The AVX-512 and AVX2 copies of the response kernels are compiled
  # without instrumentation (below, after the response layer): under the sanitizers they took
  # minutes per file here. The tests' own code is compiled at -O0 (tests/CMakeLists.txt).
  add_compile_options(${TREMOR_SANITIZER_FLAGS} -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
  set(TREMOR_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
endif()
if(TREMOR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TREMOR_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything is instrumented for coverage; the harnesses link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link ${TREMOR_SANITIZER_FLAGS} -O1 -g
                      -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage-ignore.txt)
  add_link_options(-fsanitize=address,undefined)
  set(TREMOR_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(TREMOR_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)

# ---- the layers ------------------------------------------------------------------------------
# One library per layer (ARCHITECTURE.md), each linking only the layers below it:
#   model <- response <- interventions <- objectives <- optimise <- problem <- {studies, io} <- report
# and the command line on top. A layer sees the public headers of the layers it links and no
# others: each layer's headers are reached through an include root of its own in the build tree
# (a symbolic link to include/tremor/<layer>), so `#include "tremor/report/..."` from a lower layer
# fails to compile. Installed, all headers sit under include/tremor/ as usual.
set(TREMOR_LAYER_ROOTS ${PROJECT_BINARY_DIR}/layer-include)

# LOADER_SOURCES names the files of a layer that the loaders (load_model, parse_model,
# load_analysis_problem, load_intervention_problem) call, directly or not. The fuzz build
# (TREMOR_FUZZ) compiles only those: a layer without any is a header-only library there. A file
# missing from the list shows as an undefined reference when the harnesses link.
function(tremor_layer layer)
  cmake_parse_arguments(L "" "" "PUBLIC_DEPS;PRIVATE_DEPS;LOADER_SOURCES" ${ARGN})
  set(root ${TREMOR_LAYER_ROOTS}/${layer})
  file(MAKE_DIRECTORY ${root}/tremor)
  if(NOT EXISTS ${root}/tremor/${layer})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/tremor/${layer} ${root}/tremor/${layer} SYMBOLIC)
  endif()
  if(TREMOR_FUZZ)
    set(sources "")
    foreach(name IN LISTS L_LOADER_SOURCES)
      file(GLOB matched CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/${name})
      list(APPEND sources ${matched})
    endforeach()
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  endif()
  if(NOT sources)
    add_library(tremor_${layer} INTERFACE)
    add_library(tremor::${layer} ALIAS tremor_${layer})
    target_include_directories(tremor_${layer} INTERFACE ${root})
    target_link_libraries(tremor_${layer} INTERFACE ${L_PUBLIC_DEPS})
    return()
  endif()
  add_library(tremor_${layer} ${sources})
  add_library(tremor::${layer} ALIAS tremor_${layer})
  set_target_properties(tremor_${layer} PROPERTIES EXPORT_NAME ${layer} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tremor_${layer} PUBLIC $<BUILD_INTERFACE:${root}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(tremor_${layer} PUBLIC ${L_PUBLIC_DEPS} PRIVATE ${L_PRIVATE_DEPS})
  target_compile_options(tremor_${layer} PRIVATE -Wall -Wextra -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
    target_compile_options(tremor_${layer} PRIVATE -Wno-restrict)
  endif()
  if(TREMOR_NATIVE)
    target_compile_options(tremor_${layer} PUBLIC -march=native)
  endif()
  if(TREMOR_SANITIZE)
    # Code using a sanitized layer must be compiled and linked with the sanitizers too: Eigen
    # allocates differently under AddressSanitizer (it does not count on malloc's alignment), so
    # a matrix made in the library and freed by unsanitized code is a bad free. This reaches the
    # installed package's consumers.
    # A consumer with the property TREMOR_UNINSTRUMENTED (the tests' own code) links the runtimes
    # without compiling for them; it then defines EIGEN_MALLOC_ALREADY_ALIGNED=0 itself, so that it
    # allocates as the libraries do.
    target_compile_options(tremor_${layer} INTERFACE $<$<NOT:$<BOOL:$<TARGET_PROPERTY:TREMOR_UNINSTRUMENTED>>>:-fsanitize=address,undefined>)
    target_link_options(tremor_${layer} INTERFACE -fsanitize=address,undefined)
  endif()
  set_property(GLOBAL APPEND PROPERTY TREMOR_LAYERS tremor_${layer})
endfunction()

include(GNUInstallDirs)
tremor_layer(model PUBLIC_DEPS Eigen3::Eigen LOADER_SOURCES limb_model.cpp kinematics.cpp)
tremor_layer(response PUBLIC_DEPS tremor::model LOADER_SOURCES frequency_grid.cpp input_signals.cpp decay.cpp state_space.cpp)
if(TREMOR_SANITIZE)
  # The wide kernels work on the arrays their instrumented callers lay out and read back, and
  # allocate nothing; Eigen's allocation is kept as in the instrumented files (which see
  # __SANITIZE_ADDRESS__ and so do not count on malloc's alignment), so that the two agree.
  set_source_files_properties(src/response/response_kernel_wide.cpp src/response/batch_kernel_wide.cpp PROPERTIES
                              COMPILE_OPTIONS "-fno-sanitize=all;-DEIGEN_MALLOC_ALREADY_ALIGNED=0")
endif()
tremor_layer(interventions PUBLIC_DEPS tremor::response LOADER_SOURCES intervention.cpp)
tremor_layer(objectives PUBLIC_DEPS tremor::interventions LOADER_SOURCES objective_spec.cpp)
tremor_layer(optimise PUBLIC_DEPS tremor::objectives PRIVATE_DEPS NLopt::nlopt PkgConfig::IPOPT Threads::Threads
             LOADER_SOURCES placement_count.cpp nlopt_names.cpp)
tremor_layer(problem PUBLIC_DEPS tremor::optimise LOADER_SOURCES *.cpp)
tremor_layer(io PUBLIC_DEPS tremor::problem PRIVATE_DEPS nlohmann_json::nlohmann_json LOADER_SOURCES *.cpp)
if(TREMOR_FUZZ)
  # The loaders and their harnesses, nothing else: no studies, reports, command or installation.
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
tremor_layer(studies PUBLIC_DEPS tremor::problem)
tremor_layer(report PUBLIC_DEPS tremor::studies)

if(TREMOR_SANITIZE)
  # The sanitizers' default options and LeakSanitizer's suppressions, linked into each program.
  file(READ ${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp TREMOR_LSAN_SUPPRESSIONS)
  configure_file(tests/sanitizers/sanitizer_defaults.cpp.in sanitizer_defaults.cpp @ONLY)
  add_library(tremor_sanitizer_defaults OBJECT ${PROJECT_BINARY_DIR}/sanitizer_defaults.cpp)
endif()

file(GLOB TREMOR_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(tremor ${TREMOR_CLI_SOURCES})
target_link_libraries(tremor PRIVATE tremor::report tremor::io CLI11::CLI11)
if(TREMOR_SANITIZE)
  target_link_libraries(tremor PRIVATE tremor_sanitizer_defaults)
endif()
target_compile_options(tremor PRIVATE -Wall -Wextra)
# The command's files compiled as one (a unity build): each of them parses CLI11, a large header,
# which was most of their compile time (about 15 s a file under the sanitizers).
set_target_properties(tremor PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# ---- installation: headers, libraries, the command and a CMake package ------------------------
# find_package(tremor CONFIG REQUIRED) then link tremor::response (or any other layer).
include(CMakePackageConfigHelpers)
get_property(_tremor_layers GLOBAL PROPERTY TREMOR_LAYERS)
install(TARGETS tremor ${_tremor_layers} EXPORT tremorTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tremor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(TREMOR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tremor)
install(EXPORT tremorTargets NAMESPACE tremor:: DESTINATION ${TREMOR_CMAKE_DIR})
configure_package_config_file(cmake/tremorConfig.cmake.in ${PROJECT_BINARY_DIR}/tremorConfig.cmake
                              INSTALL_DESTINATION ${TREMOR_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tremorConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tremorConfig.cmake ${PROJECT_BINARY_DIR}/tremorConfigVersion.cmake
        DESTINATION ${TREMOR_CMAKE_DIR})

if(TREMOR_PYTHON)
  # Debian's interpreter, whose NumPy and pytest the module is built and tested against (a python3
  # earlier on PATH, from a virtual environment or a version manager, is not the one installed to).
  if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module")
  endif()
  add_subdirectory(src/cli/python)
endif()
if(TREMOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TREMOR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
