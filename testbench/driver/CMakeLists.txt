# ppconv_driver: the host's driver of ppconv_core: the frame registers from the view's
# factorisation, and the skewed memory's layout.
add_library(ppconv_driver STATIC driver.cpp)
target_include_directories(ppconv_driver PUBLIC ${PROJECT_SOURCE_DIR}/testbench ${PROJECT_SOURCE_DIR})
target_compile_options(ppconv_driver PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_driver PUBLIC ppconv_golden)
