#!/usr/bin/env bash
# Optional campaign (not run by `make test`): `strider solve` on CBLIB instances that cannot be
# committed (CBLIB states no redistribution licence). Download the files yourself from CBLIB,
# gunzip them into DIR, then run
#
#   instances/optional.sh DIR [BACKEND...]     # default backends: outer-approximation branch-and-bound
#
# Each line prints the instance, the backend, the status, the objective and the time, and the
# reference value where one is listed below ("-" where this script knows none).
set -u
dir=${1:?usage: instances/optional.sh DIR [BACKEND...]}
shift
backends=("$@")
[ ${#backends[@]} -eq 0 ] && backends=(outer-approximation branch-and-bound)
limit=${TIME_LIMIT:-120}
bin=${STRIDER:-target/release/strider}
# name  reference optimum ("-": unknown to this script)
instances=(
  "sssd-strong-15-4 -"
  "sssd-strong-20-4 -"
  "syn10m -"
  "syn15m -"
  "2x3_3bars -"
  "2x4_3bars -"
)
for entry in "${instances[@]}"; do
  read -r name ref <<<"$entry"
  file="$dir/$name.cbf"
  if [ ! -f "$file" ]; then
    echo "$name: not found in $dir (skipped)"
    continue
  fi
  for b in "${backends[@]}"; do
    out=$("$bin" solve "$file" --backend "$b" --time-limit "$limit" 2>&1)
    status=$(awk '$1=="status"{print $2}' <<<"$out")
    obj=$(awk '$1=="objective"{print $2}' <<<"$out")
    time=$(awk '$1=="time"{print $2}' <<<"$out")
    echo "$name $b: status=${status:-error} objective=${obj:--} time=${time:--}s reference=$ref"
  done
done
