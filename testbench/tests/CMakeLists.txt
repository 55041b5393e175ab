# The tests: GoogleTest suites (one CTest test per case, gtest_discover_tests) with a CTest label
# per level, so that `ctest -L cycle` runs one level's tests alone:
#   golden  the reference model (kernels, factorisation, volumes, shear-warp, fixed point, VolPack)
#   scene   scene files and the elaboration
#   waves   wave dumps and GTKWave save files
#   tlm     the tlm level
#   blocks  the core's blocks on their own (address datapath, shear DDA, weight ROM, driver)
#   cycle   the cycle level (tables, bit-exactness, timing, faults)
#   cli     the command line, end to end (scripts/test-cli.sh)
#   rtl     the Verilog core: verilated (lock-step, cross-check, faults, vectors), linted, under Icarus
#   rtl-slow  the Verilog core's further configurations (cmake -DPPCONV_RTL_SLOW=ON); not in the
#           default build; scripts/test.sh -L rtl-slow
#   regress ppconv regress: the small matrix (regress/small.toml), its failures, shards and bad input
#   slurm   ppconv regress --slurm on a one-node Slurm cluster it starts (skipped unless root with
#           slurm-wlm and munge installed)
#   extremes the numerical extremes (test_extremes.cpp): golden-fixed within the bounds of
#           golden/fixed_error.h, and bit-exact at the tlm and cycle levels
#   parts   perspective views whose rays span several principal axes (test_parts.cpp): against the
#           ray caster, at the seams, bit-exact across golden-fixed, tlm and cycle
#   window  --window-slices (test_window.cpp): a window's outputs, waves and cycle numbers against a
#           full run's, bit-exact with golden-fixed
#   slow    the long runs (every built-in scene at full size, 256^3 with 8 and 16 pipelines); not in
#           the default suite: scripts/test.sh excludes them unless it is given CTest arguments
function(ppconv_test name label timeout)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${PPCONV_WARNINGS})
  target_link_libraries(${name} PRIVATE ppconv_frontend GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout} LABELS ${label})
endfunction()

ppconv_test(ppconv_golden_tests golden 600
  test_kernel.cpp test_view.cpp test_volume.cpp test_shearwarp.cpp test_fixed.cpp test_volpack.cpp test_pinned.cpp
  test_skip.cpp)
target_link_libraries(ppconv_golden_tests PRIVATE ppconv_volpack)
ppconv_test(ppconv_vector_tests golden 600 test_vectors.cpp)
ppconv_test(ppconv_scene_tests scene 600
  test_scene_keys.cpp test_scene_errors.cpp test_scene_volumes.cpp test_config.cpp test_builtins.cpp)
# (the wave writer's tests link the support library alone: the verilated cores' libraries carry
# their own copy of GTKWave's fstapi)
add_executable(ppconv_wave_tests test_wave_writer.cpp)
target_compile_options(ppconv_wave_tests PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_wave_tests PRIVATE ppconv_support GTest::gtest_main)
gtest_discover_tests(ppconv_wave_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS waves)
target_include_directories(ppconv_wave_tests PRIVATE ${PPCONV_FSTAPI_DIR})  # reads FST back
find_program(PPCONV_FST2VCD fst2vcd)  # optional cross-check with GTKWave's converters
find_program(PPCONV_VCD2FST vcd2fst)
target_compile_definitions(ppconv_wave_tests PRIVATE
  PPCONV_FST2VCD="${PPCONV_FST2VCD}" PPCONV_VCD2FST="${PPCONV_VCD2FST}")
