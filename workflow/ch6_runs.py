"""Which ch. 6.4/6.5 runs of a preset the chapter's rules read (workflow/rules/ch6.smk): the
variants by viscosity, the run each state figure draws, the per-run summaries. Kept out of the
rule file (Snakemake's lint: no functions beside rules)."""

from __future__ import annotations

from dataclasses import dataclass

from workflow.runs import RunPaths

BOUDINAGE, HYDROFRAC = "ch6_boudinage", "ch6_hydrofrac"


@dataclass(frozen=True)
class Ch6Runs:
    runs: dict  # (scene, variant) -> resolved spec, the workflow's RUNS
    variants: dict  # scene -> variants of the preset
    paths: RunPaths

    def pick(self, scene: str, viscosities=None, seed: int = 1) -> list[str]:
        """Variants of ``scene`` with ``seed`` (and a viscosity in ``viscosities``), by
        viscosity; Figs 6-10 and 6-13 fall back to the nearest viscosity the preset runs."""
        vs = [v for v in self.variants[scene] if self.runs[(scene, v)]["seed"] == seed]
        mu = {v: self.runs[(scene, v)]["fluid"]["viscosity"] for v in vs}
        if viscosities is not None:
            vs = [v for v in vs if mu[v] in viscosities]
        return sorted(vs, key=mu.get)

    def nearest(self, scene: str, viscosity: float) -> str:
        return min(self.pick(scene),
                   key=lambda v: abs(self.runs[(scene, v)]["fluid"]["viscosity"] - viscosity))

    def summaries(self, scene: str) -> list[str]:
        return [f"results/tables/ch6/{scene}/{v}/summary.json" for v in self.variants[scene]]

    def fig_runs(self) -> dict:
        """Figure number -> (scene, variant): Figs 6-9/6-10 at mu = 1, 6-12/6-13 at mu = 0.5."""
        b, h = self.nearest(BOUDINAGE, 1.0), self.nearest(HYDROFRAC, 0.5)
        return {"09": (BOUDINAGE, b), "10": (BOUDINAGE, b), "12": (HYDROFRAC, h),
                "13": (HYDROFRAC, h)}

    def fig_14(self) -> list[str]:
        """Fig 6-14's four viscosities (presets without them: the first four they run)."""
        vs = self.pick(HYDROFRAC, (0.001, 0.01, 0.1, 1.0))
        return vs if len(vs) >= 4 else self.pick(HYDROFRAC)[:4]

    def state_metas(self, n: str) -> list[str]:
        """meta.json of the runs a state figure (6-09 .. 6-14) draws."""
        if n == "11":
            return self.paths.scene_run_files(BOUDINAGE, self.pick(BOUDINAGE), "meta.json")
        if n == "14":
            return self.paths.scene_run_files(HYDROFRAC, self.fig_14(), "meta.json")
        scene, variant = self.fig_runs()[n]
        return self.paths.scene_run_files(scene, [variant], "meta.json")
