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
- the bond's own CohFrictPhys ``cohesionBroken`` byte (a shear break sets it);
- with ``forces=True`` (the ESyS failure check of ``material.bond_model: esys_thesis``,
  :mod:`dem_kernels.bond_failure`): the phys's ``normalForce``, ``shearForce`` and
  ``moment_bending`` (Vector3r), ``normalAdhesion``, ``shearAdhesion``, ``kn`` and ``kr``
  (Real), and the geom's ``normal`` (Vector3r).

Refused outright (the recorder then uses the API, ``raw_reason`` says why): another
interpreter or platform, a debug CPython, a YADE version other than :data:`VALIDATED_YADE`
(the one the layout was validated on), and any wrapper that is not a Boost.Python instance.

The C++ object behind a Python wrapper is found through boost.python's instance layout
(``instance::objects`` -> ``pointer_holder`` -> ``shared_ptr`` -> pointer). Those two wrapper
offsets are probed too: YADE's ``repr`` of every Serializable names the C++ object's address
(``<CohFrictPhys instance at 0x...>``), an independent known value; the probe looks for the
holder pointer among the words of the Python object that point back into it, and for the
address among the words of that holder (it reads nothing outside the wrapper's own memory).
The field offsets are found at bind time: the geom/phys pointers by matching the pointer
values of the interaction's own ``geom``/``phys`` wrappers, ``cohesionBroken`` by setting it on
one bond from Python and back (the one byte that changes), every other field by writing a
sentinel value through the API and finding its bytes (then restoring the old value). Then every
bond is read both ways and must agree. The first probe of a process runs in a forked child
(:func:`_in_child`): a crash there (a layout unlike the expected one can make a read fault)
kills only the child, and the recorder takes the API path with the signal in ``raw_reason``;
later binds reuse the child's offsets and only re-check them against the API. Anything
unexpected makes :func:`bind` return ``None`` with the reason. Memory safety: the recorder
holds a Python reference (a ``shared_ptr``) to every Interaction and phys object whose address
is read, for as long as the address is used; all reads happen between steps (YADE idle).
"""

from __future__ import annotations

import ctypes
import json
import os
import platform
import re
import select
import signal
import struct
import sys
import time
from operator import attrgetter

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

from dem_kernels.bond_failure import esys_breaks

# the YADE version whose object layout the raw reads were validated on (issue 11 item 6)
VALIDATED_YADE = "2023.02a"
_SCAN_INTERACTION = 512  # bytes searched for the geom/phys pointers in an Interaction
_SCAN_PHYS = 512  # bytes compared before/after toggling cohesionBroken / writing a sentinel
_SCAN_GEOM = 512
_CHILD_CPU_S = 300.0  # CPU seconds the child's probe may use (~1-5 s for 50k bonds)
_CHILD_WALL_S = 3600.0
_REBIND_FIELDS = 2048  # bonds whose loads a later bind cross-checks with the API
# Vector3r / Real fields of the ESyS check (phys, then the geom's normal), in the kernel's order
PHYS_VECTORS = ("normalForce", "shearForce", "moment_bending")
PHYS_REALS = ("normalAdhesion", "shearAdhesion", "kn", "kr")
GEOM_VECTORS = ("normal",)

# offsets found by the first successful probe of this process (then only re-checked)
_LAYOUT: dict | None = None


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


@intrinsic
def _load_f64(typingctx, addr):
    """The double at integer address ``addr``."""
    from llvmlite import ir

    def codegen(context, builder, sig, args):
        return builder.load(builder.inttoptr(args[0], ir.DoubleType().as_pointer()))

    return types.float64(types.int64), codegen


@njit(cache=True)
def _gone(inter_addr, phys_addr, off_geom, off_phys, off_coh, out):
    """Indices k of bonds that are no longer intact: interaction address 0 (no interaction),
    geom pointer null (not real), phys pointer not the bond's phys (null: not real; another:
    remade after a break), or the bond's cohesionBroken set; retired bonds (address -1) are
    skipped. Writes them to ``out[:n]``, returns n. No allocation; only the held objects are
    dereferenced."""
    n = 0
    for k in range(inter_addr.shape[0]):
        a = inter_addr[k]
        if a == -1:  # retired: already recorded (its objects may be gone)
            continue
        if (a == 0 or _load_u64(a + off_geom) == 0
                or _load_u64(a + off_phys) != phys_addr[k]
                or _load_u8(phys_addr[k] + off_coh) != 0):
            out[n] = k
            n += 1
    return n


@njit(cache=True)
def _vec_dot(a, b):
    return _load_f64(a) * _load_f64(b) + _load_f64(a + 8) * _load_f64(b + 8) \
        + _load_f64(a + 16) * _load_f64(b + 16)


@njit(cache=True)
def _vec_norm(a):
    return np.sqrt(_vec_dot(a, a))


@njit(cache=True)
def _scan_esys(inter_addr, phys_addr, off_geom, off_phys, off_coh, fo, bend_factor, out, fail):
    """As :func:`_gone` (indices to ``out``, count returned first), and, among the intact
    bonds, those failing ESyS's criterion (:func:`dem_kernels.bond_failure.esys_breaks`) on
    the loads YADE computed in the last step (indices to ``fail``, count returned second).
    M_b,max = bend_factor sqrt(kr / kn) F_n,max (:func:`yade_scripts.bonds.esys_bending_strength`).
    Interaction address -1: a bond already recorded (skipped). The geom's normal (the sign of
    the normal force, another object in memory) is read only for a bond that could fail with
    either sign: |Fn| / Fn_max + Mb / Mb_max + Fs / Fs_max > 1 (the criterion's value with a
    tensile Fn; any other bond cannot fail)."""
    n = 0
    m = 0
    for k in range(inter_addr.shape[0]):
        a = inter_addr[k]
        if a == -1:
            continue
        p = phys_addr[k]
        if (a == 0 or _load_u64(a + off_geom) == 0 or _load_u64(a + off_phys) != p
                or _load_u8(p + off_coh) != 0):
            out[n] = k
            n += 1
            continue
        fn_max = _load_f64(p + fo[3])
        fs_max = _load_f64(p + fo[4])
        kn = _load_f64(p + fo[5])
        mb_max = bend_factor * np.sqrt(_load_f64(p + fo[6]) / kn) * fn_max if kn > 0.0 else 0.0
        fs = _vec_norm(p + fo[1])
        mb = _vec_norm(p + fo[2])
        if fn_max > 0.0 and fs_max > 0.0 and mb_max > 0.0:
            if _vec_norm(p + fo[0]) / fn_max + mb / mb_max + fs / fs_max <= 1.0:
                continue  # cannot fail, whatever the sign of Fn
        g = np.int64(_load_u64(a + off_geom))
        fn_t = -_vec_dot(p + fo[0], g + fo[7])  # YADE: normalForce = Fn normal, Fn > 0 pushes
        if esys_breaks(fn_t, fs, mb, fn_max, fs_max, mb_max):
            fail[m] = k
            m += 1
    return n, m


N_FIELDS = 16  # normalForce, shearForce, moment_bending (3 each), 4 Reals, geom normal (3)


@njit(cache=True)
def _read_fields(inter_addr, phys_addr, off_geom, fo, out):
    """Rows of the :data:`N_FIELDS` doubles the ESyS check reads, per bond whose interaction
    is real (else NaN), in the order of :data:`PHYS_VECTORS`, :data:`PHYS_REALS`,
    :data:`GEOM_VECTORS`: for the exact cross-check against the API."""
    for k in range(inter_addr.shape[0]):
        a = inter_addr[k]
        if a <= 0 or _load_u64(a + off_geom) == 0:
            for j in range(N_FIELDS):
                out[k, j] = np.nan
            continue
        p = phys_addr[k]
        g = np.int64(_load_u64(a + off_geom))
        for v in range(3):
            for c in range(3):
                out[k, 3 * v + c] = _load_f64(p + fo[v] + 8 * c)
        for r in range(4):
            out[k, 9 + r] = _load_f64(p + fo[3 + r])
        for c in range(3):
            out[k, 13 + c] = _load_f64(g + fo[7] + 8 * c)


def yade_version() -> str | None:
    """The running YADE's version (``yade.config.version``), None if YADE is not loaded."""
    yade = sys.modules.get("yade")
    if yade is None:
        return None
    cfg = getattr(yade, "config", None)
    return str(getattr(cfg, "version", None) or getattr(yade, "version", None) or "") or None


