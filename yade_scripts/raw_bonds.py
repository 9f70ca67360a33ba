"""Exact per-step bond-state reads straight from YADE's objects in memory (numba).

Why: finding the bonds broken in a step through YADE's Python API costs ~0.1 us per bond for
``Interaction.isReal`` and ~0.2 us for ``CohFrictPhys.cohesionBroken`` (boost.python calls:
12 ms per step for 51k bonds, +80 % of a 20k-disc step), so the recorder used to scan only when
a cheap C++ trigger fired (``countReal``, plastic dissipation; at most ``events_every`` steps
late for shear breaks beyond a budget). Reading the same three fields from the objects' memory
in a numba loop costs ~0.4-0.5 ms per step for 51k bonds (sorted by address), less than
``countReal()`` alone, and finds every break in the step it happened
(``benchmarks/dem/overhead.py``, ``docs/benchmarks/dem.md``).

What is read, per bond (YADE 2023.02a, Debian, x86-64; the layout is discovered and checked,
never assumed):
- the Interaction's ``geom`` and ``phys`` shared pointers: both non-null <=> ``isReal``
  (a tensile break resets both: ``InteractionContainer::requestErase``), and ``phys`` must still
  be the bond's own object (a pair that broke in tension and touched again later has a new,
  cohesionless phys: through the API that bond looks intact to a scan that comes later);
- the bond's own CohFrictPhys ``cohesionBroken`` byte (a shear break sets it).

The C++ object behind a Python wrapper is found through boost.python's instance layout
(``instance::objects`` -> ``pointer_holder`` -> ``shared_ptr`` -> pointer). The field offsets
are found at bind time: the geom/phys pointers by matching the pointer values of the
interaction's own ``geom``/``phys`` wrappers, ``cohesionBroken`` by setting it on one bond
from Python and back (the one byte that changes). Then every bond is read both ways and must
agree. Anything unexpected (another interpreter or platform, a layout that does not match,
a disagreement) makes :func:`bind` return ``None`` with the reason, and the recorder falls back
to the API path. Memory safety: the recorder holds a Python reference (a ``shared_ptr``) to
every Interaction and phys object whose address is read, for as long as the address is used;
all reads happen between steps (YADE idle).
"""

from __future__ import annotations

import ctypes
import platform
import sys
from operator import attrgetter

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

# CPython 3.x, non-debug build: PyObject_VAR_HEAD (refcount, type, size) + dict + weakrefs,
# then boost::python::objects::instance::objects (the first instance_holder)
_OBJECTS_OFFSET = 40
# pointer_holder<shared_ptr<T>, T>: vtable pointer, instance_holder::m_next, then shared_ptr px
_HOLDER_PTR_OFFSET = 16
_SCAN_INTERACTION = 512  # bytes searched for the geom/phys pointers in an Interaction
_SCAN_PHYS = 512  # bytes compared before/after toggling cohesionBroken


@intrinsic
def _load_u64(typingctx, addr):
    """The 8-byte word at integer address ``addr``."""
    from llvmlite import ir

    def codegen(context, builder, sig, args):
        return builder.load(builder.inttoptr(args[0], ir.IntType(64).as_pointer()))

    return types.uint64(types.int64), codegen


@intrinsic
def _load_u8(typingctx, addr):
    """The byte at integer address ``addr``."""
    from llvmlite import ir

    def codegen(context, builder, sig, args):
        return builder.load(builder.inttoptr(args[0], ir.IntType(8).as_pointer()))

    return types.uint8(types.int64), codegen


@njit(cache=True)
def _gone(inter_addr, phys_addr, off_geom, off_phys, off_coh, out):
    """Indices k of bonds that are no longer intact: interaction address 0 (no interaction),
    geom pointer null (not real), phys pointer not the bond's phys (null: not real; another:
    remade after a break), or the bond's cohesionBroken set. Writes them to ``out[:n]``,
    returns n. No allocation; only the held objects are dereferenced."""
    n = 0
    for k in range(inter_addr.shape[0]):
        a = inter_addr[k]
        if (a == 0 or _load_u64(a + off_geom) == 0
                or _load_u64(a + off_phys) != phys_addr[k]
                or _load_u8(phys_addr[k] + off_coh) != 0):
            out[n] = k
            n += 1
    return n


