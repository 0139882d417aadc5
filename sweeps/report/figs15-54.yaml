# AFFDL-TR-70-1 Figs 15-54 (Section IV, failure analysis) as data: `vtolesc table`.
#   vtolesc table sweeps/report/figs15-54.yaml --out out/figs15-54 [--resume]
#   /usr/bin/python3 analysis/plot_figures.py out/figs15-54/figures.json
# Two sweeps (hover-80 kt VTOL cases, 200-650 kt conventional cases, both at 200 ft,
# 1.5 s, critical times 0.15, 0.3, 0.5 s) and one entry per figure: the sweep, the rows
# (where: axis: label), the x axis and the per-critical-time metric (a quantity of
# samples.csv's at<t>_* columns; altitude_loss_ft = -altitude_change_ft).
# Titles follow the report's list of figures. Where the list and the captions differ:
#   - Figs 41-46: the list gives altitude loss, climb rate, pitch angle, pitch angle (read:
#     pitch rate), bank angle, roll rate; the order here is the list's.
#   - Fig 53: the list says "C/P SIDE LOAD FACTOR", the caption "COCKPIT LOAD FAC.": the
#     cockpit side load factor (ncp_y_g) of a roll failure, as the list says.
#   - Fig 49: "PITCH ALTITUDE" in the list is the caption's pitch attitude.
# SPDX-License-Identifier: GPL-3.0-or-later
name: figs15-54
sweeps:
  vtol: figs15-46-vtol.yaml
  conv: figs47-54-conv.yaml
