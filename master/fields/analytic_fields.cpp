#include "master/fields/analytic_fields.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fc {

VectorField sample_field(glm::ivec3 dims, const Box& box, const std::function<glm::vec3(glm::vec3)>& v) {
  if (dims.x < 2 || dims.y < 2 || dims.z < 2) throw std::invalid_argument("analytic field: dims must be at least 2 per axis");
  if (sample_count(dims) > (std::size_t(1) << 31)) throw std::invalid_argument("analytic field: dims are absurdly large");
  VectorField f;
  f.dims = dims;
  f.origin = box.lower;
  f.spacing = box.size() / glm::vec3(dims - 1);
  f.samples.resize(sample_count(dims));
  std::size_t i = 0;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) f.samples[i++] = v(f.origin + glm::vec3(x, y, z) * f.spacing);
  return f;
}

glm::vec3 tornado_velocity(glm::vec3 p, float time) {
  // Crawfis' generator, in double precision as published; the funnel's centre (xc, yc) and
  // radius r vary with height z, r2 damps the speed away from the funnel wall.
  const double x = p.x, y = p.y, z = p.z, t = time;
  const double xc = 0.5 + 0.1 * std::sin(0.04 * t + 10.0 * z);
  const double yc = 0.5 + 0.1 * std::cos(0.03 * t + 3.0 * z);
  const double r = 0.1 + 0.4 * z * z + 0.1 * z * std::sin(8.0 * z);
  const double r2 = 0.2 + 0.1 * z;
  double temp = std::sqrt((y - yc) * (y - yc) + (x - xc) * (x - xc));
  double scale = std::fabs(r - temp);
  scale = scale > r2 ? 0.8 - scale : 1.0;  // the original's discontinuity, kept for fidelity
  double z0 = 0.1 * (0.1 - temp * z);
  if (z0 < 0.0) z0 = 0.0;
  temp = std::sqrt(temp * temp + z0 * z0);
  scale = (r + r2 - temp) * scale / (temp + 1e-11);
  scale = scale / (1.0 + z);
  return glm::vec3(float(scale * (y - yc) + 0.1 * (x - xc)), float(scale * -(x - xc) + 0.1 * (y - yc)), float(scale * z0));
}

VectorField tornado_field(glm::ivec3 dims, float time) {
  return sample_field(dims, Box{glm::vec3(0.f), glm::vec3(1.f)}, [time](glm::vec3 p) { return tornado_velocity(p, time); });
}

glm::vec3 abc_velocity(glm::vec3 p) {
  const float a = std::sqrt(3.f), b = std::sqrt(2.f), c = 1.f;
  return glm::vec3(a * std::sin(p.z) + c * std::cos(p.y), b * std::sin(p.x) + a * std::cos(p.z),
                   c * std::sin(p.y) + b * std::cos(p.x));
}

VectorField abc_field(glm::ivec3 dims) {
  const float tau = 2.f * std::numbers::pi_v<float>;
  return sample_field(dims, Box{glm::vec3(0.f), glm::vec3(tau)}, abc_velocity);
}

namespace {
const Box kUnitBox{glm::vec3(-1.f), glm::vec3(1.f)};
}

VectorField uniform_field(glm::ivec3 dims, glm::vec3 velocity) {
  return sample_field(dims, kUnitBox, [velocity](glm::vec3) { return velocity; });
}

VectorField rotation_field(glm::ivec3 dims, float omega) {
  return sample_field(dims, kUnitBox, [omega](glm::vec3 p) { return omega * glm::vec3(-p.y, p.x, 0.f); });
}

VectorField helix_field(glm::ivec3 dims, float omega, float axial) {
  return sample_field(dims, kUnitBox, [omega, axial](glm::vec3 p) { return glm::vec3(-omega * p.y, omega * p.x, axial); });
}

const std::vector<std::string>& analytic_field_names() {
  static const std::vector<std::string> names{"tornado", "abc", "uniform", "rotation", "helix"};
  return names;
}

VectorField make_named_field(std::string_view name, glm::ivec3 dims, float time) {
  if (name == "tornado") return tornado_field(dims, time);
  if (name == "abc") return abc_field(dims);
  if (name == "uniform") return uniform_field(dims);
  if (name == "rotation") return rotation_field(dims);
  if (name == "helix") return helix_field(dims);
  std::string known;
  for (const auto& n : analytic_field_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown field '" + std::string(name) + "' (built-in fields: " + known + ")");
}

}  // namespace fc
