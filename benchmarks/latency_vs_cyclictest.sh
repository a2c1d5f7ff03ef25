#!/usr/bin/env bash
# Runs bench_realtime_latency and cyclictest AT THE SAME TIME, with the same interval (40 ms), the
# same SCHED_FIFO priority and the same duration, and prints both wake-up latency figures side by
# side. Both measure wake-up time minus the absolute deadline (REALTIME_GAZE_TRACKING.md 1.8);
# cyclictest's figure is a lower bound for an application thread (LF wiki "cyclictest limitations").
# cyclictest holds /dev/cpu_dma_latency at 0 us while it runs; that request is system-wide, so the
# benchmark, running at the same time, gets the same C-state treatment.
#
# MODE "loaded" measures under load: the GUI plotting trials (bench_gui_stall --seconds: the real main
# window running drinking trials on the virtual patient in real time, under xvfb-run when it is installed,
# else offscreen) plus two CPU hogs (busy shell loops, SCHED_OTHER), started before and stopped after the
# measurement. The GUI's own 25 Hz trial loop is a third SCHED_FIFO thread then, as at the bedside.
#
#   benchmarks/latency_vs_cyclictest.sh [SECONDS=60] [PRIORITY=80] [BUILD_DIR=build] [MODE=idle|loaded]
set -euo pipefail

seconds="${1:-60}"
priority="${2:-80}"
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${3:-$here/build}"
mode="${4:-idle}"
bench="$build/bin/bench_realtime_latency"
gui="$build/bin/bench_gui_stall"
case "$mode" in
  idle | loaded) ;;
  *) echo "MODE must be idle or loaded, not '$mode'" >&2; exit 2 ;;
esac
interval_us=40000
loops=$(( seconds * 1000000 / interval_us ))

if ! command -v cyclictest >/dev/null 2>&1; then
  echo "cyclictest not found: installing Debian rt-tests" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "need root to apt-get install rt-tests (or install it yourself)" >&2
    exit 2
  fi
  apt-get install -y rt-tests >/dev/null || { apt-get update >/dev/null && apt-get install -y rt-tests >/dev/null; }
fi
if [ ! -x "$bench" ]; then
  echo "no $bench: build it first (cmake --build $build --target bench_realtime_latency)" >&2
  exit 2
fi

if [ "$mode" = loaded ] && [ ! -x "$gui" ]; then
  echo "no $gui: build it first (cmake --build $build --target bench_gui_stall)" >&2
  exit 2
fi

tmp="$(mktemp -d)"
load_pids=()
stop_load() {
  for pid in "${load_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
}
trap 'stop_load; rm -rf "$tmp"' EXIT

gui_pid=""
if [ "$mode" = loaded ]; then
  settle=15  # the GUI runs a headless set-up, opens the window and starts its first trial
  if command -v xvfb-run >/dev/null 2>&1; then
    xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" --seconds $(( seconds + settle + 5 )) >"$tmp/gui.txt" 2>&1 &
  else
    QT_QPA_PLATFORM=offscreen "$gui" --seconds $(( seconds + settle + 5 )) >"$tmp/gui.txt" 2>&1 &
  fi
  gui_pid=$!
  for _ in 1 2; do
    ( while :; do :; done ) &
    load_pids+=("$!")
  done
  echo "load: the GUI plotting trials (pid $gui_pid) and two CPU hogs (${load_pids[*]}); ${settle} s to settle" >&2
  sleep "$settle"
fi
echo "machine before: $(uptime)" >&2

echo "running both for ${seconds} s: interval ${interval_us} us, SCHED_FIFO priority ${priority}, mlockall" >&2
"$bench" --seconds "$seconds" --priority "$priority" --period-ms 40 >"$tmp/bench.txt" 2>&1 &
bench_pid=$!
# -h: 1 us histogram up to 10 ms, so p50/p99 can be read off it as for the benchmark.
cyclictest -q -m -p "$priority" -i "$interval_us" -l "$loops" -h 10000 >"$tmp/ct.txt" 2>&1 &
ct_pid=$!
bench_rc=0; ct_rc=0
wait "$bench_pid" || bench_rc=$?
wait "$ct_pid" || ct_rc=$?
echo "machine after: $(uptime)" >&2
stop_load
gui_rc=0
if [ -n "$gui_pid" ]; then
  wait "$gui_pid" || gui_rc=$?
