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

// Without a device: an error that says why. With one: the CUDA backend, saying which device.
TEST(Backend, CudaAskedForByNameIsTheDeviceOrAnErrorThatSaysWhy) {
  const std::string why = why_no_cuda();
  if (!why.empty()) {
    try {
      Backend::create({BackendChoice::Cuda, 1});
      FAIL() << "no error";
    } catch (const CudaError& e) {
      EXPECT_EQ(std::string(e.what()), "--backend cuda: " + why);
    }
    return;
  }
  const Backend b = Backend::create({BackendChoice::Cuda, 1});
  EXPECT_EQ(b.kind(), BackendKind::Cuda);
  EXPECT_TRUE(b.cuda_required());
  EXPECT_FALSE(b.device().empty());
  EXPECT_EQ(b.note().rfind("cuda: " + b.device(), 0), 0u) << b.note();
}

// Without a device: the CPU, saying why. With one: CUDA, where a failing stage may fall back.
TEST(Backend, AutoRunsOnTheDeviceWhereThereIsOneElseOnTheCpuAndSaysWhy) {
  const std::string why = why_no_cuda();
  const Backend b = Backend::create({BackendChoice::Auto, 3});
  EXPECT_EQ(b.threads(), 3u);
  if (!why.empty()) {
    EXPECT_EQ(b.kind(), BackendKind::Cpu);
    EXPECT_EQ(b.cuda(), nullptr);
    EXPECT_EQ(b.note(), "cpu: 3 threads" + std::string(b.avx2() ? ", avx2" : "") + " (" + why + ")");
    return;
  }
  EXPECT_EQ(b.kind(), BackendKind::Cuda);
  EXPECT_NE(b.cuda(), nullptr);
  EXPECT_FALSE(b.cuda_required());
}

TEST(Backend, TheCpuAskedForByNameIsTheCpuWithItsThreads) {
  const Backend b = Backend::create({BackendChoice::Cpu, 2});
  EXPECT_EQ(b.kind(), BackendKind::Cpu);
  EXPECT_EQ(b.note(), "cpu: 2 threads" + std::string(b.avx2() ? ", avx2" : ""));
  // `--simd off` keeps the CPU stages' portable forms.
  EXPECT_FALSE(Backend::create({BackendChoice::Cpu, 2, /*simd=*/false}).avx2());
  EXPECT_EQ(Backend::create({BackendChoice::Cpu, 2, /*simd=*/false}).note(), "cpu: 2 threads");
  // A stage's CPU form runs; its CUDA form is never tried.
  int ran = run_stage(b, "a stage", [](CudaContext&) { return 1; }, [] { return 2; });
  EXPECT_EQ(ran, 2);
}

}  // namespace
}  // namespace fc
