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
# The tests' own code is compiled at -O0, in batches of 8 files (a unity build): the time of a run
# is spent in the libraries and the command, which keep their build's optimisation, while Catch2's
# expanded assertions compile about 2.5 times faster unoptimised, and the batches parse Catch2,
# Eigen and the project's headers once per 8 files. (Measured on 2 cores: the tests' compile time
# falls from 282 s to about 150 s of CPU in the Release build; a run takes 39 s instead of 31 s.)
set_target_properties(tremor_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_compile_options(tremor_tests PRIVATE -O0)
if(TREMOR_SANITIZE)
  target_link_libraries(tremor_tests PRIVATE tremor_sanitizer_defaults)
  # Under the sanitizers the tests' own code (Catch2's expanded assertions, the set-up) is not
  # instrumented: the libraries and the command it calls are, and the runtimes still watch every
  # allocation, leak and bad free of the process. Instrumenting the test files made them compile
  # about 1.75 times slower (26 s against 15 s for one batch) and checked nothing of the tool's.
  # Eigen allocates there as in the instrumented files (which see __SANITIZE_ADDRESS__).
  set_target_properties(tremor_tests PROPERTIES TREMOR_UNINSTRUMENTED ON)
  target_compile_options(tremor_tests PRIVATE -fno-sanitize=all)
  target_compile_definitions(tremor_tests PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=0)
endif()
catch_discover_tests(tremor_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The response kernels are compiled for AVX-512, AVX2 and baseline x86-64 and the CPU's widest
# runs; these run the response tests again on the narrower ones (a CPU without a set runs its
# widest instead, so they pass there too, testing what that CPU has).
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

# The catalogue of malformed inputs (tests/catalogue/cases.json, issue 9): one CTest case per
# entry, "catalogue: <class>: <name>", run by tests/catalogue/run_case.py against the built tremor.
# A case whose fix belongs to another change carries "pending" and is registered DISABLED (CTest
# lists it as not run) until that change lands and removes the flag.
# Debian's interpreter (scripts/install-deps.sh) first: a version manager's shim found earlier on
# PATH can cost half a second a start, which over 150 cases is a minute of CI.
find_program(TREMOR_PYTHON3 NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
if(NOT TREMOR_PYTHON3)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(TREMOR_PYTHON3 ${Python3_EXECUTABLE})
endif()
set(TREMOR_CATALOGUE ${CMAKE_CURRENT_SOURCE_DIR}/catalogue/cases.json)
# Under the sanitizers the address-space bounds cannot apply (see run_case.py's SANITIZED).
set(catalogue_sanitized "")
if(TREMOR_SANITIZE)
  set(catalogue_sanitized --sanitized)
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TREMOR_CATALOGUE})
file(READ ${TREMOR_CATALOGUE} catalogue_json)
string(JSON catalogue_count LENGTH "${catalogue_json}" cases)
math(EXPR catalogue_last "${catalogue_count} - 1")
foreach(i RANGE ${catalogue_last})
  string(JSON case_name GET "${catalogue_json}" cases ${i} name)
  string(JSON case_class GET "${catalogue_json}" cases ${i} class)
  string(JSON case_pending ERROR_VARIABLE no_pending GET "${catalogue_json}" cases ${i} pending)
  set(test_name "catalogue: ${case_class}: ${case_name}")
  add_test(NAME "${test_name}"
           COMMAND ${TREMOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/catalogue/run_case.py --tremor $<TARGET_FILE:tremor>
                   --source ${PROJECT_SOURCE_DIR} --work ${PROJECT_BINARY_DIR}/catalogue ${catalogue_sanitized} ${case_name})
  set_tests_properties("${test_name}" PROPERTIES LABELS catalogue TIMEOUT 120 SKIP_RETURN_CODE 77)
  if(no_pending STREQUAL "NOTFOUND")  # the case has "pending"
    set_tests_properties("${test_name}" PROPERTIES DISABLED TRUE)
  endif()
endforeach()

# The Python module's pytest suite (TREMOR_PYTHON): one CTest case per file of tests/python, run
# by the module's interpreter against the package assembled in the build tree, with the command
# built beside it (TREMOR_CLI) for the comparisons. Under the sanitizers the interpreter, which is
# not instrumented, loads AddressSanitizer's runtime first (LD_PRELOAD), as an instrumented
# extension needs; its leak check is off there, since the interpreter keeps its objects to the end.
if(TREMOR_PYTHON)
  set(python_env
      PYTHONPATH=${PROJECT_BINARY_DIR}/python
      TREMOR_CLI=$<TARGET_FILE:tremor>
      TREMOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      TREMOR_BUILD_DIR=${PROJECT_BINARY_DIR}
      TREMOR_CMAKE=${CMAKE_COMMAND}
      MPLBACKEND=Agg
      PYTHONDONTWRITEBYTECODE=1)
  if(TREMOR_SANITIZE)
    # With libstdc++ preloaded too: the interpreter does not link it, and AddressSanitizer, started
    # before it is loaded, would find no __cxa_throw to intercept (its CHECK fails at the first throw).
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE cxx_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_env LD_PRELOAD=${asan_runtime}:${cxx_runtime} ASAN_OPTIONS=detect_leaks=0)
  endif()
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    get_filename_component(stem ${file} NAME)
    add_test(NAME "python: tests/python/${stem}"
             COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties("python: tests/python/${stem}" PROPERTIES ENVIRONMENT "${python_env}" LABELS python TIMEOUT 600)
  endforeach()
endif()
