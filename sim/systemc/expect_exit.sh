# Sourced by the bad-option tests (bad_options.sh, tlm_bad_options.sh): expect CODE TEXT ARGS...
# runs "$prog" ARGS and checks that it exits with CODE and prints TEXT (stdout or stderr); on a
# difference it prints both and sets fail=1. Needs $prog and $dir (a scratch directory).
fail=0
expect() {
  local code=$1 text=$2
  shift 2
  "$prog" "$@" > "$dir/out.txt" 2>&1
  local rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -qF -- "$text" "$dir/out.txt"; then
    echo "FAIL: $* -> exit $rc (want $code), output:"; cat "$dir/out.txt"; fail=1
  fi
}
