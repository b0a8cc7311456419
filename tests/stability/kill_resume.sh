#!/usr/bin/env bash
# A killed run loses nothing (issue 8): runs SCENE with sinkhole-run three ways and compares the
# results bit for bit (timeseries.csv, and summary.json without its wall-clock lines):
#   ref      uninterrupted, 1 thread;
#   killed   SIGKILLed once its second checkpoint is on disk, then `--resume`d to the end;
#   threads  uninterrupted, 2 threads.
# With RESERVOIR_AREA (m^2) and INTERVAL (s, darcy.interval) it also checks the falling water level
# of the reference run (Eqs. 3.6/4.8, the level above the sand): at each exchange the level drops
# by the previous interval's outflow over the area (0.1%: an interval is a whole number of steps).
# Usage: kill_resume.sh SINKHOLE_RUN WORK SCENE [RESERVOIR_AREA INTERVAL]
set -u
exe=$1 work=$2 scene=$3 area=${4:-} interval=${5:-}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
"$exe" "$scene" --out ref --threads 1 --quiet >ref.log 2>&1 || fail "the reference run failed: $(tail -3 ref.log)"
"$exe" "$scene" --out killed --threads 1 --quiet >killed.log 2>&1 &
pid=$!
seen=0 last=""
for _ in $(seq 1 6000); do                    # up to 10 minutes
  kill -0 "$pid" 2>/dev/null || break
  if [[ -f killed/checkpoint.bin ]]; then
    stamp=$(stat -c '%i %y' killed/checkpoint.bin 2>/dev/null)
    if [[ "$stamp" != "$last" ]]; then seen=$((seen + 1)); last=$stamp; fi
    if ((seen >= 2)); then break; fi
  fi
  sleep 0.1
done
kill -0 "$pid" 2>/dev/null || fail "the run ended before it could be killed (make the scene longer)"
[[ -f killed/summary.json ]] && fail "the run finished before it could be killed"
kill -KILL "$pid"; wait "$pid" 2>/dev/null
echo "killed pid $pid after checkpoint $seen"
"$exe" --resume killed --quiet >resume.log 2>&1 || fail "--resume failed: $(tail -3 resume.log)"
"$exe" "$scene" --out threads --threads 2 --quiet >threads.log 2>&1 || fail "the 2-thread run failed: $(tail -3 threads.log)"
strip() { grep -Ev '"(wall_seconds|particle_steps_per_s)"' "$1"; }
status=0
for run in killed threads; do
  for f in timeseries.csv summary.json; do
    [[ -f $run/$f ]] || { echo "FAIL: $run/$f missing"; status=1; continue; }
  done
  cmp -s ref/timeseries.csv "$run/timeseries.csv" || { echo "FAIL: $run/timeseries.csv differs from the uninterrupted run"; status=1; }
  diff <(strip ref/summary.json) <(strip "$run/summary.json") >/dev/null || { echo "FAIL: $run/summary.json differs"; diff <(strip ref/summary.json) <(strip "$run/summary.json") | head; status=1; }
done
((status == 0)) && echo "kill/resume and 1 vs 2 threads: bit-identical ($(wc -l <ref/timeseries.csv) rows)"
if [[ -n $area ]]; then
  # columns: t, sand_rate, water_rate, water_level; the rate and level of a row are the last exchange's
  awk -F, -v A="$area" -v dt="$interval" 'NR > 2 && $4 != h { n++; e = ((h - $4) * A - q * dt) / (q * dt); if (e < 0) e = -e;
      if (e > worst) worst = e; drop += h - $4 }
    NR > 1 { q = $3; h = $4 }
    END { printf "water level: %d drops, %.3f mm in all, worst against outflow x interval / area %.2g\n", n, drop * 1e3, worst;
          exit !(n >= 5 && worst < 1e-3) }' ref/timeseries.csv || { echo "FAIL: the water level does not follow the outflow"; status=1; }
fi
exit $status
