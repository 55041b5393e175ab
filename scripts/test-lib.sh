# The preamble of the end-to-end test scripts (test-cli.sh, test-frontdoor.sh, test-regress.sh,
# test-bench.sh, test-report.sh, test-fixed-sweep.sh), sourced, not run:
#   . "$(dirname "$0")/test-lib.sh"
#   test_init NAME "$@"        # usage check, PPCONV, SRC, a scratch folder T (the working folder,
#                              # removed at exit), the counters
#   ...checks...
#   test_summary               # "N passed, M failed"; the script's exit status (0 when none failed)
# Each check prints one line: "ok   NAME" or "FAIL NAME -- why".

# test_init NAME ARGS...: ARGS[0] must be an executable ppconv.
test_init() {
  local name=$1
  shift
  if [ $# -lt 1 ] || [ ! -x "$1" ]; then
    echo "usage: $0 PATH-TO-PPCONV (an executable)" >&2
    exit 2
  fi
  PPCONV=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
  SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  command -v python3 >/dev/null || { echo "$0: python3 is required" >&2; exit 2; }
  T=$(mktemp -d "${TMPDIR:-/tmp}/ppconv-$name.XXXXXX") || exit 2
  trap 'rm -rf "$T"' EXIT
  cd "$T" || exit 2
  passed=0
  failed=0
  rc=0
}

ok() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1${2:+ -- $2}"; failed=$((failed + 1)); }
check() {  # check NAME COMMAND...: ok if the command succeeds
  local name=$1
  shift
  if "$@"; then ok "$name"; else fail "$name"; fi
}

# run ARGS...: ppconv ARGS, stdout and stderr in $T/out.txt and $T/err.txt; sets rc.
run() {
  "$PPCONV" "$@" </dev/null >"$T/out.txt" 2>"$T/err.txt"
  rc=$?
}

# True when FILE holds exactly one non-empty, newline-terminated line.
one_line() {
  local f=$1
  [ "$(wc -l <"$f")" -eq 1 ] && [ "$(awk 'END { print NR }' "$f")" -eq 1 ] && [ -n "$(tr -d '\n' <"$f")" ]
}

# True when DIR is absent or empty (hidden files count).
absent_or_empty() {
  [ ! -e "$1" ] || { [ -d "$1" ] && [ -z "$(ls -A "$1")" ]; }
}

# json_checks FILE CHECKS: CHECKS holds lines "NAME | PYTHON-EXPRESSION" on the parsed JSON j (and
# the module json); one ok / FAIL line per check (one python3 run for all of them: python3 starts
# slowly).
TEST_LIB_PYCHECK='
import json, sys
path, checks = sys.argv[1], [l.split(" | ", 1) for l in sys.argv[2].splitlines() if l.strip()]
try:
    with open(path) as f:
        j = json.load(f)
except Exception as e:
    for name, _ in checks:
        print("FAIL\t%s\t%s does not parse as JSON: %s" % (name, path, e))
    sys.exit(0)
for name, expr in checks:
    try:
        good = bool(eval(expr, {"j": j, "json": json}))
        why = "false: " + expr
    except Exception as e:
        good, why = False, "%s: %s" % (type(e).__name__, e)
    print("ok\t%s" % name if good else "FAIL\t%s\t%s" % (name, why))
'
json_checks() {
  local status name why
  while IFS=$'\t' read -r status name why; do
    if [ "$status" = ok ]; then ok "$name"; else fail "$name" "$why"; fi
  done < <(python3 -c "$TEST_LIB_PYCHECK" "$1" "$2")
}

# expect_refused NAME NEEDLE1 NEEDLE2 -- ARGS: ppconv ARGS exits 2 with one line on stderr holding
# both needles, and nothing on stdout.
expect_refused() {
  local name=$1 n1=$2 n2=$3
  shift 4
  run "$@"
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$T/err.txt")" -eq 1 ] && grep -qF -- "$n1" "$T/err.txt" &&
    grep -qF -- "$n2" "$T/err.txt" && [ ! -s "$T/out.txt" ]; then
    ok "$name"
  else
    fail "$name" "rc $rc, stderr: $(head -c 300 "$T/err.txt")"
  fi
}

test_summary() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
