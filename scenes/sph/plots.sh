#!/usr/bin/env bash
# Regenerates the SPH validation data and plots (lib/sph/README.md):
#   reference_data/sph/*.csv         fsq-sph-validate data    (about 20 min of CPU on one core)
#   reference_data/sph/table2_drift.* fsq-sph-validate table2  (about 15 s)
#   plots/sph_*.{png,svg}            gnuplot plots/sph_*.gp
# Usage: scenes/sph/plots.sh [BUILD_DIR] [--plots-only]   (BUILD_DIR default build/release,
# configured with cmake --preset release and built with --target fsq-sph-validate)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
if [ "${2:-}" != "--plots-only" ]; then
  "$build/apps/sph/fsq-sph-validate" data --out reference_data/sph
  "$build/apps/sph/fsq-sph-validate" table2 --out reference_data/sph
fi
cd plots
for gp in sph_*.gp; do
  gnuplot "$gp"
done
