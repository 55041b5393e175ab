# ppconv — the tlm level (SPEC section 4): the architecture's blocks as loosely-timed TLM-2.0.
# Included from the top CMakeLists.txt after the ppconv_arch target.
target_sources(ppconv_arch PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/tlm_bank.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tlm_initiator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tlm_top.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../testbench/sim/tlm_level.cpp
)

enable_testing()
include(GoogleTest)
add_executable(ppconv_tlm_tests ${CMAKE_CURRENT_LIST_DIR}/../testbench/tests/test_tlm.cpp)
target_compile_options(ppconv_tlm_tests PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_tlm_tests PRIVATE ppconv_arch GTest::gtest_main)
gtest_discover_tests(ppconv_tlm_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
# The convolution block's arithmetic runs on the SystemC thread and one worker (std::thread).
target_link_libraries(ppconv_arch PRIVATE Threads::Threads)
