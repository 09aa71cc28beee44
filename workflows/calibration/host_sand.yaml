# The host sand of the calibration screen (workflows/calibration/screen.yaml): the same specimens
# (1,500 discs, seeds 1-3) and loading, no bonds, at sigma_3' = 0.5 / 1 / 2 MPa, to 6 %. What the
# bonds add to q at each confining pressure is the bonded run's q less this one's (issue #36, item 5).
# Run with: bash benchmarks/calibration/screen.sh workflows/calibration/host_sand.yaml
name: host sand of the calibration screen (1,500 discs, 3 seeds, no bonds)
out: out/calibration/host_sand
keep: benchmarks/results/calibration/screen
report: ""
bin: build/examples
threads: 1
checkpoint_every: 0.01
max_strain: 0.06
sizes: [1500]
seeds: [1, 2, 3]
loadings:
  small_increments: {loading: equilibrium, move: affine, strain-increment: 2.5e-5, max-increment: 2.0e-4,
                     sample-strain: 2.0e-4, consolidation-rate: 0.03125}
policies:
  host_sand: {no-bonds: true}
envelopes:
  confining: [5.0e+5, 1.0e+6, 2.0e+6]
  conditions: [[274, 1.0e+7]]     # T and sigma_w do not enter without bonds
runs: []
band_state: E
band_states: D
cost:
  seconds_per_disc_step: 4.2e-8
  shear_steps_to_10_percent: {1500: 3.63e+6}
  seconds_per_disc_before_shear: 0.01
resources:
  biaxial: {mem_mb: 500, runtime: 30}
  localization: {mem_mb: 500, runtime: 10}
  envelope: {mem_mb: 100, runtime: 2}
