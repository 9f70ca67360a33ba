"""The scene catalogue: loading (config.yaml and its includes), validation, grid expansion and
spec resolution. Pure Python; used by the Snakefile, the rule scripts and the tests.

resolved spec = base  <-  presets[preset]  <-  variants[variant]   (deep merge, right wins)
plus ``scene``, ``variant``, ``preset``, ``family`` and the packing id. A scene may ``extend``
another scene of the catalogue: its ``base`` and ``presets`` are deep-merged onto the other's.
``material_from: <scene>`` puts that scene's base ``material`` block underneath this scene's
base (e.g. chapter 8's layer material is chapter 7's: a change of ch. 7's bond model follows).

Variants are written out (``variants``) or generated (``grids``): a grid is the product of its
axes, each axis one spec key (or several keys moving together) with a list of values, and its
``name`` template gives each point a readable, deterministic variant name, e.g.
``{name: "r{rate}.s{seed}", axes: {seed: {key: seed, values: [1, 2, 3]},
rate: {key: loading.strain_rate, values: [1.0e-4, 2.0e-4]}}}`` -> ``r1.0e-4.s1``,
``r2.0e-4.s1``, ``r1.0e-4.s2``, ... (the last axis varies fastest). A grid may be limited to
some presets (``presets``) and take other values per preset (``preset_values``).
``preset_variants`` (names or fnmatch patterns) selects what a preset's chapter rules read.
"""

from __future__ import annotations

import copy
import fnmatch
import itertools
import math
from pathlib import Path

import yaml
from jsonschema import Draft202012Validator

from scenes.registry import ConfigError, families, family

__all__ = ["ConfigError", "load_config", "validate_config", "resolve", "scene_variants",
           "preset_variants", "deep_merge", "packing_id", "format_value"]

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = Path(__file__).resolve().parent / "schemas" / "config.schema.yaml"
PRESETS = ("smoke", "quick", "paper")


# ---------------------------------------------------------------- loading


def load_config(path: Path | str = ROOT / "config.yaml") -> dict:
    """config.yaml with its ``include`` files merged in (what the Snakefile sees)."""
    path = Path(path)
    cfg = yaml.safe_load(path.read_text())
    return with_includes(cfg, path.parent)


def with_includes(config: dict, root: Path | str = ROOT) -> dict:
    """``config`` with the scenes of every file in ``config['include']`` (paths relative to
    ``root``) added; a scene already in ``config`` (e.g. from ``--configfile``) wins. A scene
    defined in two included files is an error."""
    scenes = dict(config.get("scenes") or {})
    seen: dict[str, str] = {}
    for inc in config.get("include", []):
        part = yaml.safe_load((Path(root) / inc).read_text()) or {}
        extra = set(part) - {"scenes"}
        if extra:
            raise ConfigError(f"include {inc}: only 'scenes' allowed at its top level, got "
                              f"{sorted(extra)}")
        for name, sc in (part.get("scenes") or {}).items():
            if name in seen:
                raise ConfigError(f"scenes.{name} defined in both {seen[name]} and {inc}")
            seen[name] = inc
            scenes.setdefault(name, sc)
    out = dict(config)
    out["scenes"] = scenes
    return out


# ---------------------------------------------------------------- grids


def format_value(v) -> str:
    """A value as it appears in a variant name: integers (and integral floats) as integers,
    small or large floats as ``1.0e-4`` (one mantissa decimal at least), others as written
    (``0.015``)."""
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if v.is_integer() and abs(v) < 1e6:
            return str(int(v))
        if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e6):
            e = math.floor(math.log10(abs(v)))
            m = round(v / 10.0**e, 10)
            return f"{m!r}e{e}" if "." in repr(m) else f"{m}.0e{e}"
        return repr(v)
    return str(v)


class _Label(str):
    """An axis value in a name template: ``{axis}`` is its first value and, for an axis of
    several keys, ``{axis[i]}`` the i-th."""

    def __new__(cls, values):
        obj = super().__new__(cls, format_value(values[0]))
        obj.values = [format_value(v) for v in values]
        return obj

    def __getitem__(self, i):
        return self.values[i] if isinstance(i, int) else str.__getitem__(self, i)


def _set_path(d: dict, dotted: str, value) -> None:
    keys = dotted.split(".")
    for k in keys[:-1]:
        d = d.setdefault(k, {})
    d[keys[-1]] = copy.deepcopy(value)


