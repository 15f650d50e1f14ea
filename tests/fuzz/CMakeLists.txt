# One fuzz target per reader of outside input, each with its corpus in corpus/<name>/. Two ways to build them:
# - GRASP_FUZZ=ON (clang): libFuzzer executables, target `fuzzers`, run by scripts/fuzz.sh; every component they link
#   is instrumented.
# - the normal and sanitizer builds: <name>_replay runs the target once over its corpus, as the test
#   fuzz_corpus.<name>, so every regression input a fuzzer found is checked on every build.
if(GRASP_FUZZ)
  add_custom_target(fuzzers)
endif()
function(grasp_add_fuzzer name)
  cmake_parse_arguments(FUZZER "" "" "LINK" ${ARGN})
  if(GRASP_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${name})
    target_link_libraries(${name} PRIVATE ${FUZZER_LINK})
  else()
    add_executable(${name}_replay ${name}.cpp replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE ${FUZZER_LINK})
    add_test(NAME fuzz_corpus.${name} COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endfunction()

grasp_add_fuzzer(fuzz_dataset LINK grasp_dataset grasp_util)
grasp_add_fuzzer(fuzz_plugin_config LINK grasp_config grasp_util)
grasp_add_fuzzer(fuzz_configs LINK grasp_postprocess grasp_selection grasp_synthesis grasp_daemon grasp_evaluation
                 grasp_dataset grasp_config grasp_util)
grasp_add_fuzzer(fuzz_tracker_protocol LINK grasp_tracker)
grasp_add_fuzzer(fuzz_api_requests LINK grasp_daemon grasp_util)
grasp_add_fuzzer(fuzz_grasp_formats LINK grasp_interop grasp_util)
grasp_add_fuzzer(fuzz_acronym_structure LINK grasp_interop grasp_util HDF5::HDF5)
