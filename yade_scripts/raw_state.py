"""Positions and velocities of YADE bodies read, and velocity kicks written, straight in the
bodies' ``State`` objects in memory (numba): the interface exchange of the numba matrix stepper
(:mod:`coupling.matrix_band`) without one boost.python call per body.

Why: the bulk API (``Subdomain.getStateValuesFromIds`` + ``O.forces.setPermF`` per body) costs
~1.6-2 us per exchanged body and step (../shared/docs/yade-exchange.md), as much as YADE's own
step of a bonded disc; the memory path costs ~0.01 us.

What is touched, per body (YADE 2023.02a, x86-64; the layout is probed and checked, never
assumed; the machinery is :mod:`yade_scripts.raw_bonds`'s): the ``State`` object's position
(``se3.position``), velocity (``vel``) and angular velocity (``angVel``), three doubles each
(the velocity dampings of :mod:`yade_scripts.hooks` scale the last two in place). The State's
address is the one YADE's ``repr`` names; the offsets are found by writing a sentinel through
the API and finding its bytes inside the object's own heap block (then the old value is written
back and the bytes must be restored), in a forked child first (a wrong layout can only crash
the child). Then every body is read both ways and must agree; :meth:`RawStates.verify` repeats
that check when asked (the stepper does every ``VERIFY_EVERY`` steps) and the stepper falls
back to the API on a disagreement. Reads happen between steps (YADE idle); the kick (v += dt F
/ m on the free axes) happens inside the step, in a ``PyRunner`` between the InteractionLoop
(which reads v_{n-1/2}) and NewtonIntegrator (which then adds YADE's own forces): the same
update as a permanent force, to round-off, as long as NewtonIntegrator has no damping (the
stepper uses the API otherwise). The caller holds the State wrappers (shared_ptrs) while it
uses their addresses.
"""

from __future__ import annotations

import re
import struct

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

from yade_scripts import raw_bonds as rb
from yade_scripts.raw_bonds import _load_f64

_WINDOW = 512  # bytes of a State searched for the sentinel


@intrinsic
def _store_f64(typingctx, addr, val):
    """Write the double ``val`` at integer address ``addr``."""
    from llvmlite import ir

    def codegen(context, builder, sig, args):
        builder.store(args[1], builder.inttoptr(args[0], ir.DoubleType().as_pointer()))
        return context.get_dummy_value()

    return types.void(types.int64, types.float64), codegen


@njit(cache=True)
def _read(addr, off_pos, off_vel, row0, pos, vel, pos_ref):
    """pos, vel rows row0.. (x, y) from memory; returns the largest displacement since
    pos_ref."""
    m2 = 0.0
    for k in range(addr.shape[0]):
        r = row0 + k
        pos[r, 0] = _load_f64(addr[k] + off_pos)
        pos[r, 1] = _load_f64(addr[k] + off_pos + 8)
        vel[r, 0] = _load_f64(addr[k] + off_vel)
        vel[r, 1] = _load_f64(addr[k] + off_vel + 8)
        dx = pos[r, 0] - pos_ref[r, 0]
        dy = pos[r, 1] - pos_ref[r, 1]
        m2 = max(m2, dx * dx + dy * dy)
    return np.sqrt(m2)


@njit(cache=True)
def _read_xyz(addr, off, out):
    for k in range(addr.shape[0]):
        for d in range(3):
            out[k, d] = _load_f64(addr[k] + off + 8 * d)


@njit(cache=True)
def _scale(addr, off, n_comp, factor):
    """Components 0..n_comp-1 of the Vector3r at ``off`` of every body times ``factor``."""
    for k in range(addr.shape[0]):
        for d in range(n_comp):
            a = addr[k] + off + 8 * d
            _store_f64(a, _load_f64(a) * factor)


@njit(cache=True)
def _kick(addr, off_vel, free, idx, force, row0, mass, dt):
    """v += dt (F / m) on the free axes of bodies ``idx`` (force rows row0 + k)."""
    for q in range(idx.shape[0]):
        k = idx[q]
        for d in range(2):
            if free[k, d]:
                a = addr[k] + off_vel + 8 * d
                _store_f64(a, _load_f64(a) + dt * (force[row0 + k, d] / mass[k]))


