# ppconv_support: what several folders use and that is no part of the model or the reference:
# wave dumps (FST/VCD, with GTKWave's fstapi shipped by Verilator) and GTKWave save files, and
# files written through a temporary name. The fstapi sources are looked up in PPCONV_FSTAPI_DIR
# (default: Verilator's include/gtkwave, /usr/share/verilator/include/gtkwave on Debian).
find_path(PPCONV_FSTAPI_DIR fstapi.h
  HINTS $ENV{VERILATOR_ROOT}/include/gtkwave
  PATHS /usr/share/verilator/include/gtkwave /usr/local/share/verilator/include/gtkwave
  DOC "Folder holding GTKWave's fstapi.c/fstapi.h (Verilator's include/gtkwave)")
if(NOT PPCONV_FSTAPI_DIR)
  message(FATAL_ERROR "fstapi.h not found: install verilator or set PPCONV_FSTAPI_DIR")
endif()
set(PPCONV_FSTAPI_DIR ${PPCONV_FSTAPI_DIR} PARENT_SCOPE)

set(_fstapi ${PPCONV_FSTAPI_DIR}/fstapi.c ${PPCONV_FSTAPI_DIR}/fastlz.c ${PPCONV_FSTAPI_DIR}/lz4.c)
# Third-party C: none of the project's warnings.
set_source_files_properties(${_fstapi} PROPERTIES COMPILE_OPTIONS "-w")

add_library(ppconv_support STATIC wave_writer.cpp atomic_file.cpp interrupt.cpp progress.cpp ${_fstapi})
target_include_directories(ppconv_support PUBLIC ${PROJECT_SOURCE_DIR}/testbench PRIVATE ${PPCONV_FSTAPI_DIR})
# fstapi.c includes FST_CONFIG_INCLUDE (default <config.h>): use the one next to it.
target_compile_definitions(ppconv_support PRIVATE FST_CONFIG_INCLUDE="fst_config.h")
target_compile_options(ppconv_support PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${PPCONV_WARNINGS}>)
target_link_libraries(ppconv_support PUBLIC ZLIB::ZLIB)
