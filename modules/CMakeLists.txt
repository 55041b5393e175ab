# ppconv_model: the model under test: ppconv_core and its blocks in SystemC at cycle level
# (signals, clocked processes) and at transaction level (TLM-2.0, loosely timed), the voxel banks
# and the base-plane memory outside the core. It includes nothing of the testbench.
add_library(ppconv_model STATIC
  core_params.cpp register_map.cpp register_file.cpp weight_generator.cpp shear_dda.cpp
  convolution_group.cpp convolution_pipeline.cpp address_generator.cpp deskew.cpp rendering_pipeline.cpp
  core.cpp memory_bank.cpp baseplane_memory.cpp system.cpp
  tlm_bank.cpp tlm_registers.cpp tlm_initiator.cpp tlm_convolution.cpp tlm_top.cpp)
target_include_directories(ppconv_model PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ppconv_model PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_model PUBLIC PkgConfig::SYSTEMC PRIVATE Threads::Threads)
