# SPDX-License-Identifier: AGPL-3.0-or-later
"""check_vtu.py DIR: reads the .vtu files of make_vtu_samples with VTK's own reader
(vtkXMLUnstructuredGridReader, Debian python3-vtk9) and checks them against DIR/*.json:

- cell count, point count (equal control points shared, so cells sharing a facet are VTK's
  neighbours), cell type 78
  (VTK_BEZIER_TETRAHEDRON), the degree VTK derives, cell data kind and patch (Int32, kind the
  active scalars), the field data kind_names, and no error or warning from VTK;
- point order: the point at VTK's local index p is, bit for bit, bzg's control point p_ijk
  with (i, j, k) = n * VTK's own parametric coordinates of p (vtkBezierTetra);
- evaluation: VTK's vtkBezierTetra.EvaluateLocation at (r, s, t) = bzg's (u, v, w) equals the
  exact de Casteljau value to a relative 1e-12 of the cell's coordinate scale. A tolerance is
  right here: this is display output compared with VTK's floating-point Bernstein sums, not a
  geometric decision;
- vtk_tetrahedron_lattice for degrees 1..10 equals VTK's parametric coordinates times n.

Exits 0 if all hold, 1 otherwise (also when VTK's Python module is missing: the test fails
rather than skips)."""
import json
import os
import sys

try:
    from vtkmodules.vtkCommonCore import (VTK_INT, reference, vtkIdList, vtkOutputWindow,
                                          vtkStringOutputWindow, vtkVersion)
    from vtkmodules.vtkCommonDataModel import vtkBezierTetra
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError as e:
    print(f"FAIL: VTK's Python module is missing ({e}); install the Debian package "
          "python3-vtk9 (./run test installs it)")
    sys.exit(1)

BEZIER_TETRAHEDRON = 78
RELATIVE_TOLERANCE = 1e-12
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def point_count(n):
    return (n + 1) * (n + 2) * (n + 3) // 6


def vtk_lattice(cell, n):
    """(i, j, k) of each local point from VTK's own parametric coordinates."""
    pc = cell.GetParametricCoords()
    out = []
    for p in range(point_count(n)):
        ijk = tuple(round(pc[3 * p + c] * n) for c in range(3))
        if any(abs(pc[3 * p + c] * n - ijk[c]) > 1e-9 for c in range(3)):
            fail(f"degree {n}: VTK's point {p} is not a lattice point")
        out.append(ijk)
    return out


def bezier_tetra(n):
    t = vtkBezierTetra()
    t.GetPointIds().SetNumberOfIds(point_count(n))
    t.GetPoints().SetNumberOfPoints(point_count(n))
    t.Initialize()
    return t


