#pragma once
// FC_HOST_DEVICE marks per-element functions that compile for the host and, under nvcc,
// for the device too (DESIGN.md: one copy of the maths, two backends).
#if defined(__CUDACC__)
#define FC_HOST_DEVICE __host__ __device__
#else
#define FC_HOST_DEVICE
#endif
