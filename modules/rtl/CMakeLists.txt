# ppconv_rtl: the Verilog core (rtl/) verilated into SystemC models, one per built configuration,
# behind hw::RtlCore (rtl_core.h), and the registry the rtl level finds them in (rtl_configs.h).
#
# A configuration is NAME:PIPELINES:TAPS:MAX_SIDE:MAX_BASE:VOXEL_BITS:FORMATS:TABLE_MODE:COVERAGE.
# Its Verilog parameters come from the same derivation as the SystemC model's
# (hw::derive_core_params + hw::verilog_parameters, through ppconv_rtl_params, built and run here
# at configure time). The default build verilates four; PPCONV_RTL_SLOW adds the regression's
# others (CTest label rtl-slow); PPCONV_RTL_CONFIGS adds any list of the user's own.
# (a cache variable, so that an experiment can build fewer; the tests expect these four)
set(PPCONV_RTL_DEFAULT_CONFIGS
  "np4_m3_v256:4:3:256:512:8:default:0:0"   # builtin:demo and the 256^3 scenes with lagrange3, N_p = 4
  "np2_m2_v32:2:2:32:64:8:default:0:1"      # small: the regression, Icarus, yosys (with coverage)
  "np8_m4_v64:8:4:64:128:8:narrow:0:1"      # N_p = 8, M = 4, the narrow formats (with coverage)
  "table_np4_m3_v4:4:3:4:8:8:default:1:0"   # Tables 1 and 2: identifier weights, no compositing
  CACHE STRING "the rtl configurations the default build verilates")
set(PPCONV_RTL_SLOW_CONFIGS
  "np1_m1_v32:1:1:32:64:8:default:0:1"
  "np4_m2_v256:4:2:256:512:8:default:0:0"
  "np4_m3_v64n:4:3:64:128:8:narrow:0:1"
  "np8_m3_v256:8:3:256:512:8:default:0:0"
  "np2_m4_v32n:2:4:32:64:16:narrow:0:1")
option(PPCONV_RTL_SLOW "verilate the regression's further configurations (CTest label rtl-slow)" OFF)
set(PPCONV_RTL_CONFIGS "" CACHE STRING "further rtl configurations, NAME:PIPELINES:TAPS:MAX_SIDE:MAX_BASE:VOXEL_BITS:FORMATS:TABLE_MODE:COVERAGE;...")
set(PPCONV_VERILATOR_OPT "-O3;--x-assign;fast;--x-initial;fast" CACHE STRING "Verilator's optimisation options for the rtl level")

find_package(verilator 5 REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
# Debian's SystemC has no CMake package: verilator's CMake finds it from these.
set(ENV{SYSTEMC_INCLUDE} /usr/include)
set(ENV{SYSTEMC_LIBDIR} /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})

