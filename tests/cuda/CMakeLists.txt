# The CUDA backend against the CPU's, on a device; without one each test is skipped and says why.
# (That its kernels compile for the GPU, the build itself shows: it configures CUDA wherever nvcc
# is found, and nvcc treats every warning as an error there.) Needs only core/, gpu/ and the
# analytic fields, so it builds in FLOWCAVE_STAGES_ONLY mode too.
include(GoogleTest)
add_executable(flowcave_cuda_tests test_cuda_backend.cpp)
target_link_libraries(flowcave_cuda_tests PRIVATE fc_gpu fc_fields GTest::gtest GTest::gtest_main)
gtest_discover_tests(flowcave_cuda_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cuda)
