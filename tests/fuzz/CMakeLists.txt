# libFuzzer harnesses of the loaders, built by the top-level option TREMOR_FUZZ (Clang, with
# AddressSanitizer and UndefinedBehaviorSanitizer). One harness per input format:
#   model     tremor::parse_model                 seeds: problems/models/*.json
#   analysis  tremor::load_analysis_problem       seeds: the shipped analysis problems
#   evaluate  tremor::load_intervention_problem   seeds: the shipped problems with "interventions"
#   sweep     tremor::load_intervention_problem   seeds: the shipped problems with "sweep"
#   optimise  tremor::load_intervention_problem   seeds: the shipped problems with "candidates"
# The seed corpus of each is copied from problems/ at configure time (a changed or new shipped
# file is copied again), plus the committed seeds in tests/fuzz/seeds/<harness>/ (regressions).
# CTest runs each harness for TREMOR_FUZZ_SECONDS; scripts/fuzz-long.sh runs one for longer.
set(TREMOR_FUZZ_SECONDS 10 CACHE STRING "Seconds of each harness's bounded CTest run")

add_library(tremor_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(tremor_fuzz_support PUBLIC tremor::io)
target_compile_definitions(tremor_fuzz_support PRIVATE TREMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# evaluate, sweep and optimise share one loader, so one compiled harness.
add_library(tremor_fuzz_intervention_problem OBJECT intervention_problem_fuzzer.cpp)
target_link_libraries(tremor_fuzz_intervention_problem PRIVATE tremor_fuzz_support tremor::io)
set(harness_source_model model_fuzzer.cpp)
set(harness_source_analysis analysis_problem_fuzzer.cpp)
set(harness_dict_model model.dict)
set(harness_dict_analysis analysis_problem.dict)
foreach(h evaluate sweep optimise)
  set(harness_source_${h} $<TARGET_OBJECTS:tremor_fuzz_intervention_problem>)
  set(harness_dict_${h} intervention_problem.dict)
endforeach()

# Which shipped problems seed which harness: by format, and for the intervention format by the
# command the file is for (the key that command needs).
file(GLOB shipped_models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/problems/models/*.json)
file(GLOB shipped_problems CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/problems/*.json)
set(seeds_model ${shipped_models})
foreach(f IN LISTS shipped_problems)
  file(READ ${f} text)
  if(text MATCHES "\"tremor-analysis-problem/1\"")
    list(APPEND seeds_analysis ${f})
  elseif(text MATCHES "\"tremor-intervention-problem/1\"")
    if(text MATCHES "\"interventions\"")
      list(APPEND seeds_evaluate ${f})
    endif()
    if(text MATCHES "\"sweep\"")
      list(APPEND seeds_sweep ${f})
    endif()
    if(text MATCHES "\"candidates\"")
      list(APPEND seeds_optimise ${f})
    endif()
  endif()
endforeach()

set(TREMOR_FUZZ_HARNESSES model analysis evaluate sweep optimise)
foreach(h IN LISTS TREMOR_FUZZ_HARNESSES)
  if(NOT seeds_${h})
    message(FATAL_ERROR "no shipped file seeds the ${h} harness")
  endif()
  set(target tremor_fuzz_${h})
  add_executable(${target} ${harness_source_${h}})
  target_link_libraries(${target} PRIVATE tremor_fuzz_support tremor::io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)

  set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/${h})
  set(corpus_dir ${CMAKE_CURRENT_BINARY_DIR}/corpus/${h})
  set(findings_dir ${CMAKE_CURRENT_BINARY_DIR}/findings)
  file(REMOVE_RECURSE ${seed_dir})
  file(MAKE_DIRECTORY ${seed_dir} ${corpus_dir} ${findings_dir})
  set(copied "")
  foreach(f IN LISTS seeds_${h})
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${seed_dir}/${name} COPYONLY)
    list(APPEND copied ${seed_dir}/${name})
  endforeach()
  set(committed ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h})

  # The shipped seeds must load: a harness whose every input is refused (a workspace without the
  # models, say) would fuzz nothing but the first error.
  add_test(NAME "fuzz ${h}: the shipped seeds load" COMMAND ${target} ${copied})
  set_tests_properties("fuzz ${h}: the shipped seeds load" PROPERTIES ENVIRONMENT "TREMOR_FUZZ_SEEDS_MUST_LOAD=1")

  # The bounded run: the committed and shipped seeds, then TREMOR_FUZZ_SECONDS of fuzzing. New
  # inputs go to the corpus folder in the build tree, a failing input to findings/.
  add_test(NAME "fuzz ${h}: ${TREMOR_FUZZ_SECONDS} s without a finding"
           COMMAND ${target} -max_total_time=${TREMOR_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${harness_dict_${h}} -print_final_stats=1
                   -artifact_prefix=${findings_dir}/${h}- ${corpus_dir} ${seed_dir} ${committed})
endforeach()
