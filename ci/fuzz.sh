#!/usr/bin/env bash
# Builds the fuzz flavour (clang, libFuzzer + ASan + UBSan, invariants checked) in build/fuzz and runs every
# fuzz_* target for a bounded time, each from a copy of its committed corpus (fuzz/<name>/corpus) in a
# temporary folder, so the committed corpus never changes. Any crash, sanitizer report, leak or timeout fails.
# Environment: FUZZ_SECONDS per target (default 60), FUZZ_PARALLEL targets at once (default 2),
#              OMNITOPO_DATA_DIR, JOBS (see ci/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${FUZZ_SECONDS:-60}"
parallel="${FUZZ_PARALLEL:-2}"
bash ci/build.sh fuzz build/fuzz

# Every fuzz/<name>/target.cpp must have produced build/fuzz/fuzz/<name>/fuzz_<name>.
names=()
for t in fuzz/*/target.cpp; do
  name="$(basename "$(dirname "$t")")"
  exe="build/fuzz/fuzz/${name}/fuzz_${name}"
  [[ -x "$exe" ]] || { echo "fuzz: ${t} has no binary ${exe}" >&2; exit 1; }
  [[ -d "fuzz/${name}/corpus" ]] || { echo "fuzz: fuzz_${name} has no committed corpus fuzz/${name}/corpus" >&2; exit 1; }
  names+=("$name")
done
((${#names[@]} > 0)) || { echo "fuzz: no targets found" >&2; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

run_one() {
  local name="$1" dir="$work/$1" rc=0
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp -R "fuzz/${name}/corpus/." "$dir/corpus/"
  "build/fuzz/fuzz/${name}/fuzz_${name}" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/" "$dir/corpus" >"$dir/log" 2>&1 || rc=$?
  echo "$rc" >"$dir/rc"
}

echo "fuzz: ${#names[@]} targets, ${seconds} s each, ${parallel} at a time"
running=0
for name in "${names[@]}"; do
  run_one "$name" &
  running=$((running + 1))
  if ((running >= parallel)); then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

failed=0
printf '%-22s %12s %10s %8s  %s\n' target executions exec/s corpus result
for name in "${names[@]}"; do
  dir="$work/$name"
  rc="$(cat "$dir/rc" 2>/dev/null || echo 99)"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -1)"
  speed="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$dir/log" | tail -1)"
  corpus="$(find "$dir/corpus" -type f | wc -l)"
  result=ok
  if [[ "$rc" != 0 ]] || grep -qE 'ERROR: (libFuzzer|AddressSanitizer|LeakSanitizer)|runtime error:' "$dir/log"; then
    result="FAILED (exit ${rc})"
    failed=1
  fi
  printf '%-22s %12s %10s %8s  %s\n' "fuzz_${name}" "${execs:-?}" "${speed:-?}" "$corpus" "$result"
done
if ((failed)); then
  for name in "${names[@]}"; do
    dir="$work/$name"
    if [[ "$(cat "$dir/rc" 2>/dev/null || echo 99)" != 0 ]] || grep -qE 'ERROR: |runtime error:' "$dir/log"; then
      echo "---- fuzz_${name}: last lines of its log"
      tail -60 "$dir/log"
      for a in "$dir"/artifacts/*; do
        [[ -e "$a" ]] || continue
        echo "---- crash input $(basename "$a") (base64; reproduce with build/fuzz/fuzz/${name}/fuzz_${name} FILE)"
        base64 "$a" | head -40
      done
    fi
  done
  echo "fuzz: FAILED" >&2
  exit 1
fi
echo "fuzz: all ${#names[@]} targets ran ${seconds} s without a crash"
