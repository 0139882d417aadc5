# Monte Carlo of the VTOL escape envelope: 100,000 random failure scenarios of the lift-fan
# aircraft (AFFDL-TR-70-1 Section IV.1) anywhere in the VTOL envelope, with model
# dispersions, for the probability of an earthward ejection and the distributions of the
# crew-escape metrics (docs/metrics.md, docs/sweep-output.md).
#
#   vtolesc sweep sweeps/mc-vtol.yaml --out out/mc-vtol [--resume]   # ~12 min on 2 cores
#   mpirun -n K vtolesc sweep sweeps/mc-vtol.yaml --out out/mc-vtol --resume
#
# Every sample (sampling: random, counter-based, seed below; one cell of 100,000
# replicates, so samples are independent and summary.json's Wilson intervals apply):
#   - initial condition: airspeed U(0, 80) kt, altitude U(0, 1000) ft, trimmed in VTOL
#     (pitch 0, N_G 100 %);
#   - failures: the base scenario lists the three VTOL failure kinds; each is present with
#     probability 0.6 (`enabled`), so all combinations occur (single, double, triple; 6.4 %
#     of samples have none and serve as the no-failure control, status ok, never
#     earthward in level trim):
#       failures[0] wing-fan loss: side right/left (1:1), onset U(0, 0.5) s, ramp U(0, 0.1)
#                   s, severity truncnormal(1, 0.15) on [0.5, 1];
#       failures[1] nose-fan hard-over: nose up/down (1:1), onset U(0, 0.5) s, severity
#                   truncnormal(1, 0.15) on [0.5, 1];
#       failures[2] engine out: 1 engine (p 0.8) or 2 (p 0.2), onset U(0, 0.5) s,
#                   spool-down U(0, 0.5) s;
#   - model dispersions (scale factors on the data of data/xv5a.yaml): gross weight
#     N(1, 0.03), the three moments of inertia N(1, 0.05) each, roll damping cl_p,
#     yaw damping cn_r and pitch damping cm_q N(1, 0.10), wing-fan power N(1, 0.03);
#   - 3 s of flight, critical times 0.15, 0.3, 0.5, 1 and 2 s (summary.json gives the
#     earthward-ejection probability at each).
# A normal dispersion can, rarely, leave a data range: that sample is a `bad_data` row
# with the reason, and the sweep goes on.
# SPDX-License-Identifier: GPL-3.0-or-later
name: mc-vtol
scenario:
  aircraft: default
  initial: {airspeed_kt: 40, altitude_ft: 200, load_factor_g: 1, mode: vtol}
  failures:
    - {kind: wing_fan_loss, side: right, onset_s: 0.0, severity: 1.0}
    - {kind: nose_fan_hardover, direction: nose_up, onset_s: 0.0, severity: 1.0}
    - {kind: engine_out, engines: 1, onset_s: 0.0}
  duration_s: 3.0
  critical_times_s: [0.15, 0.3, 0.5, 1.0, 2.0]
  load_limit_g: 9.0
seed: 19700101
sampling: random
samples_per_cell: 100000
chunk: 256
axes:
  - {field: initial.airspeed_kt, uniform: [0, 80]}
  - {field: initial.altitude_ft, uniform: [0, 1000]}
  # wing-fan loss
  - {field: failures.0.enabled, choice: [true, false], weights: [0.6, 0.4]}
  - {field: failures.0.side, choice: [right, left]}
  - {field: failures.0.onset_s, uniform: [0, 0.5]}
  - {field: failures.0.ramp_s, uniform: [0, 0.1]}
  - {field: failures.0.severity, truncnormal: {mean: 1, sd: 0.15, min: 0.5, max: 1}}
  # nose-fan hard-over
  - {field: failures.1.enabled, choice: [true, false], weights: [0.6, 0.4]}
  - {field: failures.1.direction, choice: [nose_up, nose_down]}
  - {field: failures.1.onset_s, uniform: [0, 0.5]}
  - {field: failures.1.severity, truncnormal: {mean: 1, sd: 0.15, min: 0.5, max: 1}}
  # engine out
  - {field: failures.2.enabled, choice: [true, false], weights: [0.6, 0.4]}
  - {field: failures.2.engines, choice: [1, 2], weights: [0.8, 0.2]}
  - {field: failures.2.onset_s, uniform: [0, 0.5]}
  - {field: failures.2.spooldown_s, uniform: [0, 0.5]}
  # model dispersions
  - {field: aircraft.mass.weight_lbf, scale: {normal: {mean: 1, sd: 0.03}}}
  - {field: aircraft.mass.ixx_slugft2, scale: {normal: {mean: 1, sd: 0.05}}}
  - {field: aircraft.mass.iyy_slugft2, scale: {normal: {mean: 1, sd: 0.05}}}
  - {field: aircraft.mass.izz_slugft2, scale: {normal: {mean: 1, sd: 0.05}}}
  - {field: aircraft.lateral.cl_p, scale: {normal: {mean: 1, sd: 0.10}}}
  - {field: aircraft.lateral.cn_r, scale: {normal: {mean: 1, sd: 0.10}}}
  - {field: aircraft.lateral.cm_q, scale: {normal: {mean: 1, sd: 0.10}}}
  - {field: aircraft.propulsion.fan_power_ftlbf_s, scale: {normal: {mean: 1, sd: 0.03}}}
