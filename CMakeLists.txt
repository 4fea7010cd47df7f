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
option(TREMOR_NATIVE "Compile for the build machine's instruction set (-march=native)" OFF)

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
function(tremor_layer layer)
  cmake_parse_arguments(L "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(root ${TREMOR_LAYER_ROOTS}/${layer})
  file(MAKE_DIRECTORY ${root}/tremor)
  if(NOT EXISTS ${root}/tremor/${layer})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/tremor/${layer} ${root}/tremor/${layer} SYMBOLIC)
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  add_library(tremor_${layer} ${sources})
  add_library(tremor::${layer} ALIAS tremor_${layer})
  set_target_properties(tremor_${layer} PROPERTIES EXPORT_NAME ${layer} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tremor_${layer} PUBLIC $<BUILD_INTERFACE:${root}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(tremor_${layer} PUBLIC ${L_PUBLIC_DEPS} PRIVATE ${L_PRIVATE_DEPS})
  # -Wno-restrict: GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
  target_compile_options(tremor_${layer} PRIVATE -Wall -Wextra -Wpedantic -Wno-restrict)
  if(TREMOR_NATIVE)
    target_compile_options(tremor_${layer} PUBLIC -march=native)
  endif()
  set_property(GLOBAL APPEND PROPERTY TREMOR_LAYERS tremor_${layer})
endfunction()

include(GNUInstallDirs)
tremor_layer(model PUBLIC_DEPS Eigen3::Eigen)
tremor_layer(response PUBLIC_DEPS tremor::model)
tremor_layer(interventions PUBLIC_DEPS tremor::response)
tremor_layer(objectives PUBLIC_DEPS tremor::interventions)
tremor_layer(optimise PUBLIC_DEPS tremor::objectives PRIVATE_DEPS NLopt::nlopt PkgConfig::IPOPT Threads::Threads)
tremor_layer(problem PUBLIC_DEPS tremor::optimise)
tremor_layer(studies PUBLIC_DEPS tremor::problem)
tremor_layer(io PUBLIC_DEPS tremor::problem PRIVATE_DEPS nlohmann_json::nlohmann_json)
tremor_layer(report PUBLIC_DEPS tremor::studies)

file(GLOB TREMOR_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(tremor ${TREMOR_CLI_SOURCES})
target_link_libraries(tremor PRIVATE tremor::report tremor::io CLI11::CLI11)
target_compile_options(tremor PRIVATE -Wall -Wextra)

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

if(TREMOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TREMOR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