def _boost_instance(cls) -> bool:
    """``cls`` is a Boost.Python extension class: its metaclass is Boost.Python.class and its
    MRO holds Boost.Python.instance."""
    meta = type(cls)
    return (meta.__module__ == "Boost.Python" and meta.__name__ == "class"
            and any(c.__module__ == "Boost.Python" and c.__name__ == "instance"
                    for c in cls.__mro__))


def refusal(objs) -> str | None:
    """Why the raw reads must not be used for wrappers ``objs`` here, or None."""
    if sys.implementation.name != "cpython" or platform.machine() not in ("x86_64", "AMD64"):
        return (f"raw reads need CPython on x86-64 (have {sys.implementation.name}, "
                f"{platform.machine()})")
    if hasattr(sys, "gettotalrefcount"):
        return "raw reads need a non-debug CPython build"
    have = yade_version()
    if have != VALIDATED_YADE:
        return f"YADE {have}: raw reads are validated on YADE {VALIDATED_YADE} only"
    bad = sorted({f"{c.__module__}.{c.__name__}" for c in {type(o) for o in objs}
                  if not _boost_instance(c)})
    if bad:
        return f"not Boost.Python instances: {bad[:3]}"
    return None


_REPR_ADDRESS = re.compile(r" instance at (0x[0-9a-fA-F]+)>$")


