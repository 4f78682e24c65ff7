# The CLI tests' shared start (sourced by test_cli.sh, test_slice_cli.sh and test_animate_cli.sh):
# the program under test from $1, a debug GL context, a work directory removed at exit, the
# pass/fail counters, and the checks of an exit status and of a usage error.
set -u
EGGSHADE=$1
export EGGSHADE_GL_DEBUG=1  # a debug context: any GL error fails the command
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_exit NAME RC CMD... : runs CMD, keeps its stdout/stderr in $out/$err.
expect_exit() {
  local name=$1 rc=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  out=$(cat "$work/out"); err=$(cat "$work/err")
  if [[ $got == "$rc" ]]; then pass; else fail "$name: exit $got, expected $rc; stderr: $err"; fi
}

# expect_usage_error NAME PATTERN CMD...: exit 2, one "eggshade: error:" line matching PATTERN,
# nothing on stdout.
expect_usage_error() {
  local name=$1 pattern=$2; shift 2
  expect_exit "$name" 2 "$@"
  if [[ $(printf '%s' "$err" | grep -c '') == 1 && $err == "eggshade: error: "* && $err =~ $pattern && -z $out ]]; then pass
  else fail "$name: want one error line matching /$pattern/, got: ${err:0:300} / stdout ${out:0:100}"; fi
}
