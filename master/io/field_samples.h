#pragma once
// What every field reader does with the samples it read: infinite values are an error, NaN
// vectors are masked regions (land in an ocean model, a solid body in CFD) that lines stop at,
// or zero with `nan_as_zero`.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/vector_field.h"
#include "master/io/vtk_legacy.h"

namespace fc {

// Throws InputError naming `file` (and `line`, when not 0) and the grid index of the first
// infinite value in `array`. A vector with any NaN component becomes all NaN (one mask per
// sample), or zero with options.nan_as_zero.
void check_samples(const std::filesystem::path& file, std::size_t line, const std::string& array, VectorField& field,
                   const FieldReadOptions& options);

// Samples whose vector is NaN.
std::size_t nan_sample_count(const VectorField& field);

}  // namespace fc

namespace fc {

// Cell data to point data as ParaView's filter of that name does it: each point the mean of
// the (up to eight) cells around it, NaN cells left out (NaN where all are). `cells` holds
// (dims.x - 1) * (dims.y - 1) * (dims.z - 1) vectors, x fastest.
std::vector<glm::vec3> cell_to_point_average(glm::ivec3 point_dims, const std::vector<glm::vec3>& cells);

}  // namespace fc
