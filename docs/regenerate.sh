#!/usr/bin/env bash
# Regenerates every picture under docs/ from the examples (about a minute in release mode).
set -euo pipefail
cd "$(dirname "$0")/.."
for example in basic_estimator box_estimator direct_lighting inversion convergence_plot; do
  cargo run --release --quiet --example "$example"
done
