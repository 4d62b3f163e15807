#pragma once
// Analytic vector fields sampled on a regular grid.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/ext/vector_int3.hpp>
#include <glm/vec3.hpp>

#include "core/vector_field.h"

namespace fc {

// Samples v(p) at every grid point of `box` with `dims` samples per axis.
VectorField sample_field(glm::ivec3 dims, const Box& box, const std::function<glm::vec3(glm::vec3)>& v);

// Crawfis' procedural tornado (the dataset of the geometric-flow paper's Fig. 6-7) on the unit
// cube; `time` rotates the funnel, 0 by default.
glm::vec3 tornado_velocity(glm::vec3 p, float time);
VectorField tornado_field(glm::ivec3 dims, float time = 0.f);

// Arnold-Beltrami-Childress flow on [0, 2pi]^3 with A = sqrt(3), B = sqrt(2), C = 1. A Beltrami
// field: its vorticity equals the velocity, so normalized helicity is 1 everywhere.
glm::vec3 abc_velocity(glm::vec3 p);
VectorField abc_field(glm::ivec3 dims);

// Simple fields for tests, on [-1, 1]^3.
VectorField uniform_field(glm::ivec3 dims, glm::vec3 velocity = {1.f, 0.f, 0.f});
// Rigid rotation about the z axis, v = omega * (-y, x, 0): linear, so trilinear sampling is exact.
VectorField rotation_field(glm::ivec3 dims, float omega = 1.f);
// Rotation about z plus a constant axial speed: streamlines are helices of pitch 2pi*axial/omega.
VectorField helix_field(glm::ivec3 dims, float omega = 1.f, float axial = 0.2f);

// The names accepted by make_named_field.
const std::vector<std::string>& analytic_field_names();
// Throws std::invalid_argument for an unknown name.
VectorField make_named_field(std::string_view name, glm::ivec3 dims, float time = 0.f);

}  // namespace fc
