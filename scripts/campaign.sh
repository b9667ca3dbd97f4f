#!/usr/bin/env bash
# The campaign (issue 9, part 4): generate scenarios over every family x seed x robot, plan them
# all with `strider batch` (robust plan + both ZMP baselines, each plan re-checked), and print the
# per-family table. `make campaign` runs it; the summary lands in $OUT (default out/campaign).
#
#   scripts/campaign.sh [SEEDS] [JOBS]        (defaults: 13 seeds -> 8 x 13 x 2 = 208 scenarios, 2 jobs)
#
# BATCH_ARGS adds `strider batch` options, e.g. BATCH_ARGS="--plans 1 --time-limit 20" (the
# setting of the README's table).
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-13}
jobs=${2:-2}
out=${OUT:-out/campaign}
bin=${STRIDER:-target/release/strider}
rm -rf "$out"
mkdir -p "$out/scenarios"
families=$("$bin" generate --list | grep -E '^[a-z]+:' | cut -d: -f1)
for family in $families; do
  for robot in littledog hexapod; do
    for seed in $(seq 1 "$seeds"); do
      f="$out/scenarios/${family}-${robot}-${seed}.json"
      "$bin" generate "$family" --seed "$seed" --robot "$robot" -o "$f" >/dev/null
    done
  done
done
echo "generated $(ls "$out/scenarios" | wc -l) scenarios in $out/scenarios"
# shellcheck disable=SC2086
"$bin" batch "$out/scenarios" --jobs "$jobs" -o "$out" ${BATCH_ARGS:-}