def expand_grid(grid: dict, preset: str, where: str) -> dict[str, dict]:
    """name -> variant override of every point of ``grid`` at ``preset`` (empty if the grid
    is limited to other presets)."""
    if "presets" in grid and preset not in grid["presets"]:
        return {}
    axes = grid["axes"]
    values = {a: ax["values"] for a, ax in axes.items()}
    for a, vals in (grid.get("preset_values", {}).get(preset) or {}).items():
        if a not in axes:
            raise ConfigError(f"{where}.preset_values.{preset}.{a}: no such axis "
                              f"(axes: {sorted(axes)})")
        values[a] = vals
    out = {}
    for point in itertools.product(*(values[a] for a in axes)):
        override, label = {}, {}
        for a, v in zip(axes, point, strict=True):
            keys = axes[a]["key"]
            keys = [keys] if isinstance(keys, str) else list(keys)
            vs = v if len(keys) > 1 else [v]
            if len(vs) != len(keys):
                raise ConfigError(f"{where}.axes.{a}: value {v!r} must give {len(keys)} "
                                  f"values, one per key {keys}")
            for k, x in zip(keys, vs, strict=True):
                _set_path(override, k, x)
            label[a] = _Label(vs)
        try:
            name = grid["name"].format(**label)
        except (KeyError, IndexError) as exc:
            raise ConfigError(f"{where}.name = {grid['name']!r}: unknown axis {exc} "
                              f"(axes: {sorted(axes)})") from None
        if name in out:
            raise ConfigError(f"{where}: two points are both named {name!r}; put every axis "
                              "in the name template")
        out[name] = override
    return out


def scene_variants(config: dict, scene: str, preset: str) -> dict[str, dict]:
    """name -> override of every variant of ``scene`` that exists at ``preset``: the written
    ``variants`` and the points of each grid, in that order."""
    sc = config["scenes"][scene]
    out = dict(sc.get("variants") or {})
    for i, grid in enumerate(sc.get("grids") or []):
        for name, override in expand_grid(grid, preset, f"scenes.{scene}.grids[{i}]").items():
            if name in out:
                raise ConfigError(f"scenes.{scene}.grids[{i}]: variant {name!r} exists twice")
            out[name] = override
    return out


def preset_variants(config: dict, scene: str, preset: str) -> list[str]:
    """The variants a preset's chapter rules read: those matching ``preset_variants[preset]``
    (names or fnmatch patterns, in the listed order) if given, else all of the preset."""
    names = list(scene_variants(config, scene, preset))
    sel = (config["scenes"][scene].get("preset_variants") or {}).get(preset)
    if sel is None:
        return names
    out = []
    for pat in sel:
        hits = [n for n in names if fnmatch.fnmatchcase(n, pat)] if any(
            c in pat for c in "*?[") else ([pat] if pat in names else [])
        if not hits:
            raise ConfigError(f"scenes.{scene}.preset_variants.{preset}: {pat!r} matches no "
                              f"variant of preset {preset}")
        out.extend(h for h in hits if h not in out)
    return out


# ---------------------------------------------------------------- validation


def _describe(schema: dict) -> str:
    parts = []
    if "enum" in schema:
        parts.append(f"one of {schema['enum']}")
    for k, txt in (("minimum", ">= {}"), ("exclusiveMinimum", "> {}"), ("maximum", "<= {}"),
                   ("exclusiveMaximum", "< {}")):
        if k in schema:
            parts.append(txt.format(schema[k]))
    if "type" in schema:
        parts.append(f"type {schema['type']}")
    return ", ".join(parts)


def load_schema() -> dict:
    """The config schema, its family list filled from the registry (scenes.registry)."""
    schema = yaml.safe_load(SCHEMA.read_text())
    schema["$defs"]["scene"]["properties"]["family"]["enum"] = sorted(families())
    return schema


def _probe_limit(config: dict, err) -> bool:
    """A time step above the schema's limit in a probe scene: allowed, because the runner
    refuses it before stepping and that refusal is the outcome the probe records."""
    p = list(err.absolute_path)
    return (len(p) > 2 and p[0] == "scenes" and bool(config["scenes"].get(p[1], {}).get("probe"))
            and p[-2:] == ["run", "dt_factor"] and err.validator == "maximum")


