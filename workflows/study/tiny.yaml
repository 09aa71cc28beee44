# The tiny sweep (tests/scripts/study_sweep.sh, locally and through Slurm): every rule and every part of
# the study on 250-disc specimens sheared to 3 % (about 12 s a run on one core), nine biaxial jobs of
# which one is refused on purpose, so that a failure is reported while the others finish.
name: tiny sweep
out: out/study-tiny
report: ""                  # empty: OUT/report.md
bin: build/examples
threads: 1
checkpoint_every: 0
sizes: [250]
seeds: [1]
strain_rates: [0.0625]
max_strain: 0.03            # reaches C (2 %), not D or E
policies:
  calibrated: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
envelopes:
  - confining: [5.0e+5, 1.0e+6]
    conditions:             # (T K, sigma_w Pa)
      - [274, 1.0e+7]
      - [283, 1.0e+7]
  - seeds: [2]              # a second specimen: the report's seed scatter
    confining: [5.0e+5, 1.0e+6]
    conditions: [[274, 1.0e+7]]
map:
  confining: 1.0e+6
  temperatures: [274, 283]
  water_pressures: [5.0e+6, 1.0e+7]
bands: {confining: 1.0e+6, conditions: [[274, 1.0e+7]]}   # the envelope's run at 1 MPa, its pictures kept
runs:
  - {temperature: 400, water_pressure: 1.0e+7, confining: 1.0e+6, why: "deliberate failure: T outside 200-330 K"}
band_state: E
band_states: C
resources:
  biaxial: {mem_mb: 200, runtime: 5}
  localization: {mem_mb: 200, runtime: 5}
  envelope: {mem_mb: 100, runtime: 2}
