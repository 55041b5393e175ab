# ppconv_levels: the level runners (golden, tlm, cycle) behind one call, the host that programs the
# core, the checker's monitor, the wave probe, and the paper's tables from simulation.
add_library(ppconv_levels STATIC
  config.cpp levels.cpp host.cpp cycle_level.cpp tlm_level.cpp wave_probe.cpp child.cpp
  table_support.cpp tables.cpp table3.cpp table4.cpp table_format.cpp rtl_select.cpp vectors.cpp vector_folder.cpp)
target_include_directories(ppconv_levels PUBLIC ${PROJECT_SOURCE_DIR}/testbench)
target_compile_options(ppconv_levels PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_levels PUBLIC ppconv_model ppconv_rtl ppconv_driver ppconv_cosim ppconv_golden ppconv_support
                      nlohmann_json::nlohmann_json)