def known_address(obj) -> int:
    """The C++ address YADE's repr names (``<Class instance at 0x...>``); ValueError if none."""
    m = _REPR_ADDRESS.search(repr(obj))
    if not m:
        raise ValueError(f"{type(obj).__name__}'s repr names no address")
    return int(m.group(1), 16)


def _u64(addr: int) -> int:
    return ctypes.c_uint64.from_address(addr).value


def _probe_wrapper(objs) -> tuple[int, int]:
    """(offset of ``instance::objects`` in the wrapper, offset of the held pointer in the
    holder), the same for every wrapper in ``objs`` and giving each one's known address. Reads
    only the words of each Python object (the holder of YADE's shared_ptr wrappers lives in the
    instance's own storage; a holder elsewhere is not followed)."""
    found = None
    for obj in objs:
        base, size = id(obj), obj.__sizeof__()
        target = known_address(obj)
        pairs = set()
        for o1 in range(16, size - 7, 8):
            holder = _u64(base + o1)
            if not base <= holder < base + size - 7:
                continue  # the objects pointer points into the instance itself
            for o2 in range(0, base + size - 7 - holder, 8):
                if _u64(holder + o2) == target:
                    pairs.add((o1, o2))
        found = pairs if found is None else found & pairs
    if not found or len(found) != 1:
        raise ValueError(f"wrapper offsets {sorted(found or ())} (need exactly one pair)")
    return found.pop()


def address(obj) -> int:
    """Address of the C++ object held by a boost.python wrapper (YADE's shared_ptr holders),
    through the probed wrapper offsets (:func:`bind` probes them first)."""
    if _LAYOUT is None:
        raise ValueError("wrapper layout not probed yet")
    holder = _u64(id(obj) + _LAYOUT["objects"])
    if not holder:
        raise ValueError(f"{type(obj).__name__} wrapper holds no C++ object")
    return _u64(holder + _LAYOUT["holder_ptr"])


def _words(addr: int, nbytes: int) -> np.ndarray:
    return np.frombuffer(ctypes.string_at(addr, nbytes), np.uint64)


