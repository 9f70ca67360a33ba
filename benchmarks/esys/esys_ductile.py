"""ESyS-Particle 2.3.5 side of benchmarks/dem/matrix_speed.py: the chapter-7 "ductile matrix"
scene of the thesis's appendix script on our packing, timed (issue 15 item 4).

Run under ESyS (1 master + W workers; standard library only)::

    mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np W+1 \
        /usr/bin/esysparticle benchmarks/esys/esys_ductile.py --args ARGS.json

ARGS.json: geo (benchmarks/esys/geo.py: our packing, tag 1 = layer discs, connections = the
layer's bond pairs), workers, width, height, dt, warmup, steps, strain_rate, confining_stress,
cohesion, rmax.

Interactions as the thesis's ductile setup: ``NRotElasticPrms`` (k = 1, scaling on) and
``LinearDashpotPrms`` (alpha 0.1, cutoff 1) on every pair (tag mask 0), a second pair of each
on pairs with a layer disc (the thesis's doubling), ``BrittleBeamPrms`` bonds (E 1, nu 0.3, C,
tan phi 0.6) on the connections, ``RotFrictionPrms`` between layer discs after a break,
``RotDampingPrms`` 0.01; four ``NRotElasticWallPrms`` walls (k 1; the thesis's side walls are
soft-bonded, ours free: the same simplification as scenes/ch7.py); side walls moved apart by
``moveWallBy`` each step (strain_rate x width / 2 each), top and bottom pushed with
confining_stress x the current width (``applyForceToWall``), as the thesis's runner does.
``force2dComputations(True)`` after the groups (the thesis's order). Prints one
``RESULT {json}`` line: the wall time of the timed steps (loop_s), steps, particles.
"""

import json
import sys
import time


def main(a):
    from esys.lsm import (
        BrittleBeamPrms,
        LinearDashpotPrms,
        LsmMpi,
        NRotElasticPrms,
        NRotElasticWallPrms,
        RotDampingPrms,
        RotFrictionPrms,
    )
    from esys.lsm.util import Vec3

    w, h, dt = a["width"], a["height"], a["dt"]
    nw = int(a["workers"])
    sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
    sim.initVerletModel("RotSphere", 2.2 * a["rmax"], 0.1)
    sim.setSpatialDomain(Vec3(-0.5 * w, -0.5 * h, -1.0), Vec3(1.5 * w, 1.5 * h, 1.0))
    sim.setTimeStepSize(dt)
    sim.readGeometry(a["geo"])
    sim.createInteractionGroupTagged(NRotElasticPrms("elastic1", 1.0, True), 0, 0, 0, 0)
    sim.createInteractionGroupTagged(NRotElasticPrms("elastic2", 1.0, True), 0, 0, 1, 1)
    sim.createInteractionGroupTagged(LinearDashpotPrms("dashpot1", 0.1, 1.0), 0, 0, 0, 0)
    sim.createInteractionGroupTagged(LinearDashpotPrms("dashpot2", 0.1, 1.0), 0, 0, 1, 1)
    sim.createInteractionGroup(BrittleBeamPrms("bonded", 1.0, 0.3, a["cohesion"], 0.6, 0))
    sim.createInteractionGroupTagged(RotFrictionPrms("friction1", 1.0, 0.6, 0.6, 1.0, True),
                                     1, 1, 1, 1)
    sim.createExclusion("bonded", "friction1")
    sim.createInteractionGroup(RotDampingPrms("rot_damping", 0.01, 50))
    walls = {"bottom": ((0.0, 0.0), (0.0, 1.0)), "top": ((0.0, h), (0.0, -1.0)),
             "left": ((0.0, 0.0), (1.0, 0.0)), "right": ((w, 0.0), (-1.0, 0.0))}
    for name, (p, n) in walls.items():
        sim.createWall(name, Vec3(p[0], p[1], 0.0), Vec3(n[0], n[1], 0.0))
        sim.createInteractionGroup(NRotElasticWallPrms("w_" + name, name, 1.0))
    sim.force2dComputations(True)
    total = int(a["warmup"]) + int(a["steps"])
    sim.setNumTimeSteps(total + 10)
    v = 0.5 * a["strain_rate"] * w
    width = w
    n_particles = len(sim.getParticleList())
    t_loop = 0.0
    # walls moved every `every` steps by `every` steps' displacement (every = 1: the thesis's
    # runner; each call is a master-worker round trip, ~ms on a loaded machine)
    every = max(1, int(a.get("wall_every", 1)))
    try:
        for step in range(total):
            t0 = time.time()
            if step % every == 0:
                sim.moveWallBy("left", Vec3(-v * dt * every, 0.0, 0.0))
                sim.moveWallBy("right", Vec3(v * dt * every, 0.0, 0.0))
                width += 2.0 * v * dt * every
                f = a["confining_stress"] * width
                sim.applyForceToWall("w_bottom", Vec3(0.0, f, 0.0))
                sim.applyForceToWall("w_top", Vec3(0.0, -f, 0.0))
            sim.runTimeStep()
            if step >= int(a["warmup"]):
                t_loop += time.time() - t0
    finally:
        sim.exit()
    print("RESULT " + json.dumps({"loop_s": t_loop, "steps": int(a["steps"]),
                                  "particles": n_particles, "workers": nw}), flush=True)


if __name__ == "__main__":
    main(json.loads(open(sys.argv[sys.argv.index("--args") + 1]).read()))
