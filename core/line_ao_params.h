#pragma once
// The parameters of line ambient occlusion (dense-lines paper §6.3), as plain data.

namespace fc {

struct LineAoParams {
  int voxels = 128;            // grid resolution per axis
  float max_distance = 20.f;   // r, in voxels
  int subdivisions = 2;        // 1 -> 4 splits of the pyramid's four tetrahedra
  // 1: the method as above. k > 1: a faster approximation beside it, the same method on a grid
  // k times coarser with r / k (the same world distance), about k^6 times less work.
  int coarsen = 1;
  bool operator==(const LineAoParams&) const = default;
};

}  // namespace fc
