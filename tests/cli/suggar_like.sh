#!/usr/bin/env bash
# suggar_like's command line: assemble the shipped assemblies, inspect the DCI, orphans and bad
# input give clear messages and non-zero exits, ParaView's readers open the VTK view.
#   tests/cli/suggar_like.sh SUGGAR_LIKE SOURCE_DIR
exe=$1
src=$2
. "$(dirname "$0")/check_lib.sh"

for c in overset_cylinder_2d overset_two_bodies_2d overset_child_parent_2d overset_sphere; do
  run "$exe" assemble "$src/cases/$c/assembly.yaml" --dci "$dir/$c.h5" --vtk "$dir/vtk_$c"
  check "$c assembles without orphans" rc 0
  check "$c: DCI written" test -s "$dir/$c.h5"
  run "$exe" inspect "$dir/$c.h5" --json
  check "$c: inspect --json" says '"orphans": 0'
done
run "$exe" inspect "$dir/overset_sphere.h5"
check "inspect prints a table with the fringe depth" says "fringe"

if python3 -c "import vtk" 2>/dev/null; then
  run python3 -c "
import sys, vtk
r = vtk.vtkXMLMultiBlockDataReader(); r.SetFileName('$dir/vtk_overset_sphere/assembly.vtm'); r.Update()
out = r.GetOutput(); assert out.GetNumberOfBlocks() == 8, out.GetNumberOfBlocks()
b = out.GetBlock(7); assert b.GetPointData().GetArray('donor_grid') is not None
print('blocks', out.GetNumberOfBlocks())"
  check "ParaView's reader opens the assembly with its donor_grid array" says "blocks 8"
fi

# Grids that do not overlap: orphans are listed with grid, (i, j, k) and coordinates.
cat > "$dir/apart.yaml" <<YAML
assembly: {name: apart}
objects: [{name: cylinder}]
grids:
  - name: cylinder
    object: cylinder
    generate: {kind: cylinder_ogrid, radius: 0.5, outer_radius: 1.0, ni: 9, nj: 33, nk: 1, centre: [20, 0, 0]}
    boundaries: {i_min: wall, i_max: overset, j_min: seam, j_max: seam}
  - name: background
    generate: {kind: box, ni: 21, nj: 21, nk: 1}
YAML
run "$exe" assemble "$dir/apart.yaml" --dci "$dir/apart.h5"
check "non-overlapping grids: exit 2" rc 2
check "non-overlapping grids: orphans listed" says "orphan: grid 0 'cylinder' (7, 0, 0) at (20."
check "non-overlapping grids: what to do" says "--accept-orphans"
run "$exe" assemble "$dir/apart.yaml" --dci "$dir/apart.h5" --accept-orphans
check "--accept-orphans: exit 0" rc 0

printf 'assembly: {name: bad}\ngrids:\n  - name: g\n    generate: {kind: box, nk: 1}\n    boundaries: {i_min: wal}\n' > "$dir/bad.yaml"
run "$exe" assemble "$dir/bad.yaml" --dci "$dir/bad.h5"
check "bad face kind: exit 1" rc 1
check "bad face kind: file and line" says "bad.yaml:5:"
check "bad face kind: nothing written" test ! -e "$dir/bad.h5"

echo "not hdf5" > "$dir/fake.h5"
run "$exe" inspect "$dir/fake.h5"
check "inspect of a non-DCI file: exit 1" rc 1
check "inspect of a non-DCI file: says so" says "not an HDF5 file"

run "$exe" --print-schema
check "--print-schema lists the face kinds" says "overset"
finish
