"""What the HTML report (``snakemake --report results/report.html``) shows and how it is labelled.

Rules wrap their outputs in the methods of :class:`Report` (Snakemake's ``report()`` flag):
a figure under its thesis number in its chapter's category, tables, claims, costs and the
stability tables, each with a caption from ``workflow/report/<name>.rst``. Every entry carries
one label computed when the report is made (from the resolved specs of the runs the job read):
the thesis number and file, then (after ``SEP``) the preset, the seeds, the runs and the keys
that vary between them. Captions print the provenance part (``workflow/report/*.rst``, Jinja:
the entry finds itself in ``files`` by its output path).

``CATEGORIES`` is the one place a chapter's category is named (a new chapter: one line).
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from snakemake.io import report

CATEGORIES = {
    "calibration": "5 Calibration",
    "ch6": "6 Coupled SPH-DEM (viscosity, boudinage, hydrofracturing)",
    "ch7": "7 Oblique boudinage (DEM)",
    "ch8": "8 Boudinage in simple and sub-simple shear (DEM)",
    "ch9": "9 Comparisons",
    "claims": "Claims (all chapters)",
    "speed": "Speed vs accuracy",
    "stability": "Stability at the extremes",
}
# keys never reported as "varied": they name the run, not its parameters
_NAMING_KEYS = {"seed", "variant", "scene", "packing_id", "preset"}
_MAX_VARIED = 6
# between an entry's name and its provenance in its label (captions print the part after it)
SEP = " | "


def category(chapter: str) -> str:
    return CATEGORIES.get(chapter, chapter)


def _flatten(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flatten(v, f"{key}."))
        else:
            out[key] = repr(v)
    return out


def runs_read(paths, root: str) -> list[tuple[str, str]]:
    """(scene, variant) of every path under ``<root>/<scene>/<variant>/`` in ``paths``, in
    first-seen order."""
    prefix = root.rstrip("/") + "/"
    seen = {}
    for p in paths:
        p = str(p)
        if p.startswith(prefix):
            parts = p[len(prefix):].split("/")
            if len(parts) >= 3:
                seen.setdefault((parts[0], parts[1]), None)
    return list(seen)


def varied_keys(specs: list[dict]) -> list[str]:
    """Spec keys (dotted) whose values differ between the runs, naming keys excluded."""
    flat = [_flatten(s) for s in specs]
    keys = sorted(set().union(*flat)) if flat else []
    return [k for k in keys if k.split(".")[0] not in _NAMING_KEYS
            and len({f.get(k) for f in flat}) > 1]


def provenance(runs: dict, keys: list[tuple[str, str]], preset: str) -> dict[str, str]:
    """preset, seeds, runs (scene x count) and varied keys of the runs ``keys``."""
    specs = [runs[k] for k in keys if k in runs]
    seeds = sorted({int(s["seed"]) for s in specs if s.get("seed") is not None})
    per_scene = Counter(scene for scene, _ in keys)
    varied = varied_keys(specs)
    if len(varied) > _MAX_VARIED:
        varied = varied[:_MAX_VARIED] + [f"... ({len(varied) - _MAX_VARIED} more)"]
    return {
        "preset": preset,
        "seeds": " ".join(map(str, seeds)) or "-",
        "runs": ", ".join(f"{s} x{n}" for s, n in per_scene.items()) or "-",
        "varied": ", ".join(varied) or "-",
    }


class Report:
    """``report()`` flags for the rules; ``runs``: (scene, variant) -> resolved spec at
    ``preset``, ``run_root``: where the preset's runs live, ``captions``: the .rst directory,
    ``variants``: scene -> the preset's variants (for entries built from tables, not runs),
    ``probes``: the stability-probe scenes (not a chapter's claims' runs)."""

    def __init__(self, runs: dict, preset: str, run_root: str, captions: Path, variants=None,
                 probes=()):
        self.runs, self.preset, self.run_root = runs, preset, run_root
        self.probes = set(probes)
        self.captions = Path(captions)
        self.variants = variants or (lambda scene: [])

    def caption(self, name: str) -> str:
        path = self.captions / f"{name}.rst"
        if not path.exists():
            raise FileNotFoundError(f"report caption {path} missing")
        return str(path)

    def _flag(self, path, chapter, sub, caption, first, scenes=()):
        """``report(path)`` with labels evaluated when the report is made: ``first`` (templates
        with the job's wildcards), the file, then the provenance of the runs behind it: the
        preset's variants of ``scenes`` if given (entries made from tables of a series), else
        the runs among the job's inputs (``scenes``: a list or a function of the wildcards)."""

        def labels(wildcards, input):
            wc = dict(wildcards.items())
            sc = scenes(wildcards) if callable(scenes) else scenes
            keys = ([(s, v) for s in sc for v in self.variants(s)] if sc
                    else runs_read(input, self.run_root))
            # one label: the report's page turns a second label whose two values split the
            # entries in half into a toggle, and fails when they are not pairs of one entry
            (kind, name), = first.items()
            p = provenance(self.runs, keys, self.preset)
            return {kind: f"{name.format(**wc)}: {Path(path.format(**wc)).name}{SEP}"
                          f"preset {p['preset']}, seeds {p['seeds']}, runs {p['runs']}, "
                          f"parameters varied {p['varied']}"}

        return report(path, caption=self.caption(caption), category=category(chapter),
                      subcategory=sub, labels=labels)

    def figure(self, path: str, number: str, chapter: str, caption: str, scenes=()):
        """A figure of the thesis, ``number`` e.g. '7-{n}' (wildcards allowed; a figure with no
        thesis number: a name, shown as given)."""
        label = f"Fig {number}" if number[:1].isdigit() else number
        return self._flag(path, chapter, "Figures", caption, {"figure": label}, scenes)

    def table(self, path: str, name: str, chapter: str, caption: str, scenes=(),
              sub: str = "Tables"):
        return self._flag(path, chapter, sub, caption, {"table": name}, scenes)

    def claims(self, path: str, chapter: str):
        """A chapter's claims table (pass/fail per thesis claim)."""
        scenes = sorted({s for s, _ in self.runs
                         if s.startswith(f"{chapter}_") and s not in self.probes})
        return self._flag(path, chapter, "Claims", "claims_chapter", {"table": f"{chapter} claims"},
                          scenes)

    def ledger(self, path: str):
        return self._flag(path, "claims", "Ledger", "claims_ledger", {"table": "all chapters"})

    def extremes(self, path: str):
        """A stability-at-the-extremes table of workflow/extremes_tables.py (EXTREMES)."""
        from workflow.extremes_tables import EXTREMES

        e = EXTREMES[path]
        return self._flag(path, "stability", "Tables", e["caption"], {"table": e["name"]},
                          e.get("scenes", ()))
