$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the reproduction workflow. Every scene parameter block (`base`, each preset
  override, each variant override) follows `sceneParams`; overrides are partial. Units: model
  units for DEM-only scenes (chapters 7, 8), SI for chapter 6.
type: object
additionalProperties: false
required: [preset, scenes]
properties:
  preset:
    description: fidelity of every scene
    enum: [smoke, quick, paper]
  threads_per_run:
    description: OpenMP threads of one YADE run (Snakemake `threads`)
    type: integer
    minimum: 1
    maximum: 64
  scenes:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/scene"}

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonneg: {type: number, minimum: 0}
  step: {type: integer, minimum: 0}
  scene:
    type: object
    additionalProperties: false
    required: [family, base, variants]
    properties:
      family:
        description: how the scene is built (yade_scripts/scenes.py FAMILIES)
        enum: [bonded_compression, viscous_pure_shear, bonded_biaxial, bonded_tension]
      figure: {type: string, pattern: "^[A-Za-z0-9_]+$"}
      base: {$ref: "#/$defs/sceneParams"}
      presets:
        type: object
        additionalProperties: false
        properties:
          smoke: {$ref: "#/$defs/sceneParams"}
          quick: {$ref: "#/$defs/sceneParams"}
          paper: {$ref: "#/$defs/sceneParams"}
      variants:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9_.+-]+$"}
        additionalProperties: {$ref: "#/$defs/sceneParams"}
  sceneParams:
    type: object
    additionalProperties: false
    properties:
      seed: {type: integer, minimum: 0, maximum: 2147483647}
      packing:
        type: object
        additionalProperties: false
        properties:
          width: {$ref: "#/$defs/positive"}
          height: {$ref: "#/$defs/positive"}
          r_min: {$ref: "#/$defs/positive"}
          r_max: {$ref: "#/$defs/positive"}
          n_particles:
            description: if given, the number of particles the packing must hold at least
            type: integer
            minimum: 1
      geometry:
        type: object
        additionalProperties: false
        properties:
          dip: {type: number, minimum: 0, exclusiveMaximum: 90, description: "layer dip, degrees"}
          thickness: {$ref: "#/$defs/positive"}
          length: {$ref: "#/$defs/positive"}
          ends: {enum: [open, round_welded, square_welded]}
      material:
        type: object
        additionalProperties: false
        properties:
          young: {$ref: "#/$defs/positive"}
          poisson: {type: number, minimum: 0, exclusiveMaximum: 0.5}
          density: {$ref: "#/$defs/positive"}
          cohesion: {$ref: "#/$defs/nonneg"}
          tan_phi: {$ref: "#/$defs/nonneg"}
          viscosity: {$ref: "#/$defs/nonneg", description: "matrix micro-viscosity alpha (dashpot)"}
          stiffness: {$ref: "#/$defs/positive", description: "matrix elastic k (pair k/(r1+r2))"}
          cutoff: {type: number, minimum: 0.5, maximum: 2.0, description: "dashpot range / (r1+r2)"}
          dash_half: {type: boolean, description: "dashpot length (r1+r2)/2 instead of r1+r2"}
          rot_damping: {$ref: "#/$defs/nonneg", description: "rotational damping gamma (1/time)"}
          bond_model: {enum: [yade_scaled, brittle_beam], description: "bond constants"}
          bond_detection_factor: {type: number, minimum: 1.0, maximum: 1.5}
      loading:
        type: object
        additionalProperties: false
        properties:
          strain_rate: {$ref: "#/$defs/positive"}
          t0: {$ref: "#/$defs/step"}
          t1: {$ref: "#/$defs/step"}
          confining_force: {$ref: "#/$defs/nonneg"}
          confining_stress: {$ref: "#/$defs/nonneg", description: "force per current length"}
          wall_mass: {$ref: "#/$defs/positive"}
          final_strain: {type: number, exclusiveMinimum: 0, maximum: 1,
                         description: "if given, run.steps follows from it"}
      run:
        type: object
        additionalProperties: false
        properties:
          steps: {type: integer, minimum: 1}
          dt_factor: {type: number, exclusiveMinimum: 0, maximum: 1, description: "fraction of the critical step"}
          newton_damping: {type: number, minimum: 0, exclusiveMaximum: 1}
          record_every: {type: integer, minimum: 1}
          events_every: {type: integer, minimum: 1}
          snapshot_every: {$ref: "#/$defs/step"}
          vtk_every: {$ref: "#/$defs/step"}
          checkpoint_every: {$ref: "#/$defs/step"}
          keep_checkpoints: {type: integer, minimum: 1}
          progress_seconds: {$ref: "#/$defs/positive"}
          max_steps: {type: integer, minimum: 1}
          max_wall_s: {$ref: "#/$defs/positive"}
      guards:
        type: object
        additionalProperties: false
        properties:
          max_speed: {$ref: "#/$defs/positive"}