# the parameter tool, at configure time (one derivation for both models)
set(_tool ${CMAKE_CURRENT_BINARY_DIR}/ppconv_rtl_params)
execute_process(
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -O1 -I${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/rtl_params.cpp ${PROJECT_SOURCE_DIR}/modules/core_params.cpp -o ${_tool}
  RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(_rc)
  message(FATAL_ERROR "ppconv_rtl_params did not build: ${_err}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/rtl_params.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rtl_formats.h
  ${PROJECT_SOURCE_DIR}/modules/core_params.cpp ${PROJECT_SOURCE_DIR}/modules/core_params.h
  ${PROJECT_SOURCE_DIR}/modules/formats.h)

file(GLOB PPCONV_RTL_SOURCES ${PROJECT_SOURCE_DIR}/rtl/*.v)
list(SORT PPCONV_RTL_SOURCES)
set(PPCONV_RTL_SOURCES ${PPCONV_RTL_SOURCES} PARENT_SCOPE)

set(_configs ${PPCONV_RTL_DEFAULT_CONFIGS})
if(PPCONV_RTL_SLOW)
  list(APPEND _configs ${PPCONV_RTL_SLOW_CONFIGS})
endif()
list(APPEND _configs ${PPCONV_RTL_CONFIGS})

add_library(ppconv_rtl STATIC ${CMAKE_CURRENT_BINARY_DIR}/rtl_configs.cpp rtl_support.cpp)
target_include_directories(ppconv_rtl PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(ppconv_rtl PUBLIC ppconv_model PkgConfig::SYSTEMC)

set(_includes "")
set(_entries "")
set(_names "")
foreach(_c ${_configs})
  string(REPLACE ":" ";" _f "${_c}")
  list(LENGTH _f _n)
  if(NOT _n EQUAL 9)
    message(FATAL_ERROR "rtl configuration '${_c}': want NAME:PIPELINES:TAPS:MAX_SIDE:MAX_BASE:VOXEL_BITS:FORMATS:TABLE_MODE:COVERAGE")
  endif()
  list(GET _f 0 _name)
  list(GET _f 1 _np)
  list(GET _f 2 _m)
  list(GET _f 3 _side)
  list(GET _f 4 _base)
  list(GET _f 5 _vb)
  list(GET _f 6 _fmt)
  list(GET _f 7 _table)
  list(GET _f 8 _cov)
  execute_process(COMMAND ${_tool} ${_np} ${_m} ${_side} ${_base} ${_vb} ${_fmt} ${_table}
                  OUTPUT_VARIABLE _g OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_VARIABLE _err)
  if(_rc)
    message(FATAL_ERROR "rtl configuration ${_name}: ${_err}")
  endif()
  separate_arguments(_gl UNIX_COMMAND "${_g}")
  # coverage 1: lines and the functional cover points (convolution_group.v's cover_*); 2: toggles
  # besides (the element words' 64-bit fields make 62 MB of C++ for np2_m2_v32 and 400 MB for
  # np8_m4_v64: only in a build of its own, scripts/rtl-coverage.sh --toggle; rtl/README.md)
  set(_extra "")
  if(_cov)
    set(_extra --coverage-line --coverage-user)
  endif()
  if(_cov EQUAL 2)
    list(APPEND _extra --coverage-toggle)
  endif()
  # the table configuration's registers are read by name for Tables 1 and 2 (Verilator's scope API)
  if(_table)
    list(APPEND _extra --public-flat-rw)
  endif()
  message(STATUS "ppconv rtl configuration ${_name}: ${_g}")
  verilate(ppconv_rtl SYSTEMC TRACE_FST
    PREFIX Vppconv_core_${_name} TOP_MODULE ppconv_core
    SOURCES ${PPCONV_RTL_SOURCES}
    VERILATOR_ARGS -Wno-fatal -I${PROJECT_SOURCE_DIR}/rtl ${PROJECT_SOURCE_DIR}/rtl/ppconv.vlt
                   ${PROJECT_SOURCE_DIR}/rtl/ppconv_observe.vlt ${_gl} ${PPCONV_VERILATOR_OPT} ${_extra})
  # the lint of this configuration: -Wall with the waivers of rtl/ppconv.vlt prints nothing
  add_test(NAME rtl_lint_${_name}
    COMMAND ${VERILATOR_BIN} --lint-only -Wall -I${PROJECT_SOURCE_DIR}/rtl ${_gl} --top-module ppconv_core
            ${PROJECT_SOURCE_DIR}/rtl/ppconv.vlt ${PPCONV_RTL_SOURCES})
  set_tests_properties(rtl_lint_${_name} PROPERTIES LABELS rtl FAIL_REGULAR_EXPRESSION "%Warning|%Error" TIMEOUT 300)
  string(APPEND _includes "#include \"Vppconv_core_${_name}.h\"\n")
  if(_table)
    set(_tb true)
  else()
    set(_tb false)
  endif()
  if(_cov)
    set(_cb true)
  else()
    set(_cb false)
  endif()
  string(APPEND _entries "    {\"${_name}\", ${_np}, ${_m}, ${_side}, ${_base}, ${_vb}, \"${_fmt}\", ${_tb}, ${_cb}, \"${_g}\",\n     [](const char* n, const CoreParams& p) -> CorePorts* { return new RtlCore<Vppconv_core_${_name}>(n, p); }},\n")
  list(APPEND _names ${_name})
endforeach()
string(REPLACE ";" ", " _names "${_names}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/rtl_configs.cpp.in
"// generated by modules/rtl/CMakeLists.txt: the configurations this build verilated
#include \"modules/rtl/rtl_configs.h\"
#include \"modules/rtl/rtl_core.h\"
${_includes}
namespace ppconv::hw {

const std::vector<RtlConfig>& rtl_configs() {
  static const std::vector<RtlConfig> configs = {
${_entries}  };
  return configs;
}

}  // namespace ppconv::hw
")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/rtl_configs.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/rtl_configs.cpp COPYONLY)
message(STATUS "ppconv rtl configurations: ${_names}")