figures:
  - {number: 15, sweep: vtol, title: "VTOL TWO ENGINE FAILURE, ALTITUDE LOSS AT CRITICAL TIMES",
     where: {failures: dual-engine}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 16, sweep: vtol, title: "VTOL TWO ENGINE FAILURE, CLIMB RATE AT CRITICAL TIMES",
     where: {failures: dual-engine}, x: initial.airspeed_kt, metric: climb_rate_fps}
  - {number: 17, sweep: vtol, title: "VTOL TWO ENGINE FAILURE, PITCH ANGLE AT CRITICAL TIMES",
     where: {failures: dual-engine}, x: initial.airspeed_kt, metric: pitch_deg}
  - {number: 18, sweep: vtol, title: "VTOL TWO ENGINE FAILURE, PITCH RATE AT CRITICAL TIMES",
     where: {failures: dual-engine}, x: initial.airspeed_kt, metric: pitch_rate_rad_s}
  - {number: 19, sweep: vtol, title: "VTOL ONE ENGINE FAILURE, ALTITUDE LOSS AT CRITICAL TIMES",
     where: {failures: single-engine}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 20, sweep: vtol, title: "VTOL ONE ENGINE FAILURE, CLIMB RATE AT CRITICAL TIMES",
     where: {failures: single-engine}, x: initial.airspeed_kt, metric: climb_rate_fps}
  - {number: 21, sweep: vtol, title: "VTOL ONE ENGINE FAILURE, PITCH ANGLE AT CRITICAL TIMES",
     where: {failures: single-engine}, x: initial.airspeed_kt, metric: pitch_deg}
  - {number: 22, sweep: vtol, title: "VTOL ONE ENGINE FAILURE, PITCH RATE AT CRITICAL TIMES",
     where: {failures: single-engine}, x: initial.airspeed_kt, metric: pitch_rate_rad_s}
  - {number: 23, sweep: vtol, title: "VTOL LATERAL CONTROL FAILURE, ALTITUDE LOSS AT CRITICAL TIMES",
     where: {failures: wing-fan-loss}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 24, sweep: vtol, title: "VTOL LATERAL CONTROL FAILURE, CLIMB RATE AT CRITICAL TIMES",
     where: {failures: wing-fan-loss}, x: initial.airspeed_kt, metric: climb_rate_fps}
  - {number: 25, sweep: vtol, title: "VTOL LATERAL CONTROL FAILURE, BANK ANGLE AT CRITICAL TIMES",
     where: {failures: wing-fan-loss}, x: initial.airspeed_kt, metric: bank_deg}
  - {number: 26, sweep: vtol, title: "VTOL LATERAL CONTROL FAILURE, ROLL RATE AT CRITICAL TIMES",
     where: {failures: wing-fan-loss}, x: initial.airspeed_kt, metric: roll_rate_rad_s}
  - {number: 27, sweep: vtol, title: "VTOL LATERAL CONTROL PLUS ONE ENGINE FAILURE, ALTITUDE LOSS",
     where: {failures: wing-fan-loss-single-engine}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 28, sweep: vtol, title: "VTOL LATERAL CONTROL PLUS ONE ENGINE FAILURE, CLIMB RATE",
     where: {failures: wing-fan-loss-single-engine}, x: initial.airspeed_kt, metric: climb_rate_fps}
  - {number: 29, sweep: vtol, title: "VTOL LATERAL CONTROL PLUS ONE ENGINE FAILURE, BANK ANGLE",
     where: {failures: wing-fan-loss-single-engine}, x: initial.airspeed_kt, metric: bank_deg}
  - {number: 30, sweep: vtol, title: "VTOL LATERAL CONTROL PLUS ONE ENGINE FAILURE, ROLL RATE",
     where: {failures: wing-fan-loss-single-engine}, x: initial.airspeed_kt, metric: roll_rate_rad_s}
  - {number: 31, sweep: vtol, title: "VTOL LATERAL CONTROL PLUS ONE ENGINE FAILURE, PITCH ANGLE",
     where: {failures: wing-fan-loss-single-engine}, x: initial.airspeed_kt, metric: pitch_deg}
  - {number: 32, sweep: vtol, title: "VTOL LATERAL CONTROL PLUS ONE ENGINE FAILURE, PITCH RATE",
     where: {failures: wing-fan-loss-single-engine}, x: initial.airspeed_kt, metric: pitch_rate_rad_s}
  - {number: 33, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL FAILURE, ALTITUDE LOSS AT CRITICAL TIMES",
     where: {failures: nose-fan-hardover}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 34, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL FAILURE, CLIMB RATE AT CRITICAL TIMES",
     where: {failures: nose-fan-hardover}, x: initial.airspeed_kt, metric: climb_rate_fps}
  - {number: 35, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL FAILURE, PITCH ANGLE AT CRITICAL TIMES",
     where: {failures: nose-fan-hardover}, x: initial.airspeed_kt, metric: pitch_deg}
  - {number: 36, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL FAILURE, PITCH RATE AT CRITICAL TIMES",
     where: {failures: nose-fan-hardover}, x: initial.airspeed_kt, metric: pitch_rate_rad_s}
  - {number: 37, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL PLUS ONE ENGINE FAILURE, ALTITUDE LOSS",
     where: {failures: nose-fan-single-engine}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 38, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL PLUS ONE ENGINE FAILURE, CLIMB RATE",
     where: {failures: nose-fan-single-engine}, x: initial.airspeed_kt, metric: climb_rate_fps}
  - {number: 39, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL PLUS ONE ENGINE FAILURE, PITCH ANGLE",
     where: {failures: nose-fan-single-engine}, x: initial.airspeed_kt, metric: pitch_deg}
  - {number: 40, sweep: vtol, title: "VTOL LONGITUDINAL CONTROL PLUS ONE ENGINE FAILURE, PITCH RATE",
     where: {failures: nose-fan-single-engine}, x: initial.airspeed_kt, metric: pitch_rate_rad_s}
  - {number: 41, sweep: vtol, title: "VTOL LATERAL, LONGITUDINAL CONTROL PLUS SINGLE ENGINE FAILURE, ALTITUDE LOSS",
     where: {failures: triple}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 42, sweep: vtol, title: "VTOL LATERAL, LONGITUDINAL CONTROL PLUS SINGLE ENGINE FAILURE, CLIMB RATE",
     where: {failures: triple}, x: initial.airspeed_kt, metric: climb_rate_fps}
  - {number: 43, sweep: vtol, title: "VTOL LATERAL, LONGITUDINAL CONTROL PLUS SINGLE ENGINE FAILURE, PITCH ANGLE",
     where: {failures: triple}, x: initial.airspeed_kt, metric: pitch_deg}
  - {number: 44, sweep: vtol, title: "VTOL LATERAL, LONGITUDINAL CONTROL PLUS SINGLE ENGINE FAILURE, PITCH RATE",
     where: {failures: triple}, x: initial.airspeed_kt, metric: pitch_rate_rad_s}
  - {number: 45, sweep: vtol, title: "VTOL LATERAL, LONGITUDINAL CONTROL PLUS SINGLE ENGINE FAILURE, BANK ANGLE",
     where: {failures: triple}, x: initial.airspeed_kt, metric: bank_deg}
  - {number: 46, sweep: vtol, title: "VTOL LATERAL, LONGITUDINAL CONTROL PLUS SINGLE ENGINE FAILURE, ROLL RATE",
     where: {failures: triple}, x: initial.airspeed_kt, metric: roll_rate_rad_s}
  - {number: 47, sweep: conv, title: "LONGITUDINAL CONTROL FAILURE CONVENTIONAL FLIGHT, COCKPIT NORMAL LOAD FACTOR",
     where: {failures: stabilator-hardover}, x: initial.airspeed_kt, metric: ncp_z_g}
  - {number: 48, sweep: conv, title: "LONGITUDINAL CONTROL FAILURE CONVENTIONAL FLIGHT, ALTITUDE LOSS",
     where: {failures: stabilator-hardover}, x: initial.airspeed_kt, metric: altitude_loss_ft}
  - {number: 49, sweep: conv, title: "LONGITUDINAL CONTROL FAILURE CONVENTIONAL FLIGHT, PITCH ATTITUDE",
     where: {failures: stabilator-hardover}, x: initial.airspeed_kt, metric: pitch_deg}
  - {number: 50, sweep: conv, title: "LONGITUDINAL CONTROL FAILURE CONVENTIONAL FLIGHT, PITCH RATE",
     where: {failures: stabilator-hardover}, x: initial.airspeed_kt, metric: pitch_rate_rad_s}
  - {number: 51, sweep: conv, title: "LATERAL CONTROL FAILURE CONVENTIONAL FLIGHT, BANK ANGLE",
     where: {failures: aileron-hardover}, x: initial.airspeed_kt, metric: bank_deg}
  - {number: 52, sweep: conv, title: "LATERAL CONTROL FAILURE CONVENTIONAL FLIGHT, ROLL RATE",
     where: {failures: aileron-hardover}, x: initial.airspeed_kt, metric: roll_rate_rad_s}
  - {number: 53, sweep: conv, title: "LATERAL CONTROL FAILURE CONVENTIONAL FLIGHT, COCKPIT SIDE LOAD FACTOR",
     where: {failures: aileron-hardover}, x: initial.airspeed_kt, metric: ncp_y_g}
  - {number: 54, sweep: conv, title: "LATERAL CONTROL FAILURE CONVENTIONAL FLIGHT, ALTITUDE LOSS",
     where: {failures: aileron-hardover}, x: initial.airspeed_kt, metric: altitude_loss_ft}
