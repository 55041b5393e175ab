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
# Every executable lands in the build folder itself: build/ppconv, build/ppconv_bench, ...
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenEXR 3 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(GTest REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# Debian's libsystemc-dev ships pkg-config files, no CMake package.
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_library(VOLPACK_LIBRARY volpack)
find_path(VOLPACK_INCLUDE_DIR volpack.h)

set(PPCONV_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# The fuzz tree (fuzz/README.md): a clang build with libFuzzer, ASan and UBSan,
#   cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPPCONV_FUZZ=ON
# everything compiled with the sanitizers; fuzz/'s targets and their CTest label `fuzz`.
option(PPCONV_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
if(PPCONV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PPCONV_FUZZ needs clang (-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
include(GoogleTest)

# The folders, in the order of their arrows (each uses only those before it):
#   modules/              the model under test (SystemC, cycle and tlm levels): includes nothing else
#   modules/rtl           the Verilog core (rtl/) verilated, behind the same ports (the rtl level)
#   testbench/support     wave dumps, atomic files
#   testbench/golden      the golden reference model (reads the model's format description only)
#   testbench/driver      the host's driver: frame registers, the skewed memory's layout
#   testbench/cosim       the cross-checker (golden-fixed behind one interface)
#   testbench/levels      the level runners, the host, the monitors, the tables
#   testbench/volpack     VolPack as an outside reference
#   testbench/frontend    scenes, outputs, the command line, the benchmarks
#   testbench/regress     ppconv regress: regression matrices, run locally or on Slurm
#   testbench/tests       the tests
add_subdirectory(modules)
add_subdirectory(modules/rtl)
add_subdirectory(testbench/support)
add_subdirectory(testbench/golden)
add_subdirectory(testbench/driver)
add_subdirectory(testbench/cosim)
add_subdirectory(testbench/levels)
add_subdirectory(testbench/volpack)
add_subdirectory(testbench/frontend)
add_subdirectory(testbench/regress)
add_subdirectory(testbench/tests)
if(PPCONV_FUZZ)
  add_subdirectory(fuzz)
endif()
