"""Chapter-8 YADE cases run in a subprocess (YADE's O is a process singleton):
``python tests/ch8_cases.py continued FIRST.json SECOND.json PACKING.npz OUT.npz``.

``continued``: the reference of a two-stage run without any file between the stages: the first
stage stepped in memory through the runner's step loop (:func:`scenes.runner.start_in_memory`)
to its last step, then, in the same scene, the second stage's boundaries
(:func:`scenes.ch8.continue_boudinage_shear`), controllers and hooks swapped in, and the second
stage stepped ``SECOND.run.steps`` steps: positions and velocities of every disc after each of
them, and each bond's normal force at the switch, to OUT.npz. This is "what the first stage would
have done with the new loading", the number a continued run (``--state``) must reproduce.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from yade_scripts.yade_env import import_yade  # noqa: E402

import_yade(threads=1, pypi_vtk=False)
from yade import O  # noqa: E402


def case_continued():
    from scenes import ch8
    from scenes.registry import family
    from scenes.run_scene import check_guards
    from scenes.runner import StepLoop, start_in_memory
    from yade_scripts.recorder import Recorder

    first = json.loads(Path(sys.argv[2]).read_text())
    second = json.loads(Path(sys.argv[3]).read_text())
    pk = dict(np.load(sys.argv[4]))
    loop = start_in_memory(first, O, pk, tempfile.mkdtemp())
    while loop.stage_step < first["run"]["steps"]:
        loop.step()
    rec1 = loop.rec
    fam = family(second["family"])
    info = ch8.continue_boudinage_shear(second, O, loop.info)
    ctrls = fam.attach(second, info)
    hooks = fam.hooks(second, info, O)
    rec = Recorder(O, Path(tempfile.mkdtemp()), {k: tuple(v) for k, v in info["walls"].items()},
                   info["particle_ids"], np.array(info["tags"]), rec1.bonds.copy(),
                   rows=info.get("rows"))
    rec.active[:] = rec1.active
    rec.rebind(O)
    rec.open(None)
    ids = info["particle_ids"]
    fn = [O.interactions[int(a), int(b)].phys.normalForce.norm()
          for a, b in rec1.bonds[rec1.active]]
    two = StepLoop(O, second, info, ctrls, hooks, None, rec, second["run"]["steps"],
                   check_guards)
    pos, vel = [], []
    for _ in range(second["run"]["steps"]):
        two.step()
        pos.append([tuple(O.bodies[i].state.pos)[:2] for i in ids])
        vel.append([tuple(O.bodies[i].state.vel)[:2] for i in ids])
    np.savez(sys.argv[5], pos=np.array(pos), vel=np.array(vel), bond_fn=np.array(fn),
             step0=info["step0"], n_active=int(rec1.active.sum()))
    return {"step0": info["step0"], "n_active": int(rec1.active.sum()),
            "n_broken_stage2": int((~rec.active).sum() - (~rec1.active).sum())}


if __name__ == "__main__":
    res = globals()[f"case_{sys.argv[1]}"]()
    print("RESULT " + json.dumps(res, default=float))
