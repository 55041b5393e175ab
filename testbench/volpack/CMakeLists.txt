# ppconv_volpack: VolPack (Debian's libvolpack1-dev) as an outside reference, for comparisons and
# the benchmark only.
add_library(ppconv_volpack STATIC volpack_ref.cpp)
target_include_directories(ppconv_volpack PUBLIC ${PROJECT_SOURCE_DIR}/testbench ${VOLPACK_INCLUDE_DIR})
target_compile_options(ppconv_volpack PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_volpack PUBLIC ppconv_golden ${VOLPACK_LIBRARY} m)
