# libFuzzer targets, one per reader of outside input (GRASP_FUZZ=ON, clang; scripts/fuzz.sh builds the `fuzzers`
# target and runs each from its checked-in corpus in corpus/<name>/). Every component they link is instrumented.
add_custom_target(fuzzers)
function(grasp_add_fuzzer name)
  cmake_parse_arguments(FUZZER "" "" "LINK" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${FUZZER_LINK})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

grasp_add_fuzzer(fuzz_dataset LINK grasp_dataset grasp_util)
grasp_add_fuzzer(fuzz_plugin_config LINK grasp_config grasp_util)
grasp_add_fuzzer(fuzz_configs LINK grasp_postprocess grasp_selection grasp_synthesis grasp_daemon grasp_util)
grasp_add_fuzzer(fuzz_tracker_protocol LINK grasp_tracker)
grasp_add_fuzzer(fuzz_api_requests LINK grasp_daemon grasp_util)
