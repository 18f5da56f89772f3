# SPDX-License-Identifier: AGPL-3.0-or-later
"""check_mesh_vtu.py PREFIX: what `bzg mesh -o PREFIX` wrote to PREFIX.vtu, read by VTK's own
reader (Debian python3-vtk9), against the exact mesh PREFIX.bzg read here with Python's exact
fractions (an independent reader and evaluator):

- as many cells as elements, each VTK_BEZIER_TETRAHEDRON (78) of the mesh's degree;
- cell data kind names the element's kind (Face +n / Face -n for face, InnerEdge,
  BoundaryEdge or BoundaryEdge auxiliary for the edge kinds, Straight);
- every control point VTK holds is the exact one rounded to double (bit for bit), at VTK's own
  parametric position of it;
- at sample parameters, VTK's EvaluateLocation equals the exact value of the Bezier
  tetrahedron (fractions, then rounded) to a relative 1e-12 (display output compared with VTK's
  floating-point sums, not a geometric decision).
Exits 0 if all hold, 1 otherwise (also when VTK's Python module is missing)."""
import sys
from fractions import Fraction
from math import factorial

try:
    from vtkmodules.vtkCommonCore import reference
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError as e:
    print(f"FAIL: VTK's Python module is missing ({e}); install the Debian package python3-vtk9")
    sys.exit(1)

KINDS = {"face": ("Face +n", "Face -n"), "inner-edge": ("InnerEdge",),
         "boundary-edge": ("BoundaryEdge", "BoundaryEdge auxiliary"), "straight": ("Straight",)}
SAMPLES = [(Fraction(1, 4), Fraction(1, 4), Fraction(1, 4)), (Fraction(1, 2), Fraction(1, 8), Fraction(1, 8)),
           (Fraction(1, 10), Fraction(7, 10), Fraction(1, 10)), (Fraction(0), Fraction(0), Fraction(1))]


def read_bzg(path):
    lines = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    degree = int(lines[1][1])
    count = int(lines[2][1])
    per = (degree + 1) * (degree + 2) * (degree + 3) // 6
    elements, at = [], 3
    for _ in range(count):
        kind = lines[at][2]
        points = [tuple(Fraction(x) for x in lines[at + 1 + p]) for p in range(per)]
        elements.append((kind, points))
        at += 1 + per
    return degree, elements


def lattice(n):
    """(i, j, k) in the exact format's storage order: k outer, then j, then i."""
    return [(i, j, k) for k in range(n + 1) for j in range(n + 1 - k) for i in range(n + 1 - k - j)]


def evaluate(n, points, uvw):
    u, v, w = uvw
    t = 1 - u - v - w
    out = [Fraction(0)] * 3
    for (i, j, k), p in zip(lattice(n), points):
        l = n - i - j - k
        b = Fraction(factorial(n), factorial(i) * factorial(j) * factorial(k) * factorial(l)) * u**i * v**j * w**k * t**l
        for c in range(3):
            out[c] += b * p[c]
    return [float(x) for x in out]


def main():
    prefix = sys.argv[1]
    n, elements = read_bzg(prefix + ".bzg")
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(prefix + ".vtu")
    reader.Update()
    grid = reader.GetOutput()
    failures = []
    if grid.GetNumberOfCells() != len(elements):
        failures.append(f"{grid.GetNumberOfCells()} cells, {len(elements)} elements")
    names_array = grid.GetFieldData().GetAbstractArray("kind_names")
    names = [names_array.GetValue(i) for i in range(names_array.GetNumberOfValues())]
    kind = grid.GetCellData().GetArray("kind")
    worst, evaluations = 0.0, 0
    for c, (k, points) in enumerate(elements[: grid.GetNumberOfCells()]):
        cell = grid.GetCell(c)
        if cell.GetCellType() != 78 or cell.GetOrder() != n:
            failures.append(f"cell {c}: type {cell.GetCellType()}, degree {cell.GetOrder()}")
            continue
        if names[int(kind.GetValue(c))] not in KINDS[k]:
            failures.append(f"cell {c}: kind {names[int(kind.GetValue(c))]} for a {k} element")
        by_ijk = dict(zip(lattice(n), points))
        pc = cell.GetParametricCoords()
        for p in range(len(points)):
            ijk = tuple(round(pc[3 * p + a] * n) for a in range(3))
            if cell.GetPoints().GetPoint(p) != tuple(float(x) for x in by_ijk[ijk]):
                failures.append(f"cell {c}: VTK point {p} is not p_{ijk} rounded")
        scale = max(abs(float(x)) for p in points for x in p) or 1.0
        weights = [0.0] * len(points)
        for s in SAMPLES:
            x = [0.0, 0.0, 0.0]
            cell.EvaluateLocation(reference(0), [float(a) for a in s], x, weights)
            err = max(abs(a - b) for a, b in zip(x, evaluate(n, points, s))) / scale
            worst, evaluations = max(worst, err), evaluations + 1
            if err > 1e-12:
                failures.append(f"cell {c} at {s}: relative error {err:.3g}")
    for f in failures[:20]:
        print("FAIL: " + f)
    print(f"{prefix}.vtu: {grid.GetNumberOfCells()} cells of degree {n}, {evaluations} evaluations, "
          f"worst relative error {worst:.3g}; " + ("ok" if not failures else f"{len(failures)} failures"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
