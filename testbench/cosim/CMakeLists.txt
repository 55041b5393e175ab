# ppconv_cosim: the cross-checker behind one interface every level reuses, golden-fixed behind it.
add_library(ppconv_cosim STATIC golden_fixed_cosim.cpp)
target_include_directories(ppconv_cosim PUBLIC ${PROJECT_SOURCE_DIR}/testbench ${PROJECT_SOURCE_DIR})
target_compile_options(ppconv_cosim PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_cosim PUBLIC ppconv_golden)
