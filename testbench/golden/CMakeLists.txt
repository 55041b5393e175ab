# ppconv_golden: the golden reference model (golden-float, golden-fixed, the ray caster) and what
# it stands on: volumes, transfer functions, kernels, the view's factorisation, the 2D warp.
add_library(ppconv_golden STATIC
  volume.cpp format.cpp transfer.cpp kernel.cpp view.cpp image.cpp
  shearwarp_float.cpp shearwarp_fixed.cpp fixed_error.cpp warp.cpp raycast.cpp skip.cpp)
target_include_directories(ppconv_golden PUBLIC ${PROJECT_SOURCE_DIR}/testbench ${PROJECT_SOURCE_DIR})
target_compile_options(ppconv_golden PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_golden PUBLIC Threads::Threads)
