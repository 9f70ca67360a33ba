"""A gengeo packing of the calibration sample (20 x 40, r 0.2..1.0), bonded as gengeo bonds
(``MNTable2D.generateBonds(0, tol, 0)``: pairs whose surfaces are less than ``tol`` apart),
written as an LSMGeometry file: the kind of packing ESyS's own calibration numbers in
../shared/docs/esys-to-yade.md were measured on. Used by benchmarks/esys/vs_ours.py
``--gengeo`` (experiment: same code, other packing).

Run with Debian's python3 (package python3-gengeo), not the venv:

    /usr/bin/python3 benchmarks/esys/gengeo_packing.py OUT.geo [--width 20 --height 40
        --r-min 0.2 --r-max 1.0 --tol 1e-5 --random]

gengeo's InsertGenerator2D is deterministic unless ``--random`` (gengeo's seed=True: seeded
from the clock, so not reproducible; the file written is what the runs use).
"""

import argparse


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--width", type=float, default=20.0)
    ap.add_argument("--height", type=float, default=40.0)
    ap.add_argument("--r-min", type=float, default=0.2)
    ap.add_argument("--r-max", type=float, default=1.0)
    ap.add_argument("--tol", type=float, default=1e-5)
    ap.add_argument("--random", action="store_true")
    a = ap.parse_args()
    from gengeo import BoxWithLines2D, InsertGenerator2D, Line2D, MNTable2D, Vector3

    lo, hi = Vector3(0.0, 0.0, 0.0), Vector3(a.width, a.height, 0.0)
    box = BoxWithLines2D(lo, hi)
    corners = [Vector3(0.0, 0.0, 0.0), Vector3(a.width, 0.0, 0.0),
               Vector3(a.width, a.height, 0.0), Vector3(0.0, a.height, 0.0)]
    for i in range(4):
        box.addLine(Line2D(corners[i], corners[(i + 1) % 4]))
    table = MNTable2D(lo, hi, 2.5 * a.r_max, 1)
    packer = InsertGenerator2D(a.r_min, a.r_max, 1000, 1000, 1.0e-6, bool(a.random))
    packer.generatePacking(box, table, 0, 0)
    table.generateBonds(0, a.tol, 0)
    table.write(a.out, 1)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
