# ppconv_model: the model under test, the architecture in SystemC at cycle level (signals,
# clocked processes) and at transaction level (TLM-2.0, loosely timed).
add_library(ppconv_model STATIC
  arch.cpp shear_dda.cpp convolution_group.cpp convolution_pipeline.cpp address_generator.cpp
  memory_bank.cpp deskew.cpp compute_core.cpp compositor.cpp top.cpp
  tlm_bank.cpp tlm_initiator.cpp tlm_top.cpp)
target_include_directories(ppconv_model PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ppconv_model PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_model PUBLIC PkgConfig::SYSTEMC nlohmann_json::nlohmann_json ppconv_golden
                      PRIVATE Threads::Threads)
