# Escape-envelope map of the VTOL regime: airspeed x altitude grids (hover to 80 kt in
# 2.5 kt steps, 0 to 1000 ft in 50 ft steps: 33 x 21 = 693 cells) for the report's
# right wing-fan loss and the triple failure (wing-fan loss + nose-fan hard-over nose up
# + one engine out), 3 s each: 1386 samples, about 10 s on 2 cores. For maps of
# t_earthward_s, t_bank90_s, at<t>_altitude_change_ft, ... over (airspeed, altitude)
# (analysis/plot_envelope.py reads DIR/samples.csv).
#   vtolesc sweep sweeps/envelope-vtol.yaml --out out/envelope-vtol
# SPDX-License-Identifier: GPL-3.0-or-later
name: envelope-vtol
scenario:
  aircraft: default
  initial: {airspeed_kt: 40, altitude_ft: 200, load_factor_g: 1, mode: vtol}
  failures:
    - {kind: wing_fan_loss, side: right, onset_s: 0.0}
  duration_s: 3.0
  critical_times_s: [0.15, 0.3, 0.5]
  load_limit_g: 9.0
chunk: 64
axes:
  - field: failures
    sets:
      # sweeps/report/vtol-46kt-wing-fan-loss.yaml
      wing-fan-loss: [{kind: wing_fan_loss, side: right, onset_s: 0.0, severity: 1.0}]
      # sweeps/report/vtol-46kt-triple.yaml
      triple:
        - {kind: wing_fan_loss, side: right, onset_s: 0.0}
        - {kind: nose_fan_hardover, direction: nose_up, onset_s: 0.0}
        - {kind: engine_out, engines: 1, onset_s: 0.0}
  - {field: initial.airspeed_kt, range: [0, 80, 2.5]}
  - {field: initial.altitude_ft, range: [0, 1000, 50]}
