# Wave dumps (FST/VCD) and GTKWave save files: modules/wave_writer.{h,cpp}.
# include()d from the top CMakeLists.txt (after find_package(GTest) and enable_testing());
# defines
#   ppconv_waves       STATIC library: wave_writer.cpp + GTKWave's fstapi (fstapi.c, fastlz.c,
#                      lz4.c, shipped by Verilator), PUBLIC include dir modules/, links zlib
#   ppconv_wave_tests  GoogleTest executable (testbench/tests/test_wave_writer.cpp), registered
#                      with gtest_discover_tests
# The fstapi sources are looked up in PPCONV_FSTAPI_DIR (default: Verilator's
# include/gtkwave, /usr/share/verilator/include/gtkwave on Debian).

if(NOT CMAKE_C_COMPILER_LOADED)
  enable_language(C)  # fstapi is C
endif()

find_package(ZLIB REQUIRED)

find_path(PPCONV_FSTAPI_DIR fstapi.h
  HINTS $ENV{VERILATOR_ROOT}/include/gtkwave
  PATHS /usr/share/verilator/include/gtkwave /usr/local/share/verilator/include/gtkwave
  DOC "Folder holding GTKWave's fstapi.c/fstapi.h (Verilator's include/gtkwave)")
if(NOT PPCONV_FSTAPI_DIR)
  message(FATAL_ERROR "fstapi.h not found: install verilator or set PPCONV_FSTAPI_DIR")
endif()

set(PPCONV_FSTAPI_SOURCES
  ${PPCONV_FSTAPI_DIR}/fstapi.c
  ${PPCONV_FSTAPI_DIR}/fastlz.c
  ${PPCONV_FSTAPI_DIR}/lz4.c)
# Third-party C: none of the project's warnings.
set_source_files_properties(${PPCONV_FSTAPI_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")

add_library(ppconv_waves STATIC
  ${CMAKE_CURRENT_LIST_DIR}/wave_writer.cpp
  ${PPCONV_FSTAPI_SOURCES})
target_include_directories(ppconv_waves
  PUBLIC ${CMAKE_CURRENT_LIST_DIR}
  PRIVATE ${PPCONV_FSTAPI_DIR})
# fstapi.c includes FST_CONFIG_INCLUDE (default <config.h>): use the one next to it.
target_compile_definitions(ppconv_waves PRIVATE FST_CONFIG_INCLUDE="fst_config.h")
if(DEFINED PPCONV_WARNINGS)
  set(_ppconv_waves_warnings ${PPCONV_WARNINGS})
else()
  set(_ppconv_waves_warnings -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
endif()
target_compile_options(ppconv_waves PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:${_ppconv_waves_warnings}>)
target_compile_features(ppconv_waves PUBLIC cxx_std_17)
target_link_libraries(ppconv_waves PUBLIC ZLIB::ZLIB)
set_target_properties(ppconv_waves PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---------------------------------------------------------------------------------- tests
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
get_filename_component(_ppconv_waves_root ${CMAKE_CURRENT_LIST_DIR} DIRECTORY)
add_executable(ppconv_wave_tests ${_ppconv_waves_root}/testbench/tests/test_wave_writer.cpp)
target_include_directories(ppconv_wave_tests PRIVATE ${PPCONV_FSTAPI_DIR})  # reads FST back
target_compile_options(ppconv_wave_tests PRIVATE ${_ppconv_waves_warnings})
target_link_libraries(ppconv_wave_tests PRIVATE ppconv_waves GTest::gtest_main)
find_program(PPCONV_FST2VCD fst2vcd)  # optional cross-check with GTKWave's converters
find_program(PPCONV_VCD2FST vcd2fst)
target_compile_definitions(ppconv_wave_tests PRIVATE
  PPCONV_FST2VCD="${PPCONV_FST2VCD}" PPCONV_VCD2FST="${PPCONV_VCD2FST}")
gtest_discover_tests(ppconv_wave_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