def address(obj) -> int:
    """Address of the C++ object held by a boost.python wrapper (YADE's shared_ptr holders)."""
    holder = ctypes.c_uint64.from_address(id(obj) + _OBJECTS_OFFSET).value
    if not holder:
        raise ValueError(f"{type(obj).__name__} wrapper holds no C++ object")
    return ctypes.c_uint64.from_address(holder + _HOLDER_PTR_OFFSET).value


def _words(addr: int, nbytes: int) -> np.ndarray:
    return np.frombuffer(ctypes.string_at(addr, nbytes), np.uint64)


def _bytes(addr: int, nbytes: int) -> np.ndarray:
    return np.frombuffer(ctypes.string_at(addr, nbytes), np.uint8).copy()


class RawBondReader:
    """Addresses and field offsets for a list of bonds (held Interaction and phys wrappers, in
    the recorder's order); :meth:`gone` gives the indices of the bonds broken so far."""

    def __init__(self, inter_addr, phys_addr, off_geom, off_phys, off_coh):
        self.inter_addr = np.asarray(inter_addr, np.int64)
        self.phys_addr = np.asarray(phys_addr, np.int64)
        self.offsets = (int(off_geom), int(off_phys), int(off_coh))
        self._out = np.zeros(len(self.inter_addr), np.int64)

    def __len__(self) -> int:
        return len(self.inter_addr)

    def gone(self) -> np.ndarray:
        """Indices (into the bond list) of bonds no longer intact; a view, valid until the
        next call."""
        n = _gone(self.inter_addr, self.phys_addr, *self.offsets, self._out)
        return self._out[:n]

    def keep(self, mask: np.ndarray) -> None:
        """Drop the bonds where ``mask`` is false (the recorder drops their references too)."""
        self.inter_addr = self.inter_addr[mask]
        self.phys_addr = self.phys_addr[mask]
        self._out = self._out[: len(self.inter_addr)]


def _interaction_offsets(inters) -> tuple[int, int]:
    """Byte offsets of the geom and phys shared pointers inside a real Interaction: the word
    offsets where each interaction holds its own geom (phys) pointer, intersected over the
    probes. (The window read is larger than the object, so one interaction alone may show the
    value again in the memory after it: seen in the quick bonded_compression scene, which
    then fell back to the API path until the offsets were intersected.)"""
    geom = phys = None
    for inter in inters:
        words = _words(address(inter), _SCAN_INTERACTION)
        g = set(np.flatnonzero(words == np.uint64(address(inter.geom))).tolist())
        p = set(np.flatnonzero(words == np.uint64(address(inter.phys))).tolist())
        geom, phys = (g, p) if geom is None else (geom & g, phys & p)
    if geom is None or len(geom) != 1 or len(phys) != 1:
        raise ValueError(f"geom/phys pointers at {sorted(geom or ())}/{sorted(phys or ())} "
                         "words in every probed Interaction (need exactly one each)")
    return 8 * geom.pop(), 8 * phys.pop()


def _cohesion_offset(phys) -> int:
    """Byte offset of ``cohesionBroken`` in a CohFrictPhys whose bond is intact: set it from
    Python and back; exactly one byte may change, from 0 to 1."""
    if phys.cohesionBroken:
        raise ValueError("the probe bond is already broken")
    a = address(phys)
    before = _bytes(a, _SCAN_PHYS)
    phys.cohesionBroken = True
    try:
        after = _bytes(a, _SCAN_PHYS)
    finally:
        phys.cohesionBroken = False
    diff = np.flatnonzero(before != after)
    if len(diff) != 1 or before[diff[0]] != 0 or after[diff[0]] != 1:
        raise ValueError(f"cohesionBroken toggle changed {len(diff)} bytes")
    if not np.array_equal(_bytes(a, _SCAN_PHYS), before):
        raise ValueError("cohesionBroken not restored")
    return int(diff[0])


