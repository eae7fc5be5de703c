#!/usr/bin/env bash
# Sensitivity of the calibrated full model to the sidewall modelling choices (issue 12, item 2):
# for each case, `tyrering calibrate` (Section 4.1: k_a, k_theta, k_3 until the damped axial,
# torsion and (1,0) frequencies match Table 4) on the cyclic path, then `tyrering modes --damped`
# of the calibrated model; scripts/sidewall_study_tables.py turns the JSON into the Markdown
# tables of docs/sidewall.md.
#
#   scripts/sidewall_study.sh [OUT_DIR]      (default target/sidewall_study; ~15 cases, 5-30 s each)
#
# Needs a release build (`cargo build --release`).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="$here/target/release/tyrering"
out="${1:-$here/target/sidewall_study}"
mkdir -p "$out"
[ -x "$bin" ] || { echo "build first: cargo build --release" >&2; exit 2; }

# name | --set arguments (space separated)
cases=(
  "default|"
  "paper-split-1.2kg|sidewall.mass=1.2 sidewall.bead_mass=0 sidewall.ring_mass_fraction=0.5"
  "mass-0|sidewall.mass=0"
  "mass-1|sidewall.mass=1"
  "mass-2|sidewall.mass=2"
  "mass-3|sidewall.mass=3"
  "wall-all-on-rim|sidewall.ring_mass_fraction=0"
  "wall-half-half|sidewall.ring_mass_fraction=0.5"
  "wall-all-on-ring|sidewall.ring_mass_fraction=1"
  "all-half-half|sidewall.bead_mass=0 sidewall.ring_mass_fraction=0.5"
  "band|sidewall.placement=band"
  "distributed|sidewall.placement=distributed"
  "no-edge-tension|prestress.axial_edge_tension=0"
  "mitc4|mesh.shell_formulation=mitc4"
)

for c in "${cases[@]}"; do
  name="${c%%|*}"
  sets="${c#*|}"
  args=()
  for s in $sets; do args+=(--set "$s"); done
  start=$(date +%s.%N)
  "$bin" calibrate --quiet "${args[@]}" --json "$out/$name.calibrate.json" \
    --write-config "$out/$name.calibrated.toml" > "$out/$name.calibrate.txt"
  "$bin" modes --quiet --damped --config "$out/$name.calibrated.toml" \
    --json "$out/$name.modes.json" > "$out/$name.modes.txt"
  end=$(date +%s.%N)
  printf '%-20s %6.1f s  %s\n' "$name" "$(echo "$end - $start" | bc)" "$sets"
done
# where the k_3 update comes from: the (1,0) mode with the analytical (Table 5) stiffness,
# step by step from the analytical ring of Eq. 21 to the full model
steps=(
  "ring-distributed-massless|ring-only|sidewall.placement=distributed sidewall.mass=0"
  "ring-edges-massless|ring-only|sidewall.mass=0"
  "ring-edges-paper-mass|ring-only|sidewall.mass=1.2 sidewall.bead_mass=0 sidewall.ring_mass_fraction=0.5"
  "ring-edges-default-mass|ring-only|"
  "rigid-wheel-default-mass|rigid-wheel|"
  "no-cavity-default-mass|no-cavity|"
  "full-default-mass|full|"
)
for c in "${steps[@]}"; do
  IFS='|' read -r name variant sets <<< "$c"
  args=()
  for s in $sets; do args+=(--set "$s"); done
  "$bin" modes --quiet --variant "$variant" "${args[@]}" --count 12 \
    --json "$out/step-$name.modes.json" > "$out/step-$name.modes.txt"
  echo "step $name ($variant) $sets"
done
python3 "$here/scripts/sidewall_study_tables.py" "$out" > "$out/tables.md"
echo "tables: $out/tables.md"
