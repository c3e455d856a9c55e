#!/usr/bin/env bash
# dfsi-run killed with SIGKILL halfway and started again with --restart ends with the trajectory
# and loads of a run that was never stopped: every number of every row within 1e-12 relative.
#   usage: dfsi_run_restart.sh <dfsi-run> <scene.toml> <scratch folder> [end time]
set -euo pipefail
run=$1 scene=$2 scratch=$3
end=()
if (($# > 3)); then end=(--end "$4"); fi
rm -rf "$scratch" && mkdir -p "$scratch"
# both runs take the same FFTW plans: FFTW_MEASURE may plan differently in two processes
"$run" "${end[@]}" --output "$scratch/whole" --fft-wisdom "$scratch/wisdom" "$scene" > "$scratch/whole.log" 2>&1

"$run" "${end[@]}" --output "$scratch/killed" --fft-wisdom "$scratch/wisdom" --checkpoint-seconds 0.5 "$scene" > "$scratch/killed.log" 2>&1 &
pid=$!
# kill it once it has written a checkpoint and gone on for a while after it
for _ in $(seq 600); do [ -f "$scratch/killed/checkpoint" ] && break; sleep 0.1; done
sleep 1.5
kill -9 "$pid" 2>/dev/null || { echo "the run ended before it could be killed"; exit 1; }
wait "$pid" 2>/dev/null || true
[ -f "$scratch/killed/checkpoint" ] || { echo "no checkpoint was written"; exit 1; }
rows_at_kill=$(wc -l < "$scratch/killed/trajectory.csv")
"$run" "${end[@]}" --output "$scratch/killed" --fft-wisdom "$scratch/wisdom" --restart "$scene" > "$scratch/restart.log" 2>&1
grep "restarted from" "$scratch/restart.log"

for series in trajectory loads; do
  awk -F, -v rows_at_kill="$rows_at_kill" -v series="$series" '
    NR == FNR { whole[FNR] = $0; n = FNR; next }
    { m = FNR; if (FNR == 1) next
      split(whole[FNR], a, ","); for (i = 1; i <= NF; ++i) {
        d = a[i] - $i; if (d < 0) d = -d; s = a[i] < 0 ? -a[i] : a[i]; if (s < 1) s = 1
        if (d / s > worst) worst = d / s } }
    END { printf "%s: rows: %d uninterrupted, %d restarted; largest relative difference %.3g\n", series, n - 1, m - 1, worst
          exit !(n == m && n > rows_at_kill && worst <= 1e-12) }' "$scratch/whole/$series.csv" "$scratch/killed/$series.csv"
done
echo "the trajectory had $((rows_at_kill - 1)) rows when the run was killed"
