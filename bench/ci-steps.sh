#!/usr/bin/env bash
# Wall and CPU time of each step of .ci/run on a fresh clone of HEAD (npm ci, then npm test's steps
# one by one), for finding where CI's time goes.   bench/ci-steps.sh [--no-e2e] [CLONE_DIR]
# The browser step uses E2E_DIST/E2E_PORT if set (several runs can share the machine); CPU time is
# read from a cgroup-v1 cpuacct group where one can be made (root), else only wall time is given.
set -uo pipefail
e2e=1
if [ "${1:-}" = --no-e2e ]; then e2e=0; shift; fi
repo=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$(mktemp -d)/clone}
rm -rf "$dir"
git clone -q "$repo" "$dir"
cd "$dir" || exit 1

step() {
  local name=$1; shift
  local cg=/sys/fs/cgroup/cpuacct/ci-steps-$$-$name cpu='?' rc
  local start; start=$(date +%s.%N)
  if mkdir "$cg" 2>/dev/null; then
    (echo "$BASHPID" >"$cg/cgroup.procs"; exec "$@") >"$dir/step-$name.log" 2>&1; rc=$?
    cpu=$(awk '{printf "%.1f", $1 / 1e9}' "$cg/cpuacct.usage"); rmdir "$cg" 2>/dev/null
  else
    "$@" >"$dir/step-$name.log" 2>&1; rc=$?
  fi
  printf '%-10s wall %6.1f s  cpu %6s s  exit %s  (load %s)\n' "$name" "$(echo "$(date +%s.%N) - $start" | bc)" "$cpu" "$rc" "$(cut -d' ' -f1 /proc/loadavg)"
}

step npm-ci npm ci --prefer-offline --no-audit --no-fund
step check npm run check
step unit npm run test:unit
step pack npm run test:pack
step build npx vite build --outDir "${E2E_DIST:-dist}" --emptyOutDir
if [ $e2e = 1 ]; then step e2e env CI=true npx playwright test; fi
echo "logs: $dir/step-*.log"
