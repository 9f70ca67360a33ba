"""Where the runs of one preset live: ``results/runs/<preset>/<scene>/<variant>/`` (relative to
the working directory). The preset is part of the path so that switching presets neither
overwrites nor re-runs another preset's runs."""

from __future__ import annotations

from dataclasses import dataclass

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