def _extent(addr: int, window: int) -> int:
    """Bytes of the heap block at ``addr`` that a probe may compare (``window`` at most): YADE
    allocates its objects with plain ``new``, so glibc's ``malloc_usable_size`` bounds the
    object (CohFrictPhys: 248 of the 512-byte window). The bytes past the block belong to its
    heap neighbour, which changes whenever something is allocated or freed there (seen on CI:
    "cohesionBroken not restored" from bytes 256-340 of the window). Off glibc, or when the
    answer is not a plausible block size, the whole window (a probe that then sees its
    neighbour change fails, and the recorder takes the API path). Called only from the probe,
    which runs in a forked child (:func:`_in_child`)."""
    if platform.libc_ver()[0] != "glibc":
        return window
    libc = ctypes.CDLL(None)
    fn = libc.malloc_usable_size
    fn.restype, fn.argtypes = ctypes.c_size_t, [ctypes.c_void_p]
    n = int(fn(ctypes.c_void_p(addr)))
    return n if 64 <= n <= window and n % 8 == 0 else window


def _snapshots(n: int, nbytes: int) -> list[tuple[np.ndarray, int]]:
    """``n`` byte buffers (with their data addresses) allocated before a probe reads memory:
    a probe's window reaches past the object into the heap, and a read that allocates
    (``string_at``, a copy) can land its own buffer right there and change what the next
    read sees (seen once on CI: "cohesionBroken not restored")."""
    bufs = [np.zeros(nbytes, np.uint8) for _ in range(n)]
    return [(b, b.ctypes.data) for b in bufs]


def _read_into(addr: int, snap: tuple[np.ndarray, int]) -> np.ndarray:
    """Copy ``len(buffer)`` bytes at ``addr`` into a buffer of :func:`_snapshots` (no
    allocation)."""
    buf, ptr = snap
    ctypes.memmove(ptr, addr, buf.nbytes)
    return buf


class RawBondReader:
    """Addresses and field offsets for a list of bonds (held Interaction and phys wrappers, in
    the recorder's order); :meth:`gone` gives the indices of the bonds broken so far,
    :meth:`scan` (``forces``) also those failing the ESyS criterion."""

    def __init__(self, inter_addr, phys_addr, off_geom, off_phys, off_coh, forces=None,
                 bend_factor: float = 0.0):
        self.inter_addr = np.asarray(inter_addr, np.int64)
        self.phys_addr = np.asarray(phys_addr, np.int64)
        self.offsets = (int(off_geom), int(off_phys), int(off_coh))
        self.force_offsets = None if forces is None else np.asarray(forces, np.int64)
        self.bend_factor = float(bend_factor)
        self._out = np.zeros(len(self.inter_addr), np.int64)
        self._fail = np.zeros(len(self.inter_addr), np.int64)
        self.n_retired = 0

    def __len__(self) -> int:
        return len(self.inter_addr)

    def gone(self) -> np.ndarray:
        """Indices (into the bond list) of bonds no longer intact (retired ones aside); a view,
        valid until the next call."""
        n = _gone(self.inter_addr, self.phys_addr, *self.offsets, self._out)
        return self._out[:n]

    def retire(self, ks) -> None:
        """Stop reading the bonds ``ks`` (recorded as broken; the caller keeps its list
        aligned until it compacts both with :meth:`keep`)."""
        self.inter_addr[ks] = -1
        self.n_retired += len(ks)

    def scan(self) -> tuple[np.ndarray, np.ndarray]:
        """(gone, failing): as :meth:`gone`, and the intact bonds whose loads fail the ESyS
        criterion (views, valid until the next call). Needs the force offsets."""
        n, m = _scan_esys(self.inter_addr, self.phys_addr, *self.offsets, self.force_offsets,
                          self.bend_factor, self._out, self._fail)
        return self._out[:n], self._fail[:m]

    def fields(self) -> np.ndarray:
        """(n, :data:`N_FIELDS`) the doubles the ESyS check reads (NaN where not real)."""
        out = np.empty((len(self.inter_addr), N_FIELDS))
        _read_fields(self.inter_addr, self.phys_addr, self.offsets[0], self.force_offsets, out)
        return out

    def reorder(self, order: np.ndarray) -> None:
        """Put the bonds in ``order`` (the recorder reorders its references alike)."""
        self.inter_addr = self.inter_addr[order]
        self.phys_addr = self.phys_addr[order]

    def keep(self, mask: np.ndarray) -> None:
        """Drop the bonds where ``mask`` is false (the recorder drops their references too)."""
        self.inter_addr = self.inter_addr[mask]
        self.phys_addr = self.phys_addr[mask]
        self._out = self._out[: len(self.inter_addr)]
        self._fail = self._fail[: len(self.inter_addr)]
        self.n_retired = int((self.inter_addr == -1).sum())


