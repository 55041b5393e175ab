# libFuzzer harnesses, one per parser of the user's input (fuzz/README.md): scene TOML with --set
# overrides and the report's JSON scene, raw and .den volumes, OpenEXR images for `compare`.
# Each has a seed corpus in fuzz/corpus/ and a bounded CTest run (label fuzz, about 30 s each).
set(PPCONV_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs in the CTest label fuzz")
foreach(t scene volume exr)
  add_executable(ppconv_fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(ppconv_fuzz_${t} PRIVATE ppconv_scene)
  target_link_options(ppconv_fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_test(NAME fuzz_${t}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz-run.sh $<TARGET_FILE:ppconv_fuzz_${t}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${PPCONV_FUZZ_SECONDS})
  set_tests_properties(fuzz_${t} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