ppconv_test(ppconv_tlm_tests tlm 900 test_tlm.cpp)
ppconv_test(ppconv_cycle_tests cycle 900 test_cycle.cpp test_tables.cpp test_faults.cpp)
ppconv_test(ppconv_block_tests blocks 600 test_core_blocks.cpp)
ppconv_test(ppconv_parts_tests parts 900 test_parts.cpp)
ppconv_test(ppconv_window_tests window 600 test_window.cpp)
ppconv_test(ppconv_slow_tests slow 1800 test_slow.cpp)
ppconv_test(ppconv_extremes_tests extremes 900 test_extremes.cpp)
ppconv_test(ppconv_extremes_slow_tests slow 1800 test_extremes_slow.cpp)
ppconv_test(ppconv_rtl_tests rtl 900 test_rtl.cpp)
if(PPCONV_RTL_SLOW)
  ppconv_test(ppconv_rtl_slow_tests rtl-slow 1800 test_rtl_slow.cpp)
endif()

# The Verilog core under a second simulator: a vector folder from the rtl level, run under Icarus
# Verilog (testbench/icarus/tb_core.v), bit for bit.
add_test(NAME rtl_icarus_vectors COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-icarus.sh $<TARGET_FILE:ppconv>)
set_tests_properties(rtl_icarus_vectors PROPERTIES TIMEOUT 600 LABELS rtl)

# Command-line behaviour (bad input, outputs) is tested on the real binary.
add_test(NAME cli_bad_input COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-cli.sh $<TARGET_FILE:ppconv>)
set_tests_properties(cli_bad_input PROPERTIES TIMEOUT 600 LABELS cli)

ppconv_test(ppconv_regress_tests regress 600 test_regress.cpp)
target_link_libraries(ppconv_regress_tests PRIVATE ppconv_regress)

# ppconv regress (testbench/regress): the project's small co-simulation matrix, in the default suite
# (its JUnit file is left in build/regress/small/junit.xml); the command's failures, shards and
# bad input; and the same matrix as a Slurm job array on a cluster the test starts and stops.
add_test(NAME regress_small COMMAND $<TARGET_FILE:ppconv> regress ${PROJECT_SOURCE_DIR}/regress/small.toml
         --out ${PROJECT_BINARY_DIR}/regress/small --fresh --jobs 2 --quiet)
set_tests_properties(regress_small PROPERTIES TIMEOUT 600 LABELS regress)
add_test(NAME regress_cli COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-regress.sh $<TARGET_FILE:ppconv>)
set_tests_properties(regress_cli PROPERTIES TIMEOUT 600 LABELS regress)
add_test(NAME regress_slurm COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-slurm.sh $<TARGET_FILE:ppconv>)
set_tests_properties(regress_slurm PROPERTIES TIMEOUT 600 LABELS slurm SKIP_RETURN_CODE 77)

# ppconv bench (the speed-for-accuracy trade): its rows' columns and deterministic values, its bad input.
add_test(NAME cli_fixed_sweep COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-fixed-sweep.sh $<TARGET_FILE:ppconv>)
set_tests_properties(cli_fixed_sweep PROPERTIES TIMEOUT 600 LABELS cli)
add_test(NAME cli_bench COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-bench.sh $<TARGET_FILE:ppconv>)
set_tests_properties(cli_bench PROPERTIES TIMEOUT 600 LABELS cli)

# ppconv report (the paper's results as one Markdown report): its bad input and its quick variant
# (the default suite); the quick variant twice, the same deterministic values and images both
# times (slow: two runs).
add_test(NAME cli_report COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-report.sh $<TARGET_FILE:ppconv>)
set_tests_properties(cli_report PROPERTIES TIMEOUT 600 LABELS cli)
add_test(NAME cli_report_rerun COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-report.sh $<TARGET_FILE:ppconv> --rerun)
set_tests_properties(cli_report_rerun PROPERTIES TIMEOUT 900 LABELS "cli;slow")

# The front door (issue 12): reports that rerun their run, the run's metadata, hostile inputs.
ppconv_test(ppconv_frontdoor_tests scene 600 test_frontdoor.cpp)
add_test(NAME cli_frontdoor COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-frontdoor.sh $<TARGET_FILE:ppconv>)
set_tests_properties(cli_frontdoor PROPERTIES TIMEOUT 600 LABELS cli)
add_test(NAME cli_install COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(cli_install PROPERTIES TIMEOUT 300 LABELS cli)
