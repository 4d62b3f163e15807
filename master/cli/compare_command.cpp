// flowcave compare: two images (PNG or EXR) pixel by pixel; prints one JSON line and exits 1
// when they differ by more than the tolerance (default 1/255) in any channel, or in size.
#include <algorithm>
#include <cstdio>
#include <memory>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "master/cli/commands.h"
#include "master/io/image_file.h"

namespace fc {

CommandRun add_compare_command(CLI::App& app) {
  auto a = std::make_shared<std::string>(), b = std::make_shared<std::string>();
  auto tolerance = std::make_shared<float>(1.f / 255.f);
  CLI::App* sub = app.add_subcommand("compare", "Compare two images (PNG or EXR) pixel by pixel");
  sub->add_option("first", *a, "image")->required();
  sub->add_option("second", *b, "image")->required();
  sub->add_option("--tolerance", *tolerance, "largest difference allowed per channel")->capture_default_str();
  return [=]() -> int {
    if (!sub->parsed()) return -1;
    const Image x = read_image(*a), y = read_image(*b);
    nlohmann::json out{{"compare", {*a, *b}}, {"width", x.width}, {"height", x.height}};
    if (x.width != y.width || x.height != y.height) {
      out["same_size"] = false;
      out["passes"] = false;
      std::printf("%s\n", out.dump().c_str());
      return 1;
    }
    float worst = 0.f;
    std::size_t mismatched = 0;
    for (std::size_t i = 0; i < x.pixels.size(); ++i) {
      const glm::vec4 d = glm::abs(x.pixels[i] - y.pixels[i]);
      const float m = std::max(std::max(d.r, d.g), std::max(d.b, d.a));
      worst = std::max(worst, m);
      mismatched += m > *tolerance;
    }
    out["max_abs_diff"] = worst;
    out["mismatched_pixels"] = mismatched;
    out["passes"] = worst <= *tolerance;
    std::printf("%s\n", out.dump().c_str());
    return worst <= *tolerance ? 0 : 1;
  };
}

}  // namespace fc