fi
if [ "$bench_rc" -ne 0 ] || [ "$ct_rc" -ne 0 ]; then
  echo "benchmark exit $bench_rc, cyclictest exit $ct_rc" >&2
  cat "$tmp/bench.txt" "$tmp/ct.txt" >&2
  exit 1
fi

# Benchmark line: "wakeup_latency_us: min A p50 B p99 C max D mean E (over 10 ms: F)"
read -r b_min b_p50 b_p99 b_max b_avg <<<"$(awk '/^wakeup_latency_us:/ {print $3, $5, $7, $9, $11}' "$tmp/bench.txt")"
b_ticks="$(awk '/^ticks:/ {print $2}' "$tmp/bench.txt")"
b_over="$(awk '/^overruns:/ {print $2}' "$tmp/bench.txt")"
b_fifo="$(awk '/^sched_fifo:/ {print $2}' "$tmp/bench.txt")"

# cyclictest -h output: "NNNNNN CCCCCC" histogram rows, then "# Total:", "# Min Latencies:", ...
ct_stats="$(awk '
  /^[0-9]+[ \t]+[0-9]+/ { bin[$1 + 0] = $2 + 0; if ($1 + 0 > last) last = $1 + 0 }
  /^# Total:/ { total = $3 + 0 }
  /^# Min Latencies:/ { mn = $4 + 0 }
  /^# Avg Latencies:/ { av = $4 + 0 }
  /^# Max Latencies:/ { mx = $4 + 0 }
  /^# Histogram Overflows:/ { ov = $4 + 0 }
  END {
    n = total + ov; r50 = int(n * 0.50 + 0.999999); r99 = int(n * 0.99 + 0.999999)
    c = 0; p50 = mx; p99 = mx; got50 = 0; got99 = 0
    for (b = 0; b <= last; b++) { c += bin[b]
      if (!got50 && c >= r50) { p50 = b; got50 = 1 }
      if (!got99 && c >= r99) { p99 = b; got99 = 1 } }
    print n, mn, p50, p99, mx, av, ov }' "$tmp/ct.txt")"
read -r c_ticks c_min c_p50 c_p99 c_max c_avg c_ov <<<"$ct_stats"
c_fifo="granted"
grep -qi "unable to change scheduling policy" "$tmp/ct.txt" && c_fifo="refused"

printf '\nwake-up latency, %s s, interval %s us, SCHED_FIFO priority %s, same run, %s\n' "$seconds" "$interval_us" \
  "$priority" "$mode"
printf '%-24s %10s %10s %10s %10s %10s %10s %9s\n' "" cycles "min us" "p50 us" "p99 us" "max us" "avg us" fifo
printf '%-24s %10s %10s %10s %10s %10s %10s %9s\n' bench_realtime_latency "$b_ticks" "$b_min" "$b_p50" "$b_p99" "$b_max" "$b_avg" "$b_fifo"
printf '%-24s %10s %10s %10s %10s %10s %10s %9s\n' cyclictest "$c_ticks" "$c_min" "$c_p50" "$c_p99" "$c_max" "$c_avg" "$c_fifo"
printf 'benchmark overruns: %s; cyclictest samples over 10 ms: %s\n' "$b_over" "$c_ov"
grep '^warning:' "$tmp/bench.txt" || true
if [ -n "$gui_pid" ]; then
  printf 'load: the GUI (exit %s) and two CPU hogs; the GUI reported:\n' "$gui_rc"
  sed 's/^/  /' "$tmp/gui.txt"
fi