def _interaction_offsets(inters) -> tuple[int, int]:
    """Byte offsets of the geom and phys shared pointers inside a real Interaction: the word
    offsets where each interaction holds its own geom (phys) pointer, intersected over the
    probes. (The window read is larger than the object, so one interaction alone may show the
    value again in the memory after it: seen in the quick bonded_compression scene, which
    then fell back to the API path until the offsets were intersected.)"""
    geom = phys = None
    for inter in inters:
        a = address(inter)
        words = _words(a, _extent(a, _SCAN_INTERACTION))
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
    s_before, s_after, s_restored = _snapshots(3, _extent(a, _SCAN_PHYS))
    before = _read_into(a, s_before)
    phys.cohesionBroken = True
    try:
        after = _read_into(a, s_after)
    finally:
        phys.cohesionBroken = False
    restored = _read_into(a, s_restored)
    diff = np.flatnonzero(before != after)
    if len(diff) != 1 or before[diff[0]] != 0 or after[diff[0]] != 1:
        raise ValueError(f"cohesionBroken toggle changed {len(diff)} bytes")
    if not np.array_equal(restored, before):
        moved = np.flatnonzero(restored != before)
        raise ValueError(f"cohesionBroken not restored (bytes {moved[:8].tolist()} of "
                         f"{len(moved)} differ; toggled byte {int(diff[0]) if len(diff) else -1})")
    return int(diff[0])


def _agreed_cohesion_offset(probes) -> int:
    """:func:`_cohesion_offset` three times over the probe bonds (repeating them when there
    are fewer): every probe that passes must give the same offset, and one failing probe (its
    window's heap neighbour changed) does not sink the raw path while another passes."""
    found, errors = set(), []
    for phys in (list(probes) * 3)[:3]:
        try:
            found.add(_cohesion_offset(phys))
        except ValueError as exc:
            errors.append(str(exc))
    if len(found) != 1:
        raise ValueError(f"cohesionBroken offsets {sorted(found)} ({'; '.join(errors)})")
    return found.pop()


def _field_offset(obj, name: str, vector: bool, window: int, salt: int) -> int:
    """Byte offset of the Real (or Vector3r) attribute ``name`` in ``obj``'s C++ object: a
    sentinel written through the API must appear at exactly one place, and only those bytes
    may change; the old value is written back and must restore the bytes exactly."""
    a = address(obj)
    old = getattr(obj, name)
    old = tuple(old) if vector else float(old)  # a Vector3r attribute reads as a live view
    vals = [1.0e-7 * (1 + salt) * (1.0 + 0.123456789 * j) + 0.987654321 for j in range(3)]
    sentinel = tuple(vals) if vector else vals[0]
    pattern = struct.pack("<3d", *vals) if vector else struct.pack("<d", vals[0])
    s_before, s_after, s_restored = _snapshots(3, _extent(a, window))
    before = _read_into(a, s_before)
    setattr(obj, name, sentinel)
    try:
        after = _read_into(a, s_after)
    finally:
        setattr(obj, name, old)
    restored = _read_into(a, s_restored)  # before anything below allocates
    raw = after.tobytes()
    hits = [m.start() for m in re.finditer(re.escape(pattern), raw)]
    diff = np.flatnonzero(before != after)
    if len(hits) != 1 or hits[0] % 8 or (len(diff) and (diff.min() < hits[0] or
                                                          diff.max() >= hits[0] + len(pattern))):
        raise ValueError(f"{type(obj).__name__}.{name}: sentinel found at {hits[:3]}, "
                         f"{len(diff)} bytes changed")
    if not np.array_equal(restored, before):
        raise ValueError(f"{type(obj).__name__}.{name} not restored")
    return hits[0]


