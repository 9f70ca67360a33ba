# Chapter 6.3 (issue 5): the coupled SPH-DEM pure-shear verification. SI units.
scenes:
  # Issue 5 / thesis 6.3 (Figs 6-4 .. 6-7): pure shear of a viscous SPH block driven by DEM
  # boundary layers (SPH-type coupling). Top/bottom walls displacement-controlled (ramp), side
  # walls force-controlled so that sigma_yy - sigma_xx = differential_stress. SI units. The
  # thesis gives no block size, spacing or density: block 0.1 m wide (our choice); density
  # scaling to a block Reynolds number (fluid.reynolds; thesis density 1000 is refused: see
  # ch6_extremes). Variant names: mu<viscosity>_s<differential stress>; mean stresses (initial
  # pressure) are permuted over the grid so that they are not confounded with sigma_diff.
  ch6_pure_shear:
    family: sph_pure_shear
    base:
      block: {width: 0.1, nx: 20, ny: 23, layers: 3, extension: 3, h_over_dx: 1.0}
      fluid: {viscosity: 1000.0, reynolds: 0.01, bulk_over_stress: 100.0,
              viscosity_model: full, dt_factor: 1.0, band_every: 10}
      loading: {differential_stress: 100.0, mean_stress: 600.0, rate_factor: 1.0,
                ramp_strain: 0.01, final_strain: 0.1, filter_steps: 50, wall_mass_factor: 1.0}
      run: {steps: 1, record_every: 50, events_every: 1000000, snapshot_every: 0, vtk_every: 0,
            checkpoint_every: 0, keep_checkpoints: 1, progress_seconds: 30, max_steps: 400000,
            max_wall_s: 3600}
      guards: {max_speed: 1.0}
    presets:
      smoke:
        block: {nx: 8, ny: 9}
        fluid: {reynolds: 0.04}
        loading: {final_strain: 0.06, filter_steps: 20}
        run: {record_every: 10, progress_seconds: 5}
      # quick: the multi-rate scheme, 4 fluid steps per YADE step (docs/results/ch6_3.md:
      # measured viscosity shift 2e-6 against k = 1, coupled step 1.16x the bare steps instead
      # of 1.57x); paper keeps k = 1, the thesis's one time step for both sides
      quick:
        fluid: {coupling_interval: 4}
      paper:
        block: {nx: 30, ny: 35}
    preset_variants:
      smoke: [mu1000_s60, mu1000_s100, mu1000_s140]
      quick: [mu500_s40, mu500_s100, mu500_s200, mu500_s300,
              mu1000_s40, mu1000_s100, mu1000_s200, mu1000_s300,
              mu2000_s40, mu2000_s100, mu2000_s200, mu2000_s300,
              mu3000_s40, mu3000_s100, mu3000_s200, mu3000_s300]
    variants:
      mu500_s40: {fluid: {viscosity: 500.0}, loading: {differential_stress: 40.0, mean_stress: 400.0}}
      mu500_s100: {fluid: {viscosity: 500.0}, loading: {differential_stress: 100.0, mean_stress: 800.0}}
      mu500_s150: {fluid: {viscosity: 500.0}, loading: {differential_stress: 150.0, mean_stress: 500.0}}
      mu500_s200: {fluid: {viscosity: 500.0}, loading: {differential_stress: 200.0, mean_stress: 1000.0}}
      mu500_s300: {fluid: {viscosity: 500.0}, loading: {differential_stress: 300.0, mean_stress: 600.0}}
      mu1000_s40: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 40.0, mean_stress: 1000.0}}
      mu1000_s60: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 60.0, mean_stress: 500.0}}
      mu1000_s80: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 80.0, mean_stress: 700.0}}
      mu1000_s100: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 100.0, mean_stress: 400.0}}
      mu1000_s120: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 120.0, mean_stress: 900.0}}
      mu1000_s140: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 140.0, mean_stress: 600.0}}
      mu1000_s200: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 200.0, mean_stress: 600.0}}
      mu1000_s300: {fluid: {viscosity: 1000.0}, loading: {differential_stress: 300.0, mean_stress: 800.0}}
      mu1500_s40: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 40.0, mean_stress: 600.0}}
      mu1500_s100: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 100.0, mean_stress: 1000.0}}
      mu1500_s200: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 200.0, mean_stress: 400.0}}
      mu1500_s300: {fluid: {viscosity: 1500.0}, loading: {differential_stress: 300.0, mean_stress: 800.0}}
      mu2000_s40: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 40.0, mean_stress: 800.0}}
      mu2000_s100: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 100.0, mean_stress: 600.0}}
      mu2000_s200: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 200.0, mean_stress: 1000.0}}
      mu2000_s300: {fluid: {viscosity: 2000.0}, loading: {differential_stress: 300.0, mean_stress: 400.0}}
      mu3000_s40: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 40.0, mean_stress: 600.0}}
      mu3000_s80: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 80.0, mean_stress: 900.0}}
      mu3000_s100: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 100.0, mean_stress: 400.0}}
      mu3000_s200: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 200.0, mean_stress: 800.0}}
      mu3000_s300: {fluid: {viscosity: 3000.0}, loading: {differential_stress: 300.0, mean_stress: 1000.0}}

  # Stability at the extremes (rule ch6_extremes -> results/benchmarks/coupling_extremes.csv):
  # viscosities 10x below (50 Pa s) and above (30000 Pa s) the thesis range and the largest
  # differential stress (300 Pa at the lowest viscosity, the fastest flow), each (a) with the
  # workflow's density scaling (block Reynolds number fixed), (b) at the thesis density
  # 1000 kg/m^3 (no scaling), (c) at the fixed scaled density of the mu = 1000 Pa s,
  # sigma_diff = 100 Pa case; 0.05 strain. Probes: a run either completes (its measured viscosity
  # is reported) or is refused up front by the family (exit 2: reason and estimated steps) or
  # stopped by a guard (exit 3). The preset's coupling interval (quick: k = 4).
  ch6_extremes:
    extends: ch6_pure_shear
    probe: true
    base:
      loading: {final_strain: 0.05, mean_stress: 400.0}  # the mean stress of mu1000_s100
      run: {min_records: 100}
    presets:
      smoke: {loading: {final_strain: 0.05}}
    grids:
      - &extreme_points
        name: "mu{p}_s{p[1]}_reynolds"
        axes:
          p: {key: [fluid.viscosity, loading.differential_stress],
              values: [[50.0, 100.0], [30000.0, 100.0], [500.0, 300.0]]}
      - {<<: *extreme_points, name: "mu{p}_s{p[1]}_thesis_density",
         axes: {p: {key: [fluid.viscosity, loading.differential_stress, fluid.density],
                    values: [[50.0, 100.0, 1000.0], [30000.0, 100.0, 1000.0],
                             [500.0, 300.0, 1000.0]]}}}
      - {<<: *extreme_points, name: "mu{p}_s{p[1]}_fixed_density",
         axes: {p: {key: [fluid.viscosity, loading.differential_stress,
                          fluid.reynolds_reference],
                    values: [[50.0, 100.0, &ref {viscosity: 1000.0, differential_stress: 100.0}],
                             [30000.0, 100.0, *ref], [500.0, 300.0, *ref]]}}}

  # Coupling speed/accuracy benchmark (rule ch6_coupling_benchmark -> results/benchmarks/
  # coupling.csv), mu = 1000 Pa s, sigma_diff = 100 Pa: res<n> = the measured-viscosity error
  # against resolution (fluid particles across, rows ~ 2 n / sqrt 3) at coupling interval k = 1;
  # res<nx>_k<k> = the preset's resolution with the multi-rate scheme (k fluid sub-steps per
  # YADE step); scaling_re<Re> = a second density scaling (block Reynolds number 4x). Probes, so
  # that a case that fails is a row, not a failed workflow.
  ch6_coupling_bench:
    extends: ch6_pure_shear
    probe: true
    base:
      loading: {differential_stress: 100.0, mean_stress: 400.0}  # as mu1000_s100
      run: {min_records: 100}
    presets:
      quick: {fluid: {coupling_interval: 1}}  # k = 1 unless the case sets it
    grids:
      - name: "res{n}"
        axes: {n: {key: [block.nx, block.ny], values: []}}
        preset_values:
          smoke: {n: [[6, 7], [8, 9], [10, 12]]}
          quick: {n: [[10, 12], [20, 23], [30, 35]]}
          paper: {n: [[10, 12], [20, 23], [40, 46]]}
      - name: "res{n}_k{k}"
        axes:
          n: {key: block.nx, values: []}
          k: {key: fluid.coupling_interval, values: []}
        preset_values:
          smoke: {n: [8], k: [2]}
          quick: {n: [20], k: [2, 4, 8]}
          paper: {n: [30], k: [2, 4, 8]}
      - name: "scaling_re{re}"
        axes: {re: {key: fluid.reynolds, values: []}}
        preset_values:
          smoke: {re: [0.16]}
          quick: {re: [0.04]}
          paper: {re: [0.04]}

  # Issue 14 / thesis 6.5 (Figs 6-12 .. 6-17): hydraulic fracturing of a bonded DEM block by a
  # viscous SPH fluid pumped into a notch (scenes/ch6_5.py; choices and reasons in
  # docs/results/ch6_5.md). SI, 2D per metre of depth. Block 5 x 5 cm (the thesis's initial
  # tip y = 4.25 read as cm), notch 4 mm wide and 7.5 mm deep (tip at 42.5 mm), fluid column
  # 30 mm above it, piston 3 layers moving down at 5 cm/s after a 10 ms ramp, 20 mm travel.
  # Fluid: rho 1000 (no fluid density scaling), thesis B = 1.013e5 Pa (c0 = 26.6 m/s), dx =
  # h = 1 mm, Morris viscosity; DEM: thesis LSM central bonds (k = 5e6 N/m per m, breaking at
  # 0.1 % strain: tensile strength ~5 kPa), frictionless contacts, rock density 2500 x 4
  # (DEM density scaling, so YADE's step is not below the fluid's; the case at the thesis's
  # rock density is ch6_hydrofrac_scaling), linear damping 50 /s. DEM-type contacts: k_c =
  # 8e5 N/m per m (overlap < 5 % of a particle radius at 40 kPa), 10 % of critical normal
  # damping, tangential dashpot 2 mu (no-slip drag). Side walls push with 1 kPa.
  # Viscosity series (thesis: 12 runs 1e-3 .. 5 Pa s): 1-2-5 steps; seeds 2, 3 at the four
  # viscosities of Fig 6-14 (the trend claims need seed scatter).
  ch6_hydrofrac:
    family: sph_hydrofrac
    base:
      seed: 1
      packing: {width: 0.05, height: 0.05, r_min: 5.0e-4, r_max: 1.0e-3}
      pump: {notch_width: 0.004, notch_depth: 0.0075, column_height: 0.03,
             piston_speed: 0.05, ramp_time: 0.01, travel: 0.02, frame_steps: 1000,
             aspect_fraction: 0.8}
      fluid: {viscosity: 0.5, density: 1000.0, tait_b: 1.013e+5, dx: 5.0e-4, h_over_dx: 1.0,
              viscosity_model: morris, dt_factor: 1.0, band_every: 5, density_band: 0.1,
              pressure_floor: 0.0, cavitation: true, lj_d: 10.0}
      coupling: {stiffness: 8.0e+5, damping_ratio: 0.1, drag_factor: 2.0}
      material: {bond_model: lsm_central, stiffness: 5.0e+6, break_strain: 1.0e-3,
                 density: 10000.0, damping: 50.0, bond_detection_factor: 1.05,
                 dt_factor: 0.7}
      loading: {confining_stress: 1000.0, wall_mass: 1.0, t0: 500, t1: 500}
      run: {steps: 1, record_every: 100, events_every: 100, snapshot_every: 1000,
            vtk_every: 0, checkpoint_every: 0, keep_checkpoints: 1, progress_seconds: 30,
            max_steps: 200000, max_wall_s: 3600,
            # a run a guard stops (e.g. the fluid's density band at quick, docs/results) is
            # this study's result: its claims are reported as not reproduced, with the cause
            keep_stopped: true}
      guards: {max_speed: 5.0}
    presets:
      # CI: a 2 x 2 cm block (~290 discs), notch 3 x 5 mm, piston at 10 cm/s, 4 mm travel:
      # ~4800 steps
      smoke:
        packing: {width: 0.02, height: 0.02, r_min: 4.0e-4, r_max: 8.0e-4}
        pump: {notch_width: 0.003, notch_depth: 0.005, column_height: 0.012,
               piston_speed: 0.1, ramp_time: 0.005, travel: 0.004, frame_steps: 250}
        fluid: {dx: 1.0e-3}
        material: {dt_factor: 0.8}
        # tip frames every 250 steps: ~19 frames over the ~4600-step smoke run
        run: {record_every: 50, snapshot_every: 500, progress_seconds: 5}
      # quick: dx = 1 mm, so the notch is 8 mm deep (a multiple of dx; tip at 42 mm)
      quick:
        pump: {notch_depth: 0.008}
        fluid: {dx: 1.0e-3}
      paper:
        packing: {r_min: 2.5e-4, r_max: 5.0e-4}
        fluid: {dx: 5.0e-4}
    preset_variants:
      smoke: [mu0.01.s1, mu0.5.s1]
    grids:
      - name: "mu{mu}.s{seed}"
        axes:
          mu: {key: fluid.viscosity,
               values: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0]}
          seed: {key: seed, values: [1]}
        preset_values:
          smoke: {mu: [0.01, 0.5]}
      - name: "mu{mu}.s{seed}"
        presets: [quick, paper]
        axes:
          mu: {key: fluid.viscosity, values: [0.001, 0.01, 0.1, 1.0]}
          seed: {key: seed, values: [2, 3]}

  # Issue 14 / thesis 6.4 (Figs 6-9 .. 6-11): three-layer boudinage, SPH matrix above and
  # below a brittle DEM layer (scenes/ch6_4.py; choices and reasons in docs/results/ch6_4.md).
  # SI, 2D per metre of depth. Layer 60 x 4 mm (random packing r 0.4-0.8 mm), matrix layers
  # 8 mm each (fluid dx = h = 1 mm on a square lattice), model 60 x 20 mm. Top and bottom walls
  # shorten the model at an initial engineering rate of 0.86 /s (eps_yy = 0.43, the thesis's
  # comparison state, after 0.5 s), side walls push with 2 Pa. Fluid: rho 1000 (no density
  # scaling), thesis B = 1.013e5 Pa. Layer: LSM central bonds k = 5e3 N/m per m breaking at
  # 0.1 % strain (tensile strength ~5 Pa, of the order of the matrix's viscous drag on a
  # layer 15 times longer than thick at mu = 0.5..10 Pa s), density 2500, damping 20 /s.
  # Viscosity series mu = 0.5, 1, 2, 5, 10 Pa s x 3 packing seeds (the block-count claims).
  ch6_boudinage:
    family: sph_boudinage
    base:
      seed: 1
      packing: {width: 0.06, height: 0.004, r_min: 4.0e-4, r_max: 8.0e-4}
      geometry: {matrix_thickness: 0.008}
      fluid: {viscosity: 1.0, density: 1000.0, tait_b: 1.013e+5, dx: 1.0e-3, h_over_dx: 1.0,
              viscosity_model: morris, dt_factor: 1.0, band_every: 5, density_band: 0.1,
              pressure_floor: 0.0, cavitation: true, coupling_interval: 8}
      coupling: {stiffness: 2000.0, wall_stiffness: 2000.0, damping_ratio: 0.1,
                 drag_factor: 2.0}
      material: {bond_model: lsm_central, stiffness: 5000.0, break_strain: 1.0e-3,
                 density: 2500.0, damping: 20.0, bond_detection_factor: 1.05, dt_factor: 0.7}
      loading: {strain_rate: 0.86, final_strain: 0.43, ramp_time: 0.01,
                confining_stress: 2.0, wall_mass: 0.01}
      run: {steps: 1, record_every: 100, events_every: 100, snapshot_every: 1000,
            vtk_every: 0, checkpoint_every: 0, keep_checkpoints: 1, progress_seconds: 30,
            max_steps: 200000, max_wall_s: 3600,
            # a run a guard stops (e.g. the fluid's density band at quick, docs/results) is
            # this study's result: its claims are reported as not reproduced, with the cause
            keep_stopped: true}
      guards: {max_speed: 5.0}
    presets:
      # CI: a 20 x 3.2 mm layer between 4 mm matrix layers, to eps_yy = 0.1
      smoke:
        packing: {width: 0.02, height: 0.0032}
        geometry: {matrix_thickness: 0.004}
        loading: {final_strain: 0.1}
        run: {record_every: 50, snapshot_every: 500, progress_seconds: 5}
      paper:
        packing: {width: 0.12, height: 0.006, r_min: 2.5e-4, r_max: 5.0e-4}
        geometry: {matrix_thickness: 0.012}
        fluid: {dx: 5.0e-4}
    preset_variants:
      smoke: [mu1.s1, mu10.s1]
    grids:
      - name: "mu{mu}.s{seed}"
        axes:
          mu: {key: fluid.viscosity, values: [0.5, 1.0, 2.0, 5.0, 10.0]}
          seed: {key: seed, values: [1, 2, 3]}
        preset_values:
          smoke: {mu: [1.0, 10.0], seed: [1]}
