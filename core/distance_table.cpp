#include "core/distance_table.h"

#include <cmath>
#include <numbers>

namespace fc {

namespace {
constexpr float kPi = std::numbers::pi_v<float>;
}

float DistanceTable::angle(int i) const { return -kPi + (float(i) + 0.5f) * 2.f * kPi / float(size); }

float lookup(const DistanceTable& t, float psi_in, float psi_out, float x) {
  // Continuous entry coordinates; entry centres at integers.
  auto coord = [&](float psi) { return (psi + kPi) / (2.f * kPi) * float(t.size) - 0.5f; };
  const float ci = coord(psi_in), cj = coord(psi_out);
  const int i0 = int(std::floor(ci)), j0 = int(std::floor(cj));
  const float fi = ci - float(i0), fj = cj - float(j0);
  auto wrap = [&](int i) { return ((i % t.size) + t.size) % t.size; };
  auto bilinear = [&](int layer) {
    const float a = t.at(layer, wrap(i0), wrap(j0)), b = t.at(layer, wrap(i0 + 1), wrap(j0));
    const float c = t.at(layer, wrap(i0), wrap(j0 + 1)), d = t.at(layer, wrap(i0 + 1), wrap(j0 + 1));
    return (a + fi * (b - a)) + fj * ((c + fi * (d - c)) - (a + fi * (b - a)));
  };
  if (t.layers == 1 || !(x > t.layer_values.front())) return bilinear(0);
  if (x >= t.layer_values.back()) return bilinear(t.layers - 1);
  int l = 0;
  while (l + 2 < t.layers && x >= t.layer_values[std::size_t(l) + 1]) ++l;
  const float u = (x - t.layer_values[std::size_t(l)]) / (t.layer_values[std::size_t(l) + 1] - t.layer_values[std::size_t(l)]);
  return bilinear(l) + u * (bilinear(l + 1) - bilinear(l));
}

}  // namespace fc
