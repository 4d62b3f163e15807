#include <string>

#include <gtest/gtest.h>

#include "gpu/backend/backend.h"
#if FLOWCAVE_HAS_CUDA
#include "gpu/cuda/cuda_context.h"
#endif

namespace fc {
namespace {

// Why this machine has no CUDA backend, in the words Backend::create uses; empty where it has one.
std::string why_no_cuda() {
#if FLOWCAVE_HAS_CUDA
  std::string why;
  return find_cuda_device(why) ? std::string() : "no CUDA device: " + why;
#else
  return "this flowcave was built without CUDA (CMake found no nvcc, or FLOWCAVE_CUDA was off)";
#endif
}

TEST(Backend, CudaAskedForByNameWithoutADeviceIsAnErrorThatSaysWhy) {
  const std::string why = why_no_cuda();
  if (why.empty()) GTEST_SKIP() << "a CUDA device is present (tests/cuda test it)";
  try {
    Backend::create({BackendChoice::Cuda, 1});
    FAIL() << "no error";
  } catch (const CudaError& e) {
    EXPECT_EQ(std::string(e.what()), "--backend cuda: " + why);
  }
}

TEST(Backend, AutoRunsOnTheCpuWithoutADeviceAndSaysWhy) {
  const std::string why = why_no_cuda();
  if (why.empty()) GTEST_SKIP() << "a CUDA device is present (tests/cuda test it)";
  const Backend b = Backend::create({BackendChoice::Auto, 3});
  EXPECT_EQ(b.kind(), BackendKind::Cpu);
  EXPECT_EQ(b.cuda(), nullptr);
  EXPECT_EQ(b.threads(), 3u);
  EXPECT_EQ(b.note(), "cpu: 3 threads (" + why + ")");
}

TEST(Backend, TheCpuAskedForByNameIsTheCpuWithItsThreads) {
  const Backend b = Backend::create({BackendChoice::Cpu, 2});
  EXPECT_EQ(b.kind(), BackendKind::Cpu);
  EXPECT_EQ(b.note(), "cpu: 2 threads");
  // A stage's CPU form runs; its CUDA form is never tried.
  int ran = run_stage(b, "a stage", [](CudaContext&) { return 1; }, [] { return 2; });
  EXPECT_EQ(ran, 2);
}

}  // namespace
}  // namespace fc
