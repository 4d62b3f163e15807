#pragma once
// `--backend cpu|cuda|auto` and `--threads N`, shared by every command that runs the master's
// stages, and the backend they ask for.
#include <CLI/CLI.hpp>

#include "gpu/backend/backend.h"

namespace fc {

void add_backend_options(CLI::App& app, BackendOptions& o);

// The backend `o` asks for, saying on stderr which it is (auto: and why not CUDA). `--backend
// cuda` with no device is a CudaError naming the reason.
Backend open_backend(const BackendOptions& o);

}  // namespace fc
