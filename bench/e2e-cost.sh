#!/usr/bin/env bash
# Wall and CPU time of one Playwright run (Playwright, its workers and every browser they start),
# for comparing suite settings side by side on a shared machine, where wall times are noisy.
#   bench/e2e-cost.sh LABEL [playwright test arguments...]
# Needs E2E_DIST and E2E_PORT (a build of your own, a port of your own). Appends to /tmp/e2e-cost.txt;
# the run's output is kept in /tmp/e2e-cost-LABEL.log.
# CPU time is read from a cgroup-v1 cpuacct group of its own where it can make one (root), as
# browsers are not waited for by the test runner's process and so escape `time`.
set -euo pipefail
label=$1; shift
cd "$(dirname "$0")/.."
cg=/sys/fs/cgroup/cpuacct/e2e-cost-$$
log=/tmp/e2e-cost-$label.log
start=$(date +%s.%N)
if mkdir "$cg" 2>/dev/null; then
  (echo "$BASHPID" >"$cg/cgroup.procs"; exec npx playwright test --reporter=line "$@") >"$log" 2>&1 || true
  cpu=$(awk '{printf "%.1f", $1 / 1e9}' "$cg/cpuacct.usage")
  rmdir "$cg" 2>/dev/null || true
else
  npx playwright test --reporter=line "$@" >"$log" 2>&1 || true
  cpu='?'
fi
wall=$(echo "$(date +%s.%N) - $start" | bc)
summary=$(grep -E "^ +[0-9]+ (passed|failed|flaky|skipped)" "$log" | tr -s ' ' | tr '\n' ' ')
line="$(date -u +%H:%M:%S) $label: wall ${wall%.*}s cpu ${cpu}s load $(cut -d' ' -f1 /proc/loadavg) |$summary"
echo "$line" | tee -a /tmp/e2e-cost.txt
grep -E "✘|Error:" "$log" | head -20 || true
