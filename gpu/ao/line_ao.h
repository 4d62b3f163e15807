#pragma once
// Ambient occlusion for lines (dense-lines paper §6.3), the voxel method step by step:
//   1. rasterize the lines into an N^3 grid (3D Bresenham), counting lines per voxel, then
//      normalize the counts to [0, 1] (a line density);
//   2. subdivide a hemisphere for each of the six axis directions into ray bins: a pyramid of
//      four tetrahedra, each split 1 -> 4 per subdivision;
//   3. build the voxel stencil of every ray bin within the maximum distance r;
//   4. sort each bin's voxels by distance;
//   5. per voxel that holds a vertex: blend each bin's densities front to back like alpha,
//      weighted by w(d, r) = (1 - d/r)^4 (4d/r + 1), and average the bins of each hemisphere
//      (the blend o' = o + (1 - o) a equals 1 - prod(1 - a): each neighbour is read once and
//      its log(1 - a) added to every bin it is in);
//   6. copy each voxel's six values to its vertices.
// A line does not occlude itself: step 5 sums each voxel's neighbourhood once with all lines
// counted, then each line that has vertices there takes its own passes back out of the bins
// they fall in. The sums read only occupied neighbours (row bit masks), per set of bins, and
// up to 8 centre voxels next to each other along x read each row once. Occlusion is 0 for
// open space and approaches 1 behind dense lines. The lines are scaled uniformly to fit the
// grid's cube.
#include <optional>
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/gtc/type_precision.hpp>

#include "core/line_ao_params.h"
#include "core/line_set.h"
#include "gpu/ao/line_ao_kernels.h"  // ao_weight: the attenuation w(d, r) of eq. 6
#include "gpu/backend/backend.h"

namespace fc {

// Directions of the six hemispheres, in this order.
inline constexpr std::array<glm::ivec3, 6> kAoDirections{glm::ivec3{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

struct LineAo {
  std::vector<std::array<float, 6>> per_vertex;  // occlusion per direction (kAoDirections)
  std::size_t voxels_computed = 0;               // (voxel, line) pairs that hold a vertex
};

// Step 1: the normalized line density, voxels^3, x fastest, and the world -> voxel mapping.
struct LineDensity {
  int size = 0;
  std::vector<float> density;         // counts / max_count
  std::vector<std::uint32_t> counts;  // lines passing each voxel
  std::uint32_t max_count = 0;
  std::vector<glm::i16vec3> vertex_voxel;  // per vertex of the lines: voxel_of(its position)
  glm::vec3 origin{0.f};  // world position of voxel (0, 0, 0)'s corner
  float voxel = 1.f;      // world size of a voxel
  glm::ivec3 voxel_of(const glm::vec3& p) const;
  float at(int x, int y, int z) const;  // 0 outside the grid
};
LineDensity rasterize_lines(const LineSet& lines, int voxels, const Backend& backend);

// Steps 2-4: the ray bins of one hemisphere, each a list of voxel offsets sorted by distance.
struct RayBin {
  std::vector<glm::ivec3> offsets;
  std::vector<float> weights;  // w(|offset|, r), alongside
};
std::vector<RayBin> hemisphere_stencil(const glm::ivec3& axis, float max_distance, int subdivisions);


// The six values as the lines' vertex attributes ao_px, ao_nx, ao_py, ao_ny, ao_pz, ao_nz
// (they travel with the lines into files and extrusion).
inline constexpr std::array<const char*, 6> kLineAoAttributes{"ao_px", "ao_nx", "ao_py", "ao_ny", "ao_pz", "ao_nz"};
void set_line_ao_attributes(LineSet& lines, const LineAo& ao);
// The six attributes when the lines carry all of them, in that order.
std::optional<std::array<const Attribute*, 6>> find_line_ao_attributes(const LineSet& lines);

// How step 5 sums a voxel's neighbours on the CPU: along the occupied bits of each row, runs of
// centres at once (the fast CPU path), or one stencil entry at a time, as a GPU block does (on
// the CPU it checks that both give the same occlusion, up to the order of the sums).
enum class LineAoForm : std::uint8_t { Rows, Entries };

// Steps 1-6. `progress` (done, total) reports the voxels computed.
LineAo compute_line_ao(const LineSet& lines, const LineAoParams& params, const Backend& backend, const ProgressFn& progress = {},
                       LineAoForm form = LineAoForm::Rows);

}  // namespace fc
