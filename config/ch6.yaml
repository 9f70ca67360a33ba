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
