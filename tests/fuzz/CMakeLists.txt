# The fuzzing harness: three targets over what reads untrusted text (model files, campaign files, the
# CLI's value flags). With SPLASH_FUZZ=ON (clang; tests/fuzz/fuzz.sh configures it with ASan and UBSan)
# they link libFuzzer; otherwise each replays the committed corpus and the shipped files as a test.
set(fuzz_model_file_libraries splash::splash_static)
set(fuzz_campaign_file_libraries splash_campaign)
set(fuzz_cli_values_libraries splash_cli_values)
set(fuzz_model_file_seeds "${PROJECT_SOURCE_DIR}/models")
set(fuzz_campaign_file_seeds "${PROJECT_SOURCE_DIR}/calibration/campaigns")
set(fuzz_cli_values_seeds "")

foreach(target model_file campaign_file cli_values)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_${target}_libraries})
  if(SPLASH_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${target} PRIVATE replay_main.cpp)
    add_test(NAME fuzz.${target}_corpus
             COMMAND fuzz_${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}" ${fuzz_${target}_seeds})
    set_tests_properties(fuzz.${target}_corpus PROPERTIES LABELS runtime)
  endif()
endforeach()
target_include_directories(fuzz_campaign_file PRIVATE "${PROJECT_SOURCE_DIR}/calibration")
