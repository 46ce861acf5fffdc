#pragma once
// Weights for walls that overlap (as USURP gives them): where several grids of one object cover
// the same piece of body surface, each piece must count once in the force and moment (Eqs. 40-41).
//
// Rule: an object's wall faces are ranked in the order of the assembly file (grid by grid, faces
// i_min .. k_max); a piece of surface counts on the first face that covers it. Every wall node's
// dual area is the four quarters of the panels around it (two half segments on a planar grid),
// as the solver's wall forces integrate it; its weight is the part of that area no earlier face
// covers:
//   w_n = sum_q A_q,uncovered / sum_q A_q,
// measured on m x m sample points per quarter (m per half segment), each weighted by its bilinear
// area element. A sample is covered when it lies on a triangle of an earlier face (two per
// panel; segments on a planar grid): its projection inside the triangle, within a quarter of the
// triangle's longest edge of its plane, the two normals (fluid to wall) less than 60 degrees
// apart. The weights depend only on the assembly as stored: the wall grids of one object move
// together, so they hold at every position.
//
// The error of a weight is that of the sampling: at most one row of samples per quarter that the
// border of an earlier face crosses, so the weighted area of an object converges like 1/m times
// the share of its panels cut by such borders (the test in tests/test_wall_weights.cpp measures it).
#include <array>
#include <string>
#include <vector>

#include "suggar_like/assembly.hpp"

namespace towtank::connectivity {

struct WallWeights {
  // weight[g][face]: per point of the face, index a + n_a b over its two in-plane directions in
  // increasing order (i_min: j, k; j_min: i, k; k_min: i, j); empty when the face is no wall.
  std::vector<std::array<std::vector<double>, 6>> weight;
  std::vector<std::array<std::size_t, 6>> stride;  // n_a of each face
  // The wall faces that some earlier face of their object overlaps (their weights are not all 1).
  std::vector<std::string> overlapped;

  double at(std::size_t grid, int face, int i, int j, int k) const;
};

// `samples`: m, the samples per quarter along each direction (>= 1). `holes`, when given (per
// grid, Plot3D order, true at a hole of the connectivity), leaves out the panels with a hole
// corner: they neither count nor cover, so their piece of surface counts on the next face that
// covers it (a patch's corners, where its fringes meet, are holes without a value).
WallWeights wall_weights(const Assembly& assembly, int samples = 16, const std::vector<std::vector<bool>>* holes = nullptr);

}  // namespace towtank::connectivity
