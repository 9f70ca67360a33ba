"""Chapter 7 matrix types other than the quasi-viscous one (thesis appendix, "ELASTIC SETUP" and
"DOUBLE MATRIX SETUP"): per-step hooks the ``boudinage_pure_shear`` family adds when
``material.matrix`` is ``elastic`` or ``double`` (model units).

* :class:`LayerBonds` - one-shot, right after the bonding step: the runner has given *every*
  bond the elastic matrix's BrittleBeam constants (``bond_constants``: the thesis's ``bonded1``,
  matrix-matrix and matrix-layer bonds, "the bonds between the matrix and the layer have the
  same properties as the bonds between the matrix particles"); this hook gives the layer-layer
  bonds the layer's constants (``bonded2``: E2, C2) through the same bond-model setter
  (:func:`yade_scripts.bonds.set_bonds`) applied to those interactions only, and
  re-checks the time step (a stiffer layer lowers the critical step).
* the elastic setup's translational ``DampingPrms("Damping", 0.01)`` is
  :class:`yade_scripts.hooks.LinearDamping` (force -gamma m v, integrated exactly over
  ``every`` steps, as RotationalDamping does for spins); the family leaves out the discs whose
  velocity a boundary row prescribes.
"""

from __future__ import annotations

import time
from types import SimpleNamespace

from yade_scripts import bonds
from yade_scripts import timestep as tstep


class LayerBonds:
    """Give the bonds between two discs of ``layer_ids`` the layer's BrittleBeam constants
    (``young, poisson, cohesion, tan_phi``) once, at the first hook call after step 0."""

    def __init__(self, layer_ids, constants: dict):
        self.layer = {int(i) for i in layer_ids}
        self.constants = dict(constants)
        self.done = False
        self.n_set = 0
        self.seconds = 0.0

    def rebind(self, O) -> None:
        self.done = True  # a resumed run has its bonds set already (saved in the checkpoint)

    def apply(self, O, step: int) -> None:
        if self.done or step < 1:
            return
        t = time.perf_counter()
        lay = self.layer
        sub = [i for i in O.interactions if i.id1 in lay and i.id2 in lay]
        consts = dict(self.constants)  # model: brittle_beam unless esys_thesis
        self.n_set = bonds.set_bonds(SimpleNamespace(interactions=sub),
                                     consts.pop("model", "brittle_beam"), **consts)
        self.done = True
        tstep.check_time_step(O)  # ValueError (clear message) if the layer's bonds are too stiff
        self.seconds += time.perf_counter() - t
