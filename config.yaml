# Reproduction of Komoroczi (2014). `preset` picks the fidelity of every scene:
#   smoke  - CI: seconds per scene;  quick - default: the whole reproduction on 2 cores in about
#   40 minutes;  paper - the thesis's own sizes.
# Override from the command line: snakemake --cores 2 --config preset=smoke
# The catalogue of scenes is in the files below, one per chapter (or calibration). A scene = a
# family (how it is built: the Family objects of scenes/, listed by scenes.registry) +
# parameters (`base`), changed per preset (`presets`) and per variant (`variants`, or `grids`
# that generate them); the resolved spec of each run is written to
# results/runs/<preset>/<scene>/<variant>/spec.json. Add your own study as a scene in one of
# these files, in a new file listed here, or with --configfile. Validated against
# workflow/schemas/config.schema.yaml before any job starts (workflow/specs.py).
preset: quick
threads_per_run: 1
include:
  - config/calibration.yaml
  - config/ch6.yaml
  - config/ch7.yaml
  - config/ch8.yaml