def _force_offsets(phys_probes, geom_probes) -> list[int]:
    """Offsets of :data:`PHYS_VECTORS`, :data:`PHYS_REALS` (phys) and :data:`GEOM_VECTORS`
    (geom), equal over every probe object."""
    out = []
    for objs, names, vec, window in ((phys_probes, PHYS_VECTORS, True, _SCAN_PHYS),
                                     (phys_probes, PHYS_REALS, False, _SCAN_PHYS),
                                     (geom_probes, GEOM_VECTORS, True, _SCAN_GEOM)):
        for name in names:
            offs = {_field_offset(o, name, vec, window, k) for k, o in enumerate(objs)}
            if len(offs) != 1:
                raise ValueError(f"{name} at different offsets {sorted(offs)}")
            out.append(offs.pop())
    return out


def _probe_layout(refs: list, phys: list, probes: list, forces: bool) -> dict:
    """Every offset the raw reads use, from the bonds ``probes`` (indices of intact bonds).
    Leaves no value changed. (Runs in a forked child the first time: :func:`_in_child`.)"""
    global _LAYOUT
    objs = [o for k in probes for o in (refs[k], phys[k], refs[k].geom)]
    o1, o2 = _probe_wrapper(objs)
    _LAYOUT = {"objects": o1, "holder_ptr": o2}  # address() works from here on
    lay = dict(_LAYOUT)
    lay["geom"], lay["phys"] = _interaction_offsets([refs[k] for k in probes])
    lay["coh"] = _agreed_cohesion_offset([phys[k] for k in probes[:3]])
    if forces:
        pr = probes[:4]
        lay["forces"] = _force_offsets([phys[k] for k in pr], [refs[k].geom for k in pr])
    return lay


def _signal_name(sig: int) -> str:
    try:
        return signal.Signals(sig).name
    except ValueError:
        return f"signal {sig}"


