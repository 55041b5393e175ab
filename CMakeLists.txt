cmake_minimum_required(VERSION 3.16)
project(ppconv VERSION 0.1 LANGUAGES C CXX)

# Debian's SystemC 2.3.4 is built as C++17: everything here matches it.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenEXR 3 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_library(VOLPACK_LIBRARY volpack)
find_path(VOLPACK_INCLUDE_DIR volpack.h)
find_package(GTest REQUIRED)

set(PPCONV_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# ---------------------------------------------------------------- golden model
add_library(ppconv_golden STATIC
  testbench/golden/volume.cpp
  testbench/golden/format.cpp
  testbench/scene/config.cpp
  testbench/golden/transfer.cpp
  testbench/golden/kernel.cpp
  testbench/golden/view.cpp
  testbench/golden/shearwarp_float.cpp
  testbench/golden/shearwarp_fixed.cpp
  testbench/golden/warp.cpp
  testbench/golden/raycast.cpp
  testbench/scene/scene.cpp
  testbench/scene/builtins.cpp
  testbench/io/image_io.cpp
  testbench/render.cpp
)
target_include_directories(ppconv_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testbench)
target_compile_options(ppconv_golden PRIVATE ${PPCONV_WARNINGS})
target_compile_definitions(ppconv_golden PUBLIC
  PPCONV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ppconv_golden PUBLIC
  OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json PkgConfig::TOMLPP Threads::Threads)

# ------------------------------------------------ waves (FST/VCD, GTKWave save files)
enable_testing()
include(GoogleTest)
include(${CMAKE_CURRENT_SOURCE_DIR}/modules/wave_writer.cmake)

# ------------------------------------------------ SystemC architecture model
# Debian's libsystemc-dev ships pkg-config files, no CMake package.
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
add_library(ppconv_arch STATIC
  modules/arch.cpp
  modules/shear_dda.cpp
  modules/convolution_group.cpp
  modules/convolution_pipeline.cpp
  modules/address_generator.cpp
  modules/memory_bank.cpp
  modules/deskew.cpp
  modules/compute_core.cpp
  modules/compositor.cpp
  modules/top.cpp
  testbench/sim/cycle_level.cpp
  testbench/sim/tables.cpp
  testbench/sim/wave_probe.cpp
)
target_include_directories(ppconv_arch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/testbench)
target_compile_options(ppconv_arch PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_arch PUBLIC ppconv_golden ppconv_waves PkgConfig::SYSTEMC)
include(${CMAKE_CURRENT_SOURCE_DIR}/modules/tlm.cmake)

# ------------------------------------------------- VolPack (comparison only)
add_library(ppconv_volpack STATIC testbench/volpack/volpack_ref.cpp)
target_include_directories(ppconv_volpack PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testbench ${VOLPACK_INCLUDE_DIR})
target_compile_options(ppconv_volpack PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_volpack PUBLIC ppconv_golden ${VOLPACK_LIBRARY} m)

# ------------------------------------------------------------------ the CLI
add_executable(ppconv testbench/cli/main.cpp)
target_compile_options(ppconv PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv PRIVATE ppconv_golden ppconv_arch ppconv_volpack CLI11::CLI11)

# --------------------------------------------------------------- benchmark
# A benchmark measures speed; it is not a test (README "Performance").
add_executable(ppconv_bench testbench/bench/bench_golden.cpp)
target_compile_options(ppconv_bench PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_bench PRIVATE ppconv_golden ppconv_volpack CLI11::CLI11)

add_executable(ppconv_bench_arch testbench/bench/bench_arch.cpp)
target_compile_options(ppconv_bench_arch PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_bench_arch PRIVATE ppconv_arch CLI11::CLI11)

# -------------------------------------------------------------------- tests
enable_testing()
include(GoogleTest)
add_executable(ppconv_tests
  testbench/tests/test_kernel.cpp
  testbench/tests/test_view.cpp
  testbench/tests/test_volume.cpp
  testbench/tests/test_shearwarp.cpp
  testbench/tests/test_fixed.cpp
  testbench/tests/test_scene.cpp
  testbench/tests/test_volpack.cpp
)
target_compile_options(ppconv_tests PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_tests PRIVATE ppconv_golden ppconv_volpack GTest::gtest_main)
gtest_discover_tests(ppconv_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_executable(ppconv_arch_tests testbench/tests/test_arch.cpp)
target_compile_options(ppconv_arch_tests PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_arch_tests PRIVATE ppconv_arch GTest::gtest_main)
gtest_discover_tests(ppconv_arch_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Command-line behaviour (bad input, outputs) is tested on the real binary.
add_test(NAME cli_bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test-cli.sh $<TARGET_FILE:ppconv>)
set_tests_properties(cli_bad_input PROPERTIES TIMEOUT 600)