def _offset(state, name: str, salt: int) -> int:
    """Byte offset of the Vector3r attribute ``name`` of ``state`` (sentinel search in the
    object's heap block; the old value restored and checked)."""
    a = rb.known_address(state)
    old = tuple(getattr(state, name))
    vals = [1.0e-7 * (1 + salt) * (1.0 + 0.123456789 * j) + 0.987654321 for j in range(3)]
    pattern = struct.pack("<3d", *vals)
    s_before, s_after, s_restored = rb._snapshots(3, rb._extent(a, _WINDOW))
    before = rb._read_into(a, s_before)
    setattr(state, name, tuple(vals))
    try:
        after = rb._read_into(a, s_after)
    finally:
        setattr(state, name, old)
    restored = rb._read_into(a, s_restored)
    hits = [m.start() for m in re.finditer(re.escape(pattern), after.tobytes())]
    diff = np.flatnonzero(before != after)
    if len(hits) != 1 or hits[0] % 8 or (len(diff) and (diff.min() < hits[0] or
                                                          diff.max() >= hits[0] + 24)):
        raise ValueError(f"State.{name}: sentinel found at {hits[:3]}, {len(diff)} bytes "
                         "changed")
    if not np.array_equal(restored, before):
        raise ValueError(f"State.{name} not restored")
    return hits[0]


def _probe(states) -> dict:
    """The layout from the first state, then every state read once from memory."""
    lay = {"pos": _offset(states[0], "pos", 1), "vel": _offset(states[0], "vel", 2),
           "angVel": _offset(states[0], "angVel", 3)}
    addr = np.array([rb.known_address(s) for s in states], np.int64)
    out = np.zeros((len(states), 3))
    for off in lay.values():
        _read_xyz(addr, off, out)
    return lay


_LAYOUT: dict | None = None  # offsets found by the first successful probe of this process


class RawStates:
    """Memory access to the ``State`` objects ``states`` (held here) at the probed offsets."""

    def __init__(self, states, off_pos: int, off_vel: int, off_angvel: int):
        self.states = list(states)
        self.addr = np.array([rb.known_address(s) for s in self.states], np.int64)
        self.off_pos, self.off_vel, self.off_angvel = int(off_pos), int(off_vel), int(off_angvel)

    def read(self, row0, pos, vel, pos_ref) -> float:
        return float(_read(self.addr, self.off_pos, self.off_vel, row0, pos, vel, pos_ref))

    def kick(self, free, idx, force, row0, mass, dt) -> None:
        _kick(self.addr, self.off_vel, free, idx, force, row0, mass, dt)

    def scale(self, what: str, n_comp: int, factor: float) -> None:
        """``vel`` or ``angVel`` components 0..n_comp-1 of every body times ``factor``, in
        place (between steps: YADE idle)."""
        _scale(self.addr, self.off_vel if what == "vel" else self.off_angvel, n_comp, factor)

    def verify(self) -> str | None:
        """None if every body's position, velocity and angular velocity read from memory equal
        the API's."""
        n = len(self.states)
        raw = [np.zeros((n, 3)) for _ in range(3)]
        for off, out in zip((self.off_pos, self.off_vel, self.off_angvel), raw, strict=True):
            _read_xyz(self.addr, off, out)
        for k, s in enumerate(self.states):
            for name, r in zip(("pos", "vel", "angVel"), raw, strict=True):
                v = getattr(s, name)
                if tuple(r[k]) != (v[0], v[1], v[2]):
                    return f"raw state reads disagree with the API (body state {k}, {name})"
        return None


def bind(states) -> tuple[RawStates | None, str]:
    """(reader, "") or (None, why the API must be used)."""
    global _LAYOUT
    states = list(states)
    if not states:
        return None, "no bodies"
    why = rb.refusal(states)
    if why:
        return None, why
    try:
        for s in states:
            rb.known_address(s)
    except ValueError as exc:
        return None, str(exc)
    if _LAYOUT is None:
        lay, why = rb._in_child(_probe, states)
        if lay is None:
            return None, why
        _LAYOUT = lay
    reader = RawStates(states, _LAYOUT["pos"], _LAYOUT["vel"], _LAYOUT["angVel"])
    why = reader.verify()
    return (None, why) if why else (reader, "")
