gazelab_test(test_fuzz_command_stream fuzz)

# Coverage-guided fuzz targets. Every build replays each target's kept corpus (tests/fuzz/corpus/<target>/, seeds
# and every crasher found) once through the target: fuzz.replay_<target>. With GAZELAB_FUZZ (clang-14: the asan
# preset) each target is also a libFuzzer binary, fuzz_<target>, and fuzz.search_<target> searches for
# GAZELAB_FUZZ_SECONDS from that corpus (label fuzz_search); new crashers land in build-asan/fuzz/artifacts/.
set(GAZELAB_FUZZ_TARGETS scenario rig head sweep maestro dynamixel visca emulators)
set(GAZELAB_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz target searches in fuzz.search_<target>")
set(corpus ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
foreach(t ${GAZELAB_FUZZ_TARGETS})
  add_executable(replay_fuzz_${t} fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(replay_fuzz_${t} PRIVATE gazelab_batch gazelab_tools)
  target_compile_options(replay_fuzz_${t} PRIVATE ${GAZELAB_TEST_OPTIMIZE})
  add_test(NAME fuzz.replay_${t} COMMAND replay_fuzz_${t} ${corpus}/${t})
  # Leaks are looked for here (the asan preset turns LeakSanitizer off for the suites that render: Mesa's driver
  # leaves allocations behind from a module it has unloaded, which LeakSanitizer can neither attribute nor suppress).
  set_tests_properties(fuzz.replay_${t} PROPERTIES LABELS fuzz ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1")
  if(GAZELAB_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE gazelab_batch gazelab_tools)
    target_compile_options(fuzz_${t} PRIVATE ${GAZELAB_TEST_OPTIMIZE})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz.search_${t}
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh $<TARGET_FILE:fuzz_${t}> ${corpus}/${t}
                     ${PROJECT_BINARY_DIR}/fuzz ${GAZELAB_FUZZ_SECONDS})
    set_tests_properties(fuzz.search_${t} PROPERTIES LABELS fuzz_search)
  endif()
endforeach()