def bind(refs: list, phys: list) -> tuple[RawBondReader | None, str]:
    """A reader for the bonds (Interaction wrappers ``refs``, their CohFrictPhys ``phys``, both
    held by the caller), or ``(None, reason)`` if the raw path cannot be trusted here. Every
    bond is read both ways (memory and API) before the reader is returned."""
    if sys.implementation.name != "cpython" or platform.machine() not in ("x86_64", "AMD64"):
        return None, f"raw reads need CPython on x86-64 (have {sys.implementation.name}, " \
                     f"{platform.machine()})"
    if hasattr(sys, "gettotalrefcount"):
        return None, "raw reads need a non-debug CPython build"
    if not refs:
        return None, "no bonds"
    try:
        # bonds already gone (no interaction, or not real) get address 0: gone at once
        real = [k for k, r in enumerate(refs) if getattr(r, "isReal", False)]
        kinds = {type(phys[k]).__name__ for k in real}
        if kinds - {"CohFrictPhys"}:
            return None, f"raw reads know CohFrictPhys bonds only (have {sorted(kinds)})"
        intact = [k for k in real if not phys[k].cohesionBroken]
        if not intact:
            return None, "no intact bond to probe the layout"
        probes = intact[:: max(1, len(intact) // 16)][:16]
        off_geom, off_phys = _interaction_offsets([refs[k] for k in probes])
        off_coh = _cohesion_offset(phys[intact[0]])
        realset = set(real)
        inter_addr = [address(r) if k in realset else 0 for k, r in enumerate(refs)]
        phys_addr = [address(p) if k in realset else 0 for k, p in enumerate(phys)]
        for k in probes:  # the interaction really holds this phys object
            if _words(inter_addr[k] + off_phys, 8)[0] != phys_addr[k]:
                return None, "an interaction's phys pointer is not its bond's phys object"
    except (ValueError, TypeError, AttributeError, OverflowError) as exc:
        return None, f"layout probe failed: {exc}"
    reader = RawBondReader(inter_addr, phys_addr, off_geom, off_phys, off_coh)
    why = verify(reader, refs, phys)
    return (reader, "") if why is None else (None, why)


IS_REAL = attrgetter("isReal")  # the API reads (also the recorder's API path)
COH_BROKEN = attrgetter("cohesionBroken")


def api_gone(refs: list, phys: list) -> np.ndarray:
    """Bonds no longer real or with cohesionBroken, through YADE's Python API (a bond whose
    pair was remade with a new phys is not among them: see :func:`api_broken`)."""
    ok = np.fromiter(map(IS_REAL, refs), bool, len(refs))
    ok &= ~np.fromiter(map(COH_BROKEN, phys), bool, len(refs))
    return np.flatnonzero(~ok)


def api_broken(ref, phys, phys_addr: int) -> bool:
    """The API's verdict on one bond, with the same three conditions as the raw scan."""
    return (not ref.isReal or phys.cohesionBroken
            or (ref.phys is not None and address(ref.phys) != phys_addr))


def verify(reader: RawBondReader, refs: list, phys: list) -> str | None:
    """None if the raw reads equal the API's for every bond, else the disagreement. (The
    whole list is read through the API for real-ness and cohesionBroken; the few bonds the
    raw scan alone calls broken must have had their phys remade.)"""
    raw, api = reader.gone().copy(), api_gone(refs, phys)
    missed = np.setdiff1d(api, raw)
    extra = [int(k) for k in np.setdiff1d(raw, api)
             if not api_broken(refs[k], phys[k], int(reader.phys_addr[k]))]
    if len(reader) != len(refs) or len(missed) or extra:
        return (f"raw and API bond states disagree ({len(raw)} vs {len(api)} broken; raw only "
                f"{extra[:3]}, API only {missed[:3].tolist()})")
    return None
