# The CLI tests' shared start (sourced by test_cli.sh and test_slice_cli.sh): the program under
# test from $1, a debug GL context, a work directory removed at exit, and the pass/fail counters.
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