def _cpu_seconds(pid: int) -> float:
    """CPU time (user + system) used so far by process ``pid`` (Linux /proc), 0 if unknown."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return 0.0


def _in_child(fn, *args, cpu_limit: float = _CHILD_CPU_S,
              wall_limit: float = _CHILD_WALL_S) -> tuple[dict | None, str]:
    """``fn(*args)`` (a JSON-able dict) computed in a forked copy of this process: (result,
    "") or (None, why) if the child crashed, failed or hung (then it is killed). The parent's
    memory is never read by the child's mistakes, nor written by its probes. "Hung" is judged
    by the child's CPU time (``cpu_limit``; a shared machine can starve a healthy child of
    wall time: a 20k-disc probe was seen to take > 120 s of wall time on a loaded machine),
    with a last-resort wall-time limit."""
    rfd, wfd = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:  # child: no Python-level exit (atexit, buffered files of the parent)
        code = 0
        try:
            os.close(rfd)
            try:
                payload = {"ok": fn(*args)}
            except (ValueError, TypeError, AttributeError, OverflowError) as exc:
                payload = {"error": str(exc)}
            os.write(wfd, json.dumps(payload).encode())
        except BaseException:  # noqa: BLE001 - anything else: report by the exit code
            code = 3
        finally:
            os._exit(code)
    os.close(wfd)
    chunks, t0 = [], time.monotonic()
    try:
        while True:
            cpu, wall = _cpu_seconds(pid), time.monotonic() - t0
            if cpu > cpu_limit or wall > wall_limit:
                os.kill(pid, signal.SIGKILL)  # our own child, by its id
                os.waitpid(pid, 0)
                return None, (f"layout probe in a child process hung ({cpu:.0f} s CPU, "
                              f"{wall:.0f} s wall)")
            if not select.select([rfd], [], [], 1.0)[0]:
                continue
            chunk = os.read(rfd, 65536)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(rfd)
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        return None, ("layout probe crashed in a child process "
                      f"({_signal_name(os.WTERMSIG(status))})")
    if os.WEXITSTATUS(status) != 0 or not chunks:
        return None, f"layout probe in a child process failed (exit {os.WEXITSTATUS(status)})"
    payload = json.loads(b"".join(chunks))
    if "error" in payload:
        return None, f"layout probe failed: {payload['error']}"
    return payload["ok"], ""


def _child_probe(refs, phys, probes, forces, real, bend_factor):
    """The child's part of the first bind: probe, then read every bond once from memory with
    every kernel the recorder will use (so the parent's identical reads are known not to
    fault; the parent then cross-checks them with the API itself)."""
    lay = _probe_layout(refs, phys, probes, forces)
    realset = set(real)
    reader = RawBondReader([address(r) if k in realset else 0 for k, r in enumerate(refs)],
                           [address(p) if k in realset else 0 for k, p in enumerate(phys)],
                           lay["geom"], lay["phys"], lay["coh"],
                           lay.get("forces") if forces else None, bend_factor)
    reader.gone()
    if forces:
        reader.scan()
        reader.fields()
    return lay


def _reader(refs, phys, lay, real, forces, bend_factor):
    """A reader on layout ``lay``, checked: (reader, "") or (None, why)."""
    realset = set(real)
    inter_addr = [address(r) if k in realset else 0 for k, r in enumerate(refs)]
    phys_addr = [address(p) if k in realset else 0 for k, p in enumerate(phys)]
    for k in real[:: max(1, len(real) // 16)][:16]:  # the interaction really holds this phys
        if _words(inter_addr[k] + lay["phys"], 8)[0] != phys_addr[k]:
            return None, "an interaction's phys pointer is not its bond's phys object"
    for k in real[:: max(1, len(real) // 16)][:16]:  # the wrappers' known addresses
        if inter_addr[k] != known_address(refs[k]) or phys_addr[k] != known_address(phys[k]):
            return None, "a wrapper's address is not the one YADE's repr names"
    reader = RawBondReader(inter_addr, phys_addr, lay["geom"], lay["phys"], lay["coh"],
                           lay.get("forces") if forces else None, bend_factor)
    # every bond's loads at the process's first bind with them, a sample later (rebinds after
    # each checkpoint reload: 2 s per 50k bonds through the API)
    full = forces and not lay.get("fields_verified")
    why = verify(reader, refs, phys, None if full else _REBIND_FIELDS)
    if why is None and full:
        lay["fields_verified"] = True
    return (reader, "") if why is None else (None, why)


def bind(refs: list, phys: list, forces: bool = False, bend_factor: float = 0.0,
         child: bool = True) -> tuple[RawBondReader | None, str]:
    """A reader for the bonds (Interaction wrappers ``refs``, their CohFrictPhys ``phys``, both
    held by the caller), or ``(None, reason)`` if the raw path cannot be trusted here.
    ``forces``: also read the loads and strengths for the ESyS check (``bend_factor``: see
    :func:`_scan_esys`). The first probe of the process runs in a forked child (``child``);
    every bond is read both ways (memory and API) before the reader is returned."""
    global _LAYOUT
    if not refs:
        return None, "no bonds"
    try:
        # bonds already gone (no interaction, or not real) get address 0: gone at once
        real = [k for k, r in enumerate(refs) if getattr(r, "isReal", False)]
        why = refusal([refs[k] for k in real] + [phys[k] for k in real]
                      + [refs[k].geom for k in real[:16]])
        if why:
            return None, why
        kinds = {type(phys[k]).__name__ for k in real}
        if kinds - {"CohFrictPhys"}:
            return None, f"raw reads know CohFrictPhys bonds only (have {sorted(kinds)})"
        intact = [k for k in real if not phys[k].cohesionBroken]
        if not intact:
            return None, "no intact bond to probe the layout"
        probes = intact[:: max(1, len(intact) // 16)][:16]
        lay = _LAYOUT
        if lay is None or "coh" not in lay or (forces and "forces" not in lay):
            # not probed yet in this process (or not the loads): probe, in a child first
            if child:
                lay, why = _in_child(_child_probe, refs, phys, probes, forces, real,
                                     bend_factor)
                if lay is None:
                    return None, why
                _LAYOUT = lay
            else:
                _LAYOUT = lay = _probe_layout(refs, phys, probes, forces)
        return _reader(refs, phys, lay, real, forces, bend_factor)
    except (ValueError, TypeError, AttributeError, OverflowError) as exc:
        return None, f"layout probe failed: {exc}"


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


def api_fields(refs: list, phys: list, idx=None) -> np.ndarray:
    """(n, :data:`N_FIELDS`) the same doubles as :meth:`RawBondReader.fields`, through the API
    (NaN where not real), for the bonds ``idx`` (default all)."""
    idx = range(len(refs)) if idx is None else idx
    out = np.full((len(idx), N_FIELDS), np.nan)
    for j, k in enumerate(idx):
        r, p = refs[k], phys[k]
        if not r.isReal:
            continue
        g = r.geom
        row = [c for name in PHYS_VECTORS for c in getattr(p, name)]
        row += [getattr(p, name) for name in PHYS_REALS]
        row += [c for name in GEOM_VECTORS for c in getattr(g, name)]
        out[j] = row
    return out


def loads(fields: np.ndarray) -> tuple[np.ndarray, ...]:
    """(fn_t, fs, mb, fn_max, fs_max, kn, kr) from :func:`api_fields`-style rows, computed as
    the raw kernel computes them (fn_t = -normalForce . normal: YADE's normalForce is
    Fn normal with Fn > 0 in compression)."""
    f = np.asarray(fields, float)
    fn_t = -(f[:, 0] * f[:, 13] + f[:, 1] * f[:, 14] + f[:, 2] * f[:, 15])
    fs = np.sqrt(f[:, 3] ** 2 + f[:, 4] ** 2 + f[:, 5] ** 2)
    mb = np.sqrt(f[:, 6] ** 2 + f[:, 7] ** 2 + f[:, 8] ** 2)
    return fn_t, fs, mb, f[:, 9], f[:, 10], f[:, 11], f[:, 12]


def verify(reader: RawBondReader, refs: list, phys: list, sample: int | None = None,
           start: int = 0) -> str | None:
    """None if the raw reads equal the API's for every bond, else the disagreement. (The
    whole list is read through the API for real-ness and cohesionBroken; the few bonds the
    raw scan alone calls broken must have had their phys remade. With force offsets, the
    loads and strengths of the intact bonds must be the same doubles both ways: of every one,
    or of ``sample`` of them, every len/sample-th from ``start``: the API reads ~40 us per
    bond, 2 s for 50k bonds.) The reader must hold no retired bond."""
    if reader.n_retired:
        return "verify needs a compacted reader"
    raw, api = reader.gone().copy(), api_gone(refs, phys)
    missed = np.setdiff1d(api, raw)
    extra = [int(k) for k in np.setdiff1d(raw, api)
             if not api_broken(refs[k], phys[k], int(reader.phys_addr[k]))]
    if len(reader) != len(refs) or len(missed) or extra:
        return (f"raw and API bond states disagree ({len(raw)} vs {len(api)} broken; raw only "
                f"{extra[:3]}, API only {missed[:3].tolist()})")
    if reader.force_offsets is not None:
        intact = np.setdiff1d(np.arange(len(refs)), raw)
        if sample is not None and len(intact) > sample:
            step = len(intact) // sample
            intact = intact[(start % step)::step][:sample]
        mem = reader.fields()[intact]
        ref = api_fields(refs, phys, intact)
        bad = np.flatnonzero(~((mem == ref) | (np.isnan(mem) & np.isnan(ref))).all(axis=1))
        if len(bad):
            k = int(intact[bad[0]])
            return (f"raw and API bond loads disagree on {len(bad)} bonds (bond {k}: "
                    f"{mem[bad[0]].tolist()} vs {ref[bad[0]].tolist()})")
    return None
