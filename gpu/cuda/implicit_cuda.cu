#include "gpu/cuda/implicit_cuda.h"

#include "gpu/cuda/cuda_check.h"

namespace fc {

namespace {

__global__ void advect_samples_kernel(FieldView f, ImplicitConfig c, const TerminationSurface* surfaces, int n, SampleGrid grid, ImplicitArrays out,
                                      std::int64_t count) {
  const std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < count) store_sample(out, i, advect_sample(f, c, surfaces, n, grid.position(i)));
}

}  // namespace

void advect_samples_cuda(CudaContext& cuda, const VectorField& field, const ImplicitConfig& config, const TerminationSurface* surfaces, int surface_count,
                         const SampleGrid& grid, const ImplicitArrays& out) {
  const std::int64_t count = std::int64_t(grid.dims.x) * grid.dims.y * grid.dims.z;
  if (count == 0) return;
  const float* samples = &upload(cuda, "field", field.samples.data(), field.samples.size())->x;
  const FieldView f = field_view(samples, field.dims, field.origin, field.spacing);
  const TerminationSurface* device_surfaces = upload(cuda, "implicit surfaces", surfaces, std::size_t(surface_count));
  const std::size_t n = std::size_t(count);
  ImplicitArrays device;
  device.surface = device_array<std::uint8_t>(cuda, "implicit surface", n);
  device.flag = device_array<std::uint8_t>(cuda, "implicit flag", n);
  device.u = device_array<std::uint16_t>(cuda, "implicit u", n);
  device.v = device_array<std::uint16_t>(cuda, "implicit v", n);
  device.time = device_array<float>(cuda, "implicit time", n);
  device.max_speed = out.max_speed ? device_array<float>(cuda, "implicit max speed", n) : nullptr;
  ImplicitConfig c = config;  // the mean's scalar, on the field's grid, goes to the device too
  if (config.mean_of) c.mean_of = upload(cuda, "implicit mean scalar", config.mean_of, field.samples.size());
  device.mean = out.mean ? device_array<float>(cuda, "implicit mean", n) : nullptr;
  advect_samples_kernel<<<blocks_for(count), kThreadsPerBlock>>>(f, c, device_surfaces, surface_count, grid, device, count);
  cuda_check_kernel("the implicit flow's advection kernel");
  download(out.surface, device.surface, n, "implicit flow: copying f back");
  download(out.flag, device.flag, n, "implicit flow: copying the flags back");
  download(out.u, device.u, n, "implicit flow: copying u back");
  download(out.v, device.v, n, "implicit flow: copying v back");
  download(out.time, device.time, n, "implicit flow: copying t back");
  if (out.max_speed) download(out.max_speed, device.max_speed, n, "implicit flow: copying the maximum speeds back");
  if (out.mean) download(out.mean, device.mean, n, "implicit flow: copying the means back");
}

}  // namespace fc
