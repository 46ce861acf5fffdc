#pragma once
// The benchmark assembly of docs/performance.md, built in code: a six-block cube-sphere grid
// (radius 0.5 to 1.0, wall clustered) inside a refinement box [-1.3, 1.3]^3 that follows the
// sphere's translations (a hybrid grid) inside a uniform background box [-6, 6]^3. About a quarter
// of the points are on the sphere grid, a quarter on the refinement block, a half on the box.
#include "suggar_like/assembly.hpp"

namespace towtank::connectivity {

Assembly sphere_in_box(double total_points);

}  // namespace towtank::connectivity
