# libFuzzer harnesses, one per parser of the user's input (fuzz/README.md): scene TOML with --set
# overrides and the report's JSON scene, raw and .den volumes, OpenEXR images for `compare`, vector
# folders for `vectors --check`.
# Each has a seed corpus in fuzz/corpus/ and a bounded CTest run (label fuzz, about 30 s each).
set(PPCONV_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs in the CTest label fuzz")
# the EXR seed is written by the project's own EXR writer at build time (no image kept in git)
add_executable(ppconv_fuzz_exr_seed exr_seed.cpp)
target_link_libraries(ppconv_fuzz_exr_seed PRIVATE ppconv_scene)
set(_exr_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/exr)
add_custom_command(OUTPUT ${_exr_corpus}/8x6.exr
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${_exr_corpus}
                   COMMAND ppconv_fuzz_exr_seed ${_exr_corpus}
                   DEPENDS ppconv_fuzz_exr_seed)
add_custom_target(ppconv_fuzz_exr_corpus DEPENDS ${_exr_corpus}/8x6.exr)
# the vector-folder reader (testbench/levels/vector_folder.cpp, no SystemC) compiled into its
# harness and its seed writer alone; the seeds, small folders in ppconv vectors' form, are written
# at build time into build-fuzz/fuzz/corpus/vectors/ (fuzz/vectors_seed.cpp), not kept in git
set(_vector_reader ${PROJECT_SOURCE_DIR}/testbench/levels/vector_folder.cpp)
add_executable(ppconv_fuzz_vectors_seed vectors_seed.cpp ${_vector_reader})
target_include_directories(ppconv_fuzz_vectors_seed PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/testbench)
set(_vectors_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/vectors)
add_custom_command(OUTPUT ${_vectors_corpus}/folder0.bin
                   COMMAND ppconv_fuzz_vectors_seed ${_vectors_corpus}
                   DEPENDS ppconv_fuzz_vectors_seed)
add_custom_target(ppconv_fuzz_vectors_corpus DEPENDS ${_vectors_corpus}/folder0.bin)
foreach(t scene volume exr vectors)
  if(t STREQUAL "vectors")
    add_executable(ppconv_fuzz_${t} fuzz_${t}.cpp ${_vector_reader})
    target_include_directories(ppconv_fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/testbench)
  else()
    add_executable(ppconv_fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(ppconv_fuzz_${t} PRIVATE ppconv_scene)
    target_include_directories(ppconv_fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})  # (fuzz/nul_split.h)
  endif()
  target_link_options(ppconv_fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  if(t STREQUAL "exr")
    set(_corpus ${_exr_corpus})
    add_dependencies(ppconv_fuzz_exr ppconv_fuzz_exr_corpus)
  elseif(t STREQUAL "vectors")
    set(_corpus ${_vectors_corpus})
    add_dependencies(ppconv_fuzz_vectors ppconv_fuzz_vectors_corpus)
  endif()
  add_test(NAME fuzz_${t}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz-run.sh $<TARGET_FILE:ppconv_fuzz_${t}>
                   ${_corpus} ${PPCONV_FUZZ_SECONDS})
  set_tests_properties(fuzz_${t} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
