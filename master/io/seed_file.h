#pragma once
// Explicit seed files: one point per line, "x y z" (spaces or commas), '#' starts a comment.
#include <filesystem>
#include <vector>

#include <glm/vec3.hpp>

namespace fc {

std::vector<glm::vec3> read_seed_file(const std::filesystem::path& path);  // throws InputError
void write_seed_file(const std::filesystem::path& path, const std::vector<glm::vec3>& seeds);

}  // namespace fc
