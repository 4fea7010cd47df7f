# Unit tests: one Catch2 executable; every TEST_CASE is registered with CTest on its own so that
# `ctest -j2` runs them in parallel and CI sees their count.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

file(GLOB TREMOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tremor_tests main.cpp test_support.cpp json_schema_check.cpp ${TREMOR_TEST_SOURCES})
target_link_libraries(tremor_tests PRIVATE tremor_core Catch2::Catch2 nlohmann_json::nlohmann_json)
target_include_directories(tremor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tremor_tests PRIVATE
  TREMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TREMOR_CLI="$<TARGET_FILE:tremor>")
add_dependencies(tremor_tests tremor)
catch_discover_tests(tremor_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
