#include "master/cli/backend_options.h"

#include <cstdio>
#include <string_view>
#include <utility>
#include <string>

namespace fc {

void add_backend_options(CLI::App& app, BackendOptions& o) {
  app.add_option_function<std::string>(
         "--backend",
         [&o](const std::string& name) {
           static constexpr std::pair<std::string_view, BackendChoice> kNames[]{{"cpu", BackendChoice::Cpu}, {"cuda", BackendChoice::Cuda}, {"auto", BackendChoice::Auto}};
           for (const auto& [text, choice] : kNames)
             if (text == name) o.choice = choice;
         },
         "where the stages run: cpu, cuda (an error without a CUDA device) or auto (CUDA where a device is present)")
      ->check(CLI::IsMember({"cpu", "cuda", "auto"}))
      ->option_text("cpu|cuda|auto [auto]");
  app.add_option("--threads", o.threads, "CPU worker threads (0: all cores)")->capture_default_str();
  app.add_option_function<std::string>(
         "--simd", [&o](const std::string& v) { o.simd = v == "auto"; },
         "auto: the CPU stages' AVX2 forms where the CPU has AVX2 (the same results); off: their portable forms")
      ->check(CLI::IsMember({"auto", "off"}))
      ->option_text("auto|off [auto]");
}

Backend open_backend(const BackendOptions& o) {
  Backend b = Backend::create(o);
  std::fprintf(stderr, "flowcave: backend %s\n", b.note().c_str());
  return b;
}

}  // namespace fc