def _schema_errors(config: dict, schema: dict) -> list[str]:
    msgs = []
    for err in sorted(Draft202012Validator(schema).iter_errors(config),
                      key=lambda e: list(e.absolute_path)):
        if _probe_limit(config, err):
            continue
        key = ".".join(str(p) for p in err.absolute_path) or "<top level>"
        sub = err.schema if isinstance(err.schema, dict) else {}
        if "$ref" in sub:
            sub = schema["$defs"].get(sub["$ref"].split("/")[-1], sub)
        if err.validator == "additionalProperties":
            allowed = sorted(err.schema.get("properties", {}))
            msgs.append(f"{key}: {err.message}" + (f"; allowed keys: {allowed}" if allowed else ""))
        else:
            rng = _describe(sub)
            msgs.append(f"{key} = {err.instance!r}: {err.message}"
                        + (f" (allowed: {rng})" if rng else ""))
    return msgs


def validate_config(config: dict) -> None:
    """Raise ConfigError listing every violation as ``key.path = value: allowed ...``: the
    catalogue as written, then every grid point as a variant (a bad grid value is named by
    its scene, preset, variant and key), then every spec resolved at every preset."""
    schema = load_schema()
    msgs = _schema_errors(config, schema)
    if not msgs:
        for name, sc in config["scenes"].items():
            if "extends" in sc and sc["extends"] not in config["scenes"]:
                msgs.append(f"scenes.{name}.extends = {sc['extends']!r}: no such scene")
            if "material_from" in sc and sc["material_from"] not in config["scenes"]:
                msgs.append(f"scenes.{name}.material_from = {sc['material_from']!r}: no such "
                            "scene")
            for preset in PRESETS:
                grid_only = {"scenes": {name: {**sc, "variants": {
                    v: o for v, o in scene_variants(config, name, preset).items()
                    if v not in (sc.get("variants") or {})}}}}
                if grid_only["scenes"][name]["variants"]:
                    msgs += [f"(grid point, preset {preset}) {m}"
                             for m in _schema_errors({**config, **grid_only}, schema)]
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(dict.fromkeys(msgs)))
    for name in config["scenes"]:
        for preset in PRESETS:
            preset_variants(config, name, preset)
            for variant in scene_variants(config, name, preset):
                _check_continue_from(config, resolve(config, name, variant, preset))


def _check_continue_from(config: dict, spec: dict) -> None:
    """A second stage's first stage exists at the same preset and saves its final state."""
    cf = spec.get("continue_from")
    if not cf:
        return
    where = f"scenes.{spec['scene']} (variant {spec['variant']}, preset {spec['preset']})"
    if cf.get("scene") not in config["scenes"] or cf.get("variant") not in scene_variants(
            config, cf["scene"], spec["preset"]):
        raise ConfigError(f"{where}: continue_from = {cf}: no such run at preset "
                          f"{spec['preset']}")
    first = resolve(config, cf["scene"], cf["variant"], spec["preset"])
    if not first["run"].get("save_state"):
        raise ConfigError(f"{where}: continue_from = {cf}: the first stage needs "
                          "run.save_state: true (its final state is what this run continues)")
    if first.get("continue_from"):
        raise ConfigError(f"{where}: continue_from = {cf}: the first stage is itself a "
                          "continued run (one level only)")


# ---------------------------------------------------------------- resolution


def deep_merge(a: dict, b: dict) -> dict:
    out = copy.deepcopy(a)
    for k, v in (b or {}).items():
        out[k] = (deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict)
                  else copy.deepcopy(v))
    return out


def scene_definition(config: dict, scene: str, _chain=()) -> dict:
    """``family``, ``base`` and ``presets`` of a scene, with those of the scene it extends
    merged underneath."""
    sc = config["scenes"][scene]
    if scene in _chain:
        raise ConfigError(f"scenes.{scene}.extends: cycle {' -> '.join(_chain + (scene,))}")
    if "extends" not in sc:
        out = {"family": sc["family"], "base": sc["base"], "presets": sc.get("presets", {})}
    else:
        parent = scene_definition(config, sc["extends"], _chain + (scene,))
        out = {"family": sc.get("family", parent["family"]),
               "base": deep_merge(parent["base"], sc.get("base", {})),
               "presets": {p: deep_merge(parent["presets"].get(p, {}),
                                         sc.get("presets", {}).get(p, {}))
                           for p in set(parent["presets"]) | set(sc.get("presets", {}))}}
    src = sc.get("material_from")
    if src is not None:
        # another scene's base material block underneath this scene's (its keys, and those of
        # the scenes it extends, win): one material for two chapters, not a copy
        if src not in config["scenes"]:
            raise ConfigError(f"scenes.{scene}.material_from = {src!r}: no such scene")
        if src in _chain + (scene,):
            raise ConfigError(f"scenes.{scene}.material_from: cycle "
                              f"{' -> '.join(_chain + (scene, src))}")
        mat = scene_definition(config, src, _chain + (scene,))["base"].get("material", {})
        out["base"] = deep_merge({"material": mat}, out["base"])
    return out


