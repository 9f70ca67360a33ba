$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the reproduction workflow. Every scene parameter block (`base`, each preset
  override, each variant override) follows `sceneParams`; overrides are partial. Units: model
  units for DEM-only scenes (chapters 7, 8), SI for chapter 6.
type: object
additionalProperties: false
required: [preset, scenes]
properties:
  include:
    description: files holding more scenes (config/<chapter>.yaml), relative to config.yaml
    type: array
    items: {type: string}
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
    anyOf:
      - required: [family, base]
      - required: [extends]
    properties:
      family:
        description: how the scene is built (a scenes.registry.Family; the list is filled from
          the registry at validation)
        type: string
      extends:
        description: another scene whose base and presets this scene's are merged onto
        type: string
      material_from:
        description: another scene whose base `material` block lies under this scene's base
          material (this scene's keys and those of the scenes it extends win)
        type: string
      figure: {type: string, pattern: "^[A-Za-z0-9_]+$"}
      probe:
        description: a stability probe (rule probe), whose runs' failures are outcomes
          recorded in outcome.json that fail no job
        type: boolean
      base: {$ref: "#/$defs/sceneParams"}
      presets:
        type: object
        additionalProperties: false
        properties:
          smoke: {$ref: "#/$defs/sceneParams"}
          quick: {$ref: "#/$defs/sceneParams"}
          paper: {$ref: "#/$defs/sceneParams"}
      preset_variants:
        description: variants a preset's chapter rules read (names or fnmatch patterns;
          default all of the preset)
        type: object
        additionalProperties: false
        properties:
          smoke: {type: array, items: {type: string}, minItems: 1}
          quick: {type: array, items: {type: string}, minItems: 1}
          paper: {type: array, items: {type: string}, minItems: 1}
      variants:
        type: object
        minProperties: 1
        propertyNames: {$ref: "#/$defs/variantName"}
        additionalProperties: {$ref: "#/$defs/sceneParams"}
      grids:
        description: variants generated as the product of axes (workflow/specs.py)
        type: array
        items: {$ref: "#/$defs/grid"}
  variantName: {type: string, pattern: "^[A-Za-z0-9_.+-]+$"}
  grid:
    type: object
    additionalProperties: false
    required: [name, axes]
    properties:
      name:
        description: variant-name template with one {axis} per axis, e.g. "r{rate}.s{seed}"
        type: string
      presets:
        description: the presets the grid exists at (default all)
        type: array
        items: {enum: [smoke, quick, paper]}
      axes:
        type: object
        minProperties: 1
        additionalProperties: {$ref: "#/$defs/axis"}
      preset_values:
        description: axis values per preset (replace the axis's values there)
        type: object
        additionalProperties: false
        properties:
          smoke: {type: object, additionalProperties: {type: array}}
          quick: {type: object, additionalProperties: {type: array}}
          paper: {type: object, additionalProperties: {type: array}}
  axis:
    type: object
    additionalProperties: false
    required: [key, values]
    properties:
      key:
        description: dotted spec key (e.g. loading.strain_rate), or a list of keys that move
          together (each value then a list, one per key)
        anyOf:
          - {type: string, pattern: "^[a-z_]+(\\.[a-z_]+)*$"}
          - {type: array, items: {type: string}, minItems: 2}
      values: {type: array}
  sceneParams:
    type: object
    additionalProperties: false
    properties:
      seed: {type: integer, minimum: 0, maximum: 2147483647}
      continue_from:
        description: "ch. 8 two-stage runs: start from this run's final state (same preset)"
        type: object
        additionalProperties: false
        required: [scene, variant]
        properties:
          scene: {type: string}
          variant: {type: string}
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
      block:
        description: SPH block of the ch. 6.3 pure-shear scene (SI)
        type: object
        additionalProperties: false
        properties:
          width: {$ref: "#/$defs/positive", description: "block width [m]"}
          nx: {type: integer, minimum: 4, description: "fluid particles across (resolution)"}
          ny: {type: integer, minimum: 4, description: "fluid rows (triangular lattice)"}
          layers: {type: integer, minimum: 1, maximum: 6, description: "DEM boundary layers"}
          extension: {type: integer, minimum: 0, description: "extra top/bottom row sites per end"}
          h_over_dx: {type: number, minimum: 0.8, maximum: 2.0}
      fluid:
        description: SPH fluid (SI); density or reynolds (density scaling)
        type: object
        additionalProperties: false
        properties:
          viscosity: {$ref: "#/$defs/positive", description: "dynamic viscosity mu [Pa s]"}
          density: {$ref: "#/$defs/positive", description: "rho0 [kg/m^3] (thesis 1000)"}
          reynolds_reference:
            description: the case whose Reynolds-scaled density every case takes (fixed density)
            type: object
            additionalProperties: false
            required: [viscosity, differential_stress]
            properties:
              viscosity: {$ref: "#/$defs/positive"}
              differential_stress: {$ref: "#/$defs/positive"}
          reynolds: {$ref: "#/$defs/positive",
                     description: "density scaling: rho = Re mu / (rate_yy W H)"}
          bulk_over_stress: {type: number, minimum: 1, description: "rho c0^2 / max(sigma_diff, mean_stress + sigma_diff/2)"}
          viscosity_model: {enum: [morris, full, strain_rate]}
          dt_factor: {type: number, exclusiveMinimum: 0, maximum: 1}
          band_every: {type: integer, minimum: 1}
          coupling_interval: {type: integer, minimum: 1,
                              description: "k fluid sub-steps per YADE step (multi-rate)"}
          dx: {$ref: "#/$defs/positive", description: "ch. 6.4/6.5: fluid particle spacing [m]"}
          h_over_dx: {type: number, minimum: 0.8, maximum: 2.0,
                      description: "ch. 6.4/6.5: smoothing length / spacing"}
          tait_b: {$ref: "#/$defs/positive",
                   description: "ch. 6.4/6.5: Tait B [Pa] (thesis 1.013e5); c0 = sqrt(7 B / rho)"}
          lj_d: {$ref: "#/$defs/nonneg", description: "ch. 6.4/6.5: Lennard-Jones boundary repulsion D [m^2/s^2] (thesis 5-25), r0 = dx"}
          cavitation: {type: boolean, description: "ch. 6.4/6.5: the fluid density is not taken below rho0 (with pressure_floor 0: the fluid cavitates instead of carrying tension)"}
          lj_r0_over_dx: {type: number, exclusiveMinimum: 0, maximum: 1.5, description: "ch. 6.4/6.5: Lennard-Jones cut-off r0 / dx (default 0.75)"}
          pressure_floor: {type: number, description: "ch. 6.4/6.5: the fluid pressure is not taken below this [Pa] (0: cavitation instead of tension)"}
          density_band: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5,
                         description: "ch. 6.4/6.5 guard: |rho/rho0 - 1| above it stops the run"}
          sph_options:
            description: "ch. 6.4/6.5: extra SPHConfig keyword arguments (e.g. a particle regularisation), passed through"
            type: object
          boundary_velocity: {enum: [noslip, wall], description: "viscous velocity of DEM rows"}
          av_alpha: {$ref: "#/$defs/nonneg", description: "Monaghan artificial viscosity alpha"}
          xsph_eps: {type: number, minimum: 0, maximum: 1}
      pump:
        description: ch. 6.5 hydraulic fracturing, notch and pump (SI)
        type: object
        additionalProperties: false
        properties:
          notch_width: {$ref: "#/$defs/positive", description: "[m], a multiple of fluid.dx"}
          notch_depth: {$ref: "#/$defs/positive", description: "[m], a multiple of fluid.dx"}
          column_height: {$ref: "#/$defs/positive", description: "fluid column above the block [m]"}
          piston_speed: {$ref: "#/$defs/positive", description: "[m/s]"}
          ramp_time: {$ref: "#/$defs/nonneg", description: "piston speed ramp [s]"}
          travel: {$ref: "#/$defs/positive", description: "piston travel of the run [m]"}
          frame_steps: {type: integer, minimum: 1, description: "tip series sampling (thesis: every 1000 steps)"}
          aspect_fraction: {type: number, exclusiveMinimum: 0, maximum: 1,
                            description: "Fig 6-17: crack shape at this fraction of the run"}
      coupling:
        description: ch. 6.4/6.5 DEM-type fluid-disc contacts (per unit depth)
        type: object
        additionalProperties: false
        properties:
          stiffness: {$ref: "#/$defs/positive", description: "k_c [N/m per m depth]"}
          damping_ratio: {$ref: "#/$defs/nonneg",
                          description: "normal dashpot / critical damping 2 sqrt(k_c m_f)"}
          drag_factor: {$ref: "#/$defs/nonneg",
                        description: "tangential dashpot = drag_factor x mu [N s/m^2]"}
          wall_stiffness: {$ref: "#/$defs/positive",
                           description: "ch. 6.4: fluid-wall contact k_w [N/m per m depth]"}
      geometry:
        type: object

        additionalProperties: false
        properties:
          dip: {type: number, minimum: 0, exclusiveMaximum: 90, description: "layer dip, degrees"}
          matrix_thickness: {$ref: "#/$defs/positive",
                             description: "ch. 6.4: each viscous SPH layer's thickness [m]"}
          thickness: {$ref: "#/$defs/positive"}
          length: {$ref: "#/$defs/positive"}
          ends: {enum: [open, round_welded, square_welded]}
          band_thickness: {$ref: "#/$defs/positive",
                           description: "ch. 7 double matrix: elastic band around the layer"}
          setup: {enum: [matrix, block, layer],
                  description: "ch. 8: matrix only, rigid block, or oblique layer"}
          dip_direction: {enum: [left, right],
                          description: "ch. 8: layer dips down to the left (dextral shear against the dip) or right (in the dip)"}
          block_width: {$ref: "#/$defs/positive", description: "ch. 8 rigid block: short side"}
          aspect_ratio: {type: number, minimum: 1, description: "ch. 8 rigid block: long / short side"}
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
          stiffness: {$ref: "#/$defs/positive", description: "matrix elastic k (pair k/(r1+r2)); lsm_central: bond stiffness [N/m per m depth]"}
          cutoff: {type: number, minimum: 0.5, maximum: 2.0, description: "dashpot range / (r1+r2)"}
          dash_half: {type: boolean, description: "dashpot length (r1+r2)/2 instead of r1+r2"}
          rot_damping: {$ref: "#/$defs/nonneg", description: "rotational damping gamma (1/time)"}
          bond_model:
            enum: [yade_scaled, brittle_beam, esys_thesis, lsm_central]
            description: >
              bond constants and failure (docs/bonds.md): yade_scaled = YADE's radius-scaled
              CohFrictPhys; brittle_beam = ESyS BrittleBeam with 2D mode set first (pi E, pi C,
              no size scaling; YADE's tension/shear breaking); esys_thesis = ESyS BrittleBeam in
              the thesis scripts' order (per-bond size-scaled constants from d0, Mb = kb theta/2,
              ESyS's combined criterion N + S > 1 with the bending moment, checked after every
              step by the recorder); lsm_central = the thesis's ch. 6 DEM (6.2.2): central
              bonds k (r - r0), no shear or bending, broken in tension at break_strain
          bond_detection_factor: {type: number, minimum: 1.0, maximum: 1.5}
          rolling_resistance: {enum: [all_contacts, bonds_only],
                               description: "bonded: contacts with bending/twist moments"}
          eta_roll: {type: number, minimum: 0, maximum: 10,
                     description: "bonded: moments limited to eta_roll min(r1,r2) |Fn| (YADE etaRoll)"}
          wall_young_factor: {type: number, minimum: 1.0e-3, maximum: 1.0e+6,
                              description: "wall Young's modulus / material young (bonded)"}
          layer_double: {type: boolean,
                         description: "ch. 7: layer-layer pairs get twice the matrix forces"}
          matrix: {enum: [ductile, elastic, double],
                   description: "ch. 7 matrix: quasi-viscous, bonded elastic, or both"}
          matrix_cohesion: {$ref: "#/$defs/nonneg",
                            description: "ch. 7 elastic matrix (and interface) bond cohesion"}
          matrix_young: {$ref: "#/$defs/positive",
                         description: "ch. 7 elastic matrix Young's modulus (default young)"}
          damping: {$ref: "#/$defs/nonneg",
                    description: "ch. 7 elastic: translational viscous damping (1/time)"}
          layer_density: {$ref: "#/$defs/positive",
                          description: "ch. 8: density of the bonded (layer / block) discs"}
          break_strain: {$ref: "#/$defs/positive",
                         description: "lsm_central: bond breaks at r - r0 > break_strain (r1 + r2)"}
          dt_factor: {type: number, exclusiveMinimum: 0, maximum: 1,
                      description: "ch. 6.4/6.5: DEM step / its a-priori critical step"}
          layer_scale: {type: number, minimum: 1,
                        description: "ch. 8: the layer's E, C and density x S"}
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
          differential_stress: {$ref: "#/$defs/positive", description: "sigma_1 - sigma_3 [Pa]"}
          ramp_time: {$ref: "#/$defs/nonneg", description: "ch. 6.4: wall speed and confinement ramp [s]"}
          mean_stress: {$ref: "#/$defs/positive", description: "initial pressure [Pa]"}
          rate_factor: {$ref: "#/$defs/positive",
                        description: "top/bottom speed / (sigma_diff/(4 mu)) (H/2)"}
          ramp_strain: {$ref: "#/$defs/nonneg", description: "eps_xx - eps_yy of the ramp"}
          filter_steps: {type: integer, minimum: 1, description: "side-force filter (steps)"}
          wall_mass_factor: {type: number, minimum: 1, description: "side-group inertia"}
          mode: {enum: [simple, sub_simple, pure], description: "ch. 8 boundary loading"}
          shear_rate: {$ref: "#/$defs/positive",
                       description: "ch. 8: engineering shear-strain rate (1 / model time)"}
          shear_velocity: {$ref: "#/$defs/positive",
                           description: "ch. 8: the thesis's wall speed (each wall), with reference_height"}
          reference_height: {$ref: "#/$defs/positive",
                             description: "ch. 8: the thesis model's height shear_velocity refers to"}
          speedup: {type: number, minimum: 1, description: "ch. 8: rates x F, duration / F"}
          final_shear_strain: {type: number, exclusiveMinimum: 0, maximum: 10,
                               description: "ch. 8: run.steps follows from it"}
          duration: {$ref: "#/$defs/positive",
                     description: "ch. 8: model time at speedup 1 (run.steps follows)"}
      run:
        type: object
        additionalProperties: false
        properties:
          steps: {type: integer, minimum: 1}
          dt_factor: {type: number, exclusiveMinimum: 0, maximum: 1, description: "fraction of the critical step"}
          newton_damping: {type: number, minimum: 0, exclusiveMaximum: 1}
          record_every: {type: integer, minimum: 1}
          min_records: {type: integer, minimum: 1,
                        description: "sph_pure_shear: lower record_every to keep this many records"}
          events_every: {type: integer, minimum: 1}
          event_triggers: {type: boolean, description: "per-step break triggers (default true); false: bond scans every events_every steps only"}
          raw_bond_reads: {type: boolean, description: "bond states (and the esys_thesis loads) read from YADE's memory (default true, yade_scripts/raw_bonds.py); false: through YADE's API only"}
          snapshot_every: {$ref: "#/$defs/step"}
          vtk_every: {$ref: "#/$defs/step"}
          checkpoint_every: {$ref: "#/$defs/step"}
          keep_checkpoints: {type: integer, minimum: 1}
          save_state: {type: boolean, description: "write the final state (O.save) into snapshots/final_state.yade.gz for a second stage (continue_from)"}
          keep_stopped: {type: boolean, description: "a run that a guard stops (diverged: density band, non-finite state, blow-up) is kept as the run's result (status stopped, stop_cause in meta.json, outputs up to the stop) instead of failing its job"}
          progress_seconds: {$ref: "#/$defs/positive"}
          max_steps: {type: integer, minimum: 1}
          max_wall_s: {$ref: "#/$defs/positive"}
      guards:
        type: object
        additionalProperties: false
        properties:
          max_speed: {$ref: "#/$defs/positive"}
      matrix:
        description: ch. 7 / 8 quasi-viscous matrix, how it is stepped (coupling/matrix_band.py)
        type: object
        additionalProperties: false
        properties:
          stepper:
            enum: [yade_hook, numba]
            description: >
              yade_hook (default) = every disc a YADE body, the matrix forces written by a
              per-step hook; numba = the matrix discs stepped in numba outside YADE, only the
              interface (the YADE discs the matrix law acts on, the walls) exchanged each step
          skin: {type: number, exclusiveMinimum: 0, maximum: 5,
                 description: "numba stepper: neighbour-list skin / packing.r_min (default 1.5)"}
          raw_exchange:
            type: boolean
            description: >
              numba stepper: the interface discs' state read and their forces handed back in
              YADE's memory (default true, yade_scripts/raw_state.py); false: through YADE's
              API (bulk state read, setPermF)
