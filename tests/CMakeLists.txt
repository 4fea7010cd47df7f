# Unit tests: one Catch2 executable; every TEST_CASE is registered with CTest on its own so that
# `ctest -j2` runs them in parallel and CI sees their count.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

file(GLOB TREMOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tremor_tests main.cpp test_support.cpp json_schema_check.cpp ${TREMOR_TEST_SOURCES})
target_link_libraries(tremor_tests PRIVATE tremor_report tremor_io Catch2::Catch2 nlohmann_json::nlohmann_json)
target_include_directories(tremor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tremor_tests PRIVATE
  TREMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TREMOR_CLI="$<TARGET_FILE:tremor>")
add_dependencies(tremor_tests tremor)
if(TREMOR_SANITIZE)
  target_link_libraries(tremor_tests PRIVATE tremor_sanitizer_defaults)
  # The tests' own code, still sanitized, at -O0: the time is spent in the libraries and the
  # command (at -O1), and Catch2's expanded assertions compile about 2.5 times faster unoptimised.
  target_compile_options(tremor_tests PRIVATE -O0)
endif()
catch_discover_tests(tremor_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The response kernels are compiled for AVX-512, AVX2 and baseline x86-64 and the CPU's widest
# runs; these run the response tests again on the narrower ones (a CPU without a set runs its
# widest instead, so they pass there too, testing what that CPU has; so does the TREMOR_SANITIZE
# build, which compiles the baseline kernels alone).
foreach(isa avx2 baseline)
  add_test(NAME "response kernels with TREMOR_INSTRUCTION_SET=${isa}" COMMAND tremor_tests "[response]"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("response kernels with TREMOR_INSTRUCTION_SET=${isa}" PROPERTIES
                       ENVIRONMENT "TREMOR_INSTRUCTION_SET=${isa}")
endforeach()

# The installed package is usable: a project outside the tree finds it with
# find_package(tremor CONFIG REQUIRED), links tremor::response and computes one G(jw).
add_test(NAME "installed package: find_package(tremor) and tremor::response from a consumer project"
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${PROJECT_BINARY_DIR}/consumer-test -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
