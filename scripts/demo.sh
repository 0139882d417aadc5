#!/usr/bin/env bash
# The main job, from a fresh Debian 12 machine: install, build, then
#   1. the report's summary figures, Figs 15-54 (sweeps/report/figs15-54.yaml): one CSV
#      per figure, an index and (with matplotlib) a PNG per figure;
#   2. an escape-envelope map: time to earthward ejection tilt over airspeed x altitude
#      after a wing-fan loss (sweeps/envelope-vtol.yaml);
#   3. the 46 kt wing-fan loss as a time history with its crew-escape metrics, and the
#      hover / 46 / 80 kt cases plotted in the style of the report's Appendix II.
# Re-running reuses finished sweeps (--resume). Takes a few minutes on 2 cores.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
V=build/vtolesc
# Debian's python3 (with python3-matplotlib), not a python3 that may shadow it on PATH
PY=/usr/bin/python3
plots=0
if "$PY" -c "import matplotlib, numpy" 2>/dev/null; then plots=1; fi

# 1. Figs 15-54
$V table sweeps/report/figs15-54.yaml --out out/figs15-54 --resume
[ "$plots" = 1 ] && "$PY" analysis/plot_figures.py out/figs15-54/figures.json

# 2. envelope map
$V sweep sweeps/envelope-vtol.yaml --out out/envelope-vtol --resume
if [ "$plots" = 1 ]; then
  "$PY" analysis/plot_envelope.py out/envelope-vtol/samples.csv \
    --x initial.airspeed_kt --y initial.altitude_ft --metric t_earthward_s \
    --where failures=wing-fan-loss --threshold 0.9 --agg min \
    --title "Right wing-fan loss: time to earthward ejection tilt (s)" \
    --out out/envelope-vtol/t_earthward_wing-fan-loss
fi

# 3. time histories
for s in vtol-hover-wing-fan-loss vtol-46kt-wing-fan-loss vtol-80kt-wing-fan-loss; do
  $V run sweeps/report/$s.yaml --out out/$s.csv --metrics out/$s.json
done
if [ "$plots" = 1 ]; then
  "$PY" analysis/plot_appendix2.py out/vtol-hover-wing-fan-loss.csv \
    out/vtol-46kt-wing-fan-loss.csv out/vtol-80kt-wing-fan-loss.csv \
    --label HOVER --label "46 KT" --label "80 KT" \
    --title "CONTROL FAILURES, WING FAN LOSS" --out out/appendix2
fi

echo
what="a CSV per figure"; [ "$plots" = 1 ] && what="a CSV and a PNG per figure"
echo "demo: the report's Figs 15-54:   $(pwd)/out/figs15-54/index.md ($what)"
echo "demo: envelope map (samples):    $(pwd)/out/envelope-vtol/samples.csv, summary.json"
[ -f out/envelope-vtol/t_earthward_wing-fan-loss.png ] &&
  echo "demo: envelope map (plot):       $(pwd)/out/envelope-vtol/t_earthward_wing-fan-loss.png"
echo "demo: 46 kt wing-fan loss:       $(pwd)/out/vtol-46kt-wing-fan-loss.csv and .json"
[ -d out/appendix2 ] && echo "demo: Appendix II-style plots:   $(pwd)/out/appendix2/"
[ "$plots" = 1 ] || echo "demo: (no plots: /usr/bin/python3 lacks matplotlib or numpy)"
exit 0
