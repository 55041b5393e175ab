# ppconv_golden: the golden reference model (golden-float, golden-fixed, the ray caster) and what
# it stands on: volumes, transfer functions, kernels, the view's factorisation, the 2D warp.
add_library(ppconv_golden STATIC
  volume.cpp format.cpp transfer.cpp kernel.cpp view.cpp image.cpp
  shearwarp_float.cpp shearwarp_fixed.cpp fixed_error.cpp warp.cpp raycast.cpp skip.cpp)
target_include_directories(ppconv_golden PUBLIC ${PROJECT_SOURCE_DIR}/testbench ${PROJECT_SOURCE_DIR})
# (no fused multiply-adds: golden-float's sums keep their operations and their order whatever the
# compiler's default, so that its pinned images, vectors/golden-float, hold with GCC and Clang)
target_compile_options(ppconv_golden PRIVATE ${PPCONV_WARNINGS} -ffp-contract=off)
target_link_libraries(ppconv_golden PUBLIC Threads::Threads)
