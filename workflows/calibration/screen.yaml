# The calibration screen of issue #36 (docs/calibration.md): the bond law's open choices under the
# converged loading, 1,500 discs, three seeds, 274 K and 283 K at 10 MPa, sigma_3' = 0.5 / 1 / 2 MPa,
# sheared to 6 %. Run it with benchmarks/calibration/screen.sh (one candidate at a time, so that a
# stopped screen leaves whole candidates); every finished run is kept under `keep`.
name: calibration screen (1,500 discs, 3 seeds)
out: out/calibration/screen
keep: benchmarks/results/calibration/screen
report: ""
bin: build/examples
threads: 1
checkpoint_every: 0.01
max_strain: 0.06             # the residual is the mean q over 3-6 % (spec section 9)
sizes: [1500]
seeds: [1, 2, 3]
loadings:                    # the study's small increments; the bonded specimen confined at 0.03125 1/s
  small_increments: {loading: equilibrium, move: affine, strain-increment: 2.5e-5, max-increment: 2.0e-4,
                     sample-strain: 2.0e-4, consolidation-rate: 0.03125}
policies:                    # the candidates, in the order the screen runs them (screen.sh)
  today: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: consolidate_then_bond}
  btc_stiff: {phase: paper, post-failure: stiff_debris, thickness: bridge, bond-order: bond_then_consolidate}
  btc_caps: {phase: paper, post-failure: residual_caps, thickness: bridge, bond-order: bond_then_consolidate}
  btc_eq5a: {phase: paper, post-failure: eq5a, thickness: bridge, bond-order: bond_then_consolidate}
  ctb_caps: {phase: paper, post-failure: residual_caps, thickness: bridge, bond-order: consolidate_then_bond}
  btc_stiff_lcr: {phase: paper, post-failure: stiff_debris, thickness: constant, lmin: 6.0e-4, bond-order: bond_then_consolidate}
envelopes:
  confining: [5.0e+5, 1.0e+6, 2.0e+6]
  conditions: [[274, 1.0e+7], [283, 1.0e+7]]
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
