"""Where the runs of one preset live: ``results/runs/<preset>/<scene>/<variant>/`` (relative to
the working directory). The preset is part of the path so that switching presets neither
overwrites nor re-runs another preset's runs."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from workflow.specs import scene_variants


@dataclass(frozen=True)
class RunPaths:
    preset: str

    @property
    def root(self) -> str:
        return f"results/runs/{self.preset}"

    def run_path(self, name: str) -> str:
        """``<root>/{scene}/{variant}/<name>``, with the wildcards, for rules."""
        return f"{self.root}/{{scene}}/{{variant}}/{name}"

    def scene_run_files(self, scene: str, variants, name: str) -> list[str]:
        """``<root>/<scene>/<variant>/<name>`` for the given variants."""
        return [f"{self.root}/{scene}/{v}/{name}" for v in variants]

    def variant_files(self, config: dict, scene: str, pattern: str) -> list[str]:
        """``pattern`` formatted with scene and each variant of the scene at this preset."""
        return [pattern.format(scene=scene, variant=v)
                for v in scene_variants(config, scene, self.preset)]

    def series_inputs(self, scene: str, variants, prefix: str = "") -> dict:
        """Inputs of a table over finished runs: ``<prefix>specs``, ``<prefix>metas`` and
        ``<prefix>series`` (spec.json, meta.json, timeseries.csv of each variant)."""
        return {f"{prefix}{key}": self.scene_run_files(scene, variants, name)
                for key, name in (("specs", "spec.json"), ("metas", "meta.json"),
                                  ("series", "timeseries.csv"))}

    def probe_inputs(self, scene: str, variants) -> dict:
        """Inputs of a table over probe runs (rule probe): outcomes, series and specs."""
        return {"outcomes": self.scene_run_files(scene, variants, "outcome.json"),
                "series": self.scene_run_files(scene, variants, "outcome_timeseries.csv"),
                "specs": self.scene_run_files(scene, variants, "spec.json")}


def run_inputs(metas, key: str = "metas"):
    """Input function: the meta.json files ``metas`` (a list, a path or a function of the
    wildcards) under ``key``, with the spec.json and snapshots directory of each run (the
    figure scripts read them, so they are declared inputs) under ``<key>_specs`` and
    ``<key>_snapshots``."""

    def inputs(wc):
        m = metas(wc) if callable(metas) else metas
        m = [m] if isinstance(m, str) else list(m)
        return {key: m if key == "metas" else m[0],
                f"{key}_specs": [str(Path(q).with_name("spec.json")) for q in m],
                f"{key}_snapshots": [str(Path(q).with_name("snapshots")) for q in m]}

    return inputs