def read(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def check_arrays(name, grid, expected):
    cd = grid.GetCellData()
    for array, values in (("kind", [c["kind"] for c in expected["cells"]]),
                          ("patch", [c["patch"] for c in expected["cells"]])):
        a = cd.GetArray(array)
        if a is None:
            fail(f"{name}: no cell data '{array}'")
            continue
        if a.GetDataType() != VTK_INT or a.GetNumberOfComponents() != 1:
            fail(f"{name}: cell data '{array}' is {a.GetDataTypeAsString()}, not one Int32")
        got = [int(a.GetValue(i)) for i in range(a.GetNumberOfTuples())]
        if got != values:
            fail(f"{name}: cell data '{array}' is {got}, expected {values}")
    scalars = cd.GetScalars()
    if scalars is None or scalars.GetName() != "kind":
        fail(f"{name}: the active cell scalars are not 'kind'")
    names = grid.GetFieldData().GetAbstractArray("kind_names")
    got = [names.GetValue(i) for i in range(names.GetNumberOfValues())] if names else None
    if got != expected["kind_names"]:
        fail(f"{name}: field data kind_names is {got}, expected {expected['kind_names']}")


def check_cell(name, n, c, cell, expected, worst):
    """Point order (exact) and evaluation (relative tolerance); returns the worst relative error."""
    if cell.GetCellType() != BEZIER_TETRAHEDRON or cell.GetOrder() != n:
        fail(f"{name}: cell {c} has type {cell.GetCellType()} and degree {cell.GetOrder()}")
        return worst
    by_ijk = {tuple(p["ijk"]): tuple(p["xyz"]) for p in expected["points"]}
    for p, ijk in enumerate(vtk_lattice(cell, n)):
        got = cell.GetPoints().GetPoint(p)
        if got != by_ijk[ijk]:
            fail(f"{name}: cell {c}, VTK point {p} (p_{ijk}) is {got}, expected {by_ijk[ijk]}")
    scale = max(abs(x) for xyz in by_ijk.values() for x in xyz)
    weights = [0.0] * point_count(n)
    for s in expected["samples"]:
        x = [0.0, 0.0, 0.0]
        cell.EvaluateLocation(reference(0), s["uvw"], x, weights)
        err = max(abs(a - b) for a, b in zip(x, s["xyz"])) / scale
        worst = max(worst, err)
        if err > RELATIVE_TOLERANCE:
            fail(f"{name}: cell {c} at (u, v, w) = {s['uvw']}: VTK gives {x}, "
                 f"de Casteljau {s['xyz']} (relative error {err:.3g})")
    return worst


def check_neighbours(name, n, grid, cells):
    """Shared points make cells VTK's neighbours: across each cell's base facet (corners p_000,
    p_n00, p_0n0, VTK's points 0, 1, 2) VTK finds the cells that hold those three corners."""
    def points_at(cell, lattice):
        return {tuple(p["xyz"]) for p in cell["points"] if tuple(p["ijk"]) in lattice}

    base_corners = ((0, 0, 0), (n, 0, 0), (0, n, 0))
    corners = [points_at(c, base_corners + ((0, 0, n),)) for c in cells]
    for c, cell in enumerate(cells):
        base = points_at(cell, base_corners)
        expected = [o for o in range(len(cells)) if o != c and base <= corners[o]]
        ids = vtkIdList()
        for p in range(3):
            ids.InsertNextId(grid.GetCell(c).GetPointId(p))
        found = vtkIdList()
        grid.GetCellNeighbors(c, ids, found)
        got = sorted(found.GetId(i) for i in range(found.GetNumberOfIds()))
        if got != expected:
            fail(f"{name}: cell {c}'s neighbours across its base are {got}, expected {expected}")


def check_degree(d, n):
    name = f"vtu_degree{n}.vtu"
    with open(os.path.join(d, f"vtu_degree{n}.json")) as f:
        expected = json.load(f)
    grid = read(os.path.join(d, name))
    cells = expected["cells"]
    if grid.GetNumberOfCells() != len(cells):
        fail(f"{name}: {grid.GetNumberOfCells()} cells, expected {len(cells)}")
        return
    distinct = {tuple(p["xyz"]) for c in cells for p in c["points"]}
    if grid.GetNumberOfPoints() != len(distinct):
        fail(f"{name}: {grid.GetNumberOfPoints()} points, expected {len(distinct)} distinct ones")
    check_arrays(name, grid, expected)
    check_neighbours(name, n, grid, cells)
    worst = 0.0
    for c, e in enumerate(cells):
        if grid.GetCellType(c) != BEZIER_TETRAHEDRON:
            fail(f"{name}: cell {c} has type {grid.GetCellType(c)}")
            continue
        worst = check_cell(name, n, c, grid.GetCell(c), e, worst)
    samples = sum(len(e["samples"]) for e in cells)
    print(f"{name}: {len(cells)} cells, {grid.GetNumberOfPoints()} points, {samples} evaluations, "
          f"worst relative error {worst:.3g}")


def check_lattices(d):
    with open(os.path.join(d, "vtu_lattice.json")) as f:
        lattices = json.load(f)
    for n_text, ours in sorted(lattices.items(), key=lambda item: int(item[0])):
        n = int(n_text)
        theirs = vtk_lattice(bezier_tetra(n), n)
        if [tuple(x) for x in ours] != theirs:
            fail(f"degree {n}: vtk_tetrahedron_lattice {ours} differs from VTK's {theirs}")
    degrees = sorted(map(int, lattices))
    print(f"vtk_tetrahedron_lattice: degrees {degrees[0]}..{degrees[-1]} compared with VTK's")


def main():
    if len(sys.argv) != 2:
        print("usage: check_vtu.py DIR")
        return 2
    d = sys.argv[1]
    messages = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(messages)
    print(f"VTK {vtkVersion.GetVTKVersion()}")
    for n in range(1, 5):
        check_degree(d, n)
    empty = read(os.path.join(d, "vtu_empty.vtu"))
    if empty.GetNumberOfCells() != 0 or empty.GetNumberOfPoints() != 0:
        fail("vtu_empty.vtu: not empty")
    check_lattices(d)
    if messages.GetOutput():
        fail("VTK reported: " + messages.GetOutput().strip())
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