def packing_id(p: dict, seed: int) -> str:
    """Cache key of a packing: its geometry and seed (same id -> same file, reused)."""
    return f"w{p['width']:g}_h{p['height']:g}_r{p['r_min']:g}-{p['r_max']:g}_s{seed}"


def resolve(config: dict, scene: str, variant: str, preset: str | None = None) -> dict:
    """The full spec of one run; raises ConfigError on missing keys or inconsistent values."""
    preset = preset or config["preset"]
    sd = scene_definition(config, scene)
    variants = scene_variants(config, scene, preset)
    where = f"scenes.{scene} (variant {variant}, preset {preset})"
    if variant not in variants:
        raise ConfigError(f"{where}: no such variant at preset {preset} "
                          f"(variants: {sorted(variants)[:8]}...)")
    fam = family(sd["family"])
    spec = deep_merge(deep_merge(sd["base"], sd["presets"].get(preset, {})), variants[variant])
    for block, keys in fam.required.items():
        for k in keys:
            if k not in spec.get(block, {}):
                raise ConfigError(f"{where}: missing key {block}.{k}")
    if fam.derive:
        fam.derive(spec)
    if fam.check:
        fam.check(spec, where)
    pid = None
    if fam.uses_packing:
        _check_packing(spec, where)
        pid = packing_id(spec["packing"], int(spec.get("seed", 1)))
    if not fam.checks_own_steps and spec["run"]["steps"] > spec["run"]["max_steps"]:
        raise ConfigError(f"{where}: run.steps = {spec['run']['steps']} exceeds "
                          f"run.max_steps = {spec['run']['max_steps']}")
    spec.update({"scene": scene, "variant": variant, "preset": preset, "family": fam.name,
                 "seed": int(spec.get("seed", 1)), "packing_id": pid})
    return spec


def _check_packing(spec: dict, where: str) -> None:
    p = spec["packing"]
    if p["r_min"] > p["r_max"]:
        raise ConfigError(f"{where}: packing.r_min = {p['r_min']} must be <= packing.r_max = "
                          f"{p['r_max']}")
    if 4 * p["r_max"] > min(p["width"], p["height"]):
        raise ConfigError(f"{where}: packing.width and height must be >= 4 r_max = "
                          f"{4 * p['r_max']}")
    est = 0.8 * p["width"] * p["height"] / (
        math.pi * (p["r_min"] ** 2 + p["r_min"] * p["r_max"] + p["r_max"] ** 2) / 3)
    if est < 10:
        raise ConfigError(f"{where}: the packing would hold ~{est:.0f} particles (< 10); "
                          "enlarge packing.width/height")
    if "n_particles" in p and est < p["n_particles"]:
        raise ConfigError(f"{where}: packing of {p['width']} x {p['height']} holds ~{est:.0f} "
                          f"particles < packing.n_particles = {p['n_particles']}")
    ld = spec["loading"]
    if "t0" in ld and "t1" in ld and ld["t1"] < ld["t0"]:
        raise ConfigError(f"{where}: loading.t1 = {ld['t1']} must be >= loading.t0 = {ld['t0']}")


def resolve_all(config: dict, preset: str) -> dict[tuple[str, str], dict]:
    """(scene, variant) -> resolved spec of every variant of every scene at ``preset``."""
    return {(s, v): resolve(config, s, v, preset)
            for s in config["scenes"] for v in scene_variants(config, s, preset)}


def figure_scenes(config: dict, family_name: str) -> dict[str, str]:
    """figure name -> scene, for the scenes of ``family_name`` that name a figure."""
    return {sc["figure"]: s for s, sc in config["scenes"].items()
            if scene_definition(config, s)["family"] == family_name and "figure" in sc}
