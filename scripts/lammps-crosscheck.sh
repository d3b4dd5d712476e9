#!/usr/bin/env bash
# The same settled column, the same constant-velocity compression and the
# same pulse, run by the project's engine and by LAMMPS (docs/lammps.md):
# prints both front speeds v_w and their difference, both pulse peak speeds
# and energy losses, the time per particle-step of both, and writes the
# per-slice P_yy profiles of both to CSV (and an SVG overlay with gnuplot).
#
#   scripts/lammps-crosscheck.sh [SAMPLE.h5] [OUTPUT_DIR]
#
# Defaults: data/dem/column_1kPa.h5 (the engine's 3120-sphere 1 kPa bed),
# runs/lammps/crosscheck. Environment: IMPACT (default build/impact), LMP
# (default lmp), SPEED (0.5 m/s), COMPRESSION_S (0.004 s), PULSE_S (0.012 s),
# DT (2e-7 s). Both engines run on one core; the engine starts from the
# state export-lammps writes for it (--engine-sample: the same positions and
# velocities with the tangential springs unloaded, as LAMMPS must start).
set -euo pipefail
impact=${IMPACT:-build/impact}
lmp=${LMP:-lmp}
sample=${1:-data/dem/column_1kPa.h5}
out=${2:-runs/lammps/crosscheck}
speed=${SPEED:-0.5}
compression_s=${COMPRESSION_S:-0.004}
pulse_s=${PULSE_S:-0.012}
dt=${DT:-2e-7}
mkdir -p "$out"
engine_sample="$out/engine_sample.h5"

now() { date +%s.%N; }
ns_per_particle_step() {  # seconds steps spheres
  awk -v t="$1" -v n="$2" -v s="$3" 'BEGIN { printf "%.1f", 1e9 * t / (n * s) }'
}

declare -A lammps_ns engine_ns
for kind in compression pulse; do
  duration=$compression_s
  [[ $kind == pulse ]] && duration=$pulse_s
  echo "== $kind at $speed m/s for $duration s (dt = $dt s)"
  log=$("$impact" dem export-lammps --sample "$sample" --output-dir "$out/lammps_$kind" \
    --kind "$kind" --speed "$speed" --duration "$duration" --time-step "$dt" \
    --engine-sample "$engine_sample" --run --lmp "$lmp" --output "$out/lammps_$kind.h5")
  echo "$log" | sed 's/^/  lammps: /'
  spheres=$(echo "$log" | sed -n 's/.*: \([0-9]*\) spheres, .*/\1/p' | head -1)
  lammps_ns[$kind]=$(echo "$log" | sed -n 's/.*: \([0-9.e+-]*\) ns per particle-step/\1/p')
  steps=$(awk -v d="$duration" -v dt="$dt" 'BEGIN { printf "%d", d / dt + 0.5 }')
  start=$(now)
  "$impact" dem run --sample "$engine_sample" --kind "$kind" --speed "$speed" \
    --duration "$duration" --time-step "$dt" --threads 1 --output "$out/engine_$kind.h5" \
    2>/dev/null | sed 's/^/  engine: /'
  seconds=$(awk -v a="$start" -v b="$(now)" 'BEGIN { print b - a }')
  engine_ns[$kind]=$(ns_per_particle_step "$seconds" "$steps" "$spheres")
  "$impact" dem compare-runs "$out/engine_$kind.h5" "$out/lammps_$kind.h5" \
    --csv "$out/pyy_$kind.csv" | sed 's/^/  /'
done

echo "== time per particle-step, one core, $(nproc) cores here, measurements included"
printf '  %-12s %12s %12s\n' run engine_ns lammps_ns
for kind in compression pulse; do
  printf '  %-12s %12s %12s\n' "$kind" "${engine_ns[$kind]}" "${lammps_ns[$kind]}"
done

if command -v gnuplot >/dev/null; then
  for kind in compression pulse; do
    gnuplot <<GP
set terminal svg size 800,500
set output "$out/pyy_$kind.svg"
set datafile separator ","
set key top left
set xlabel "height above the bottom wall [m]"
set ylabel "P_yy [Pa]"
set title "$kind at $speed m/s: engine (lines) and LAMMPS (points), $(basename "$sample")"
plot "$out/pyy_$kind.csv" using 2:3 every ::1 with lines lc rgb "#1f77b4" title "engine", \
     "" using 2:4 every ::1 with points pt 6 ps 0.5 lc rgb "#d62728" title "LAMMPS"
GP
    echo "wrote $out/pyy_$kind.svg"
  done
fi
