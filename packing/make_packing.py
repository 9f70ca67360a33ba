"""Generate one packing: python packing/make_packing.py --width W --height H --r-min A
--r-max B --seed S --out results/packings/<id>.npz  (writes <id>.npz and <id>.json)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from packing.generate import generate  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    for k in ("width", "height", "r-min", "r-max"):
        ap.add_argument(f"--{k}", type=float, required=True)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--out", type=Path, required=True)
    a = ap.parse_args(argv)
    res = generate(a.width, a.height, a.r_min, a.r_max, a.seed)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = a.out.with_name(a.out.stem + ".tmp.npz")
    np.savez(tmp, pos=res["pos"], radius=res["radius"])
    tmp.replace(a.out)
    q = {"width": a.width, "height": a.height, "r_min": a.r_min, "r_max": a.r_max,
         "seed": a.seed, **res["quality"]}
    a.out.with_suffix(".json").write_text(json.dumps(q, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
