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

# One .cpp per public header under src/<module>/; src/cli/ holds the command-line front end.
file(GLOB_RECURSE TREMOR_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/model/*.cpp ${PROJECT_SOURCE_DIR}/src/response/*.cpp
  ${PROJECT_SOURCE_DIR}/src/interventions/*.cpp ${PROJECT_SOURCE_DIR}/src/objectives/*.cpp
  ${PROJECT_SOURCE_DIR}/src/optimise/*.cpp ${PROJECT_SOURCE_DIR}/src/analysis/*.cpp
  ${PROJECT_SOURCE_DIR}/src/io/*.cpp ${PROJECT_SOURCE_DIR}/src/report/*.cpp)
add_library(tremor_core ${TREMOR_CORE_SOURCES})
add_library(tremor::core ALIAS tremor_core)
target_include_directories(tremor_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(tremor_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json NLopt::nlopt PkgConfig::IPOPT)
target_include_directories(tremor_core PRIVATE ${PROJECT_SOURCE_DIR}/src/io ${PROJECT_SOURCE_DIR}/src/report
  ${PROJECT_SOURCE_DIR}/src/response)
# -Wno-restrict: GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
target_compile_options(tremor_core PRIVATE -Wall -Wextra -Wpedantic -Wno-restrict)
if(TREMOR_NATIVE)
  target_compile_options(tremor_core PUBLIC -march=native)
endif()
set_target_properties(tremor_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB TREMOR_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(tremor ${TREMOR_CLI_SOURCES})
target_link_libraries(tremor PRIVATE tremor_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(tremor PRIVATE -Wall -Wextra)

include(GNUInstallDirs)
install(TARGETS tremor tremor_core EXPORT tremorTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tremor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT tremorTargets NAMESPACE tremor:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tremor)

if(TREMOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TREMOR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
