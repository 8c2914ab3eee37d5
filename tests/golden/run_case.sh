#!/usr/bin/env bash
# Runs one golden case: the imp executable on <case>.imp (or with the arguments in
# <case>.args, one per line), from the folder holding the script, with <case>.stdin
# as standard input if present. Compares standard output, standard error and the
# exit status with <case>.stdout, <case>.stderr and <case>.code (a missing file
# means empty output, or status 0).
#
#   run_case.sh IMP EXPECTED_DIR WORK_DIR CASE
#
# With IMP_GOLDEN_UPDATE=1 in the environment it rewrites the expected files.
set -u
imp=$1 expected=$2 work=$3 name=$4

args=(run "$name.imp")
if [ -f "$expected/$name.args" ]; then
  mapfile -t args <"$expected/$name.args"
fi
stdin=/dev/null
[ -f "$expected/$name.stdin" ] && stdin="$expected/$name.stdin"

actual=$(mktemp -d)
trap 'rm -rf "$actual"' EXIT
(cd "$work" && "$imp" "${args[@]}" <"$stdin" >"$actual/stdout" 2>"$actual/stderr")
echo $? >"$actual/code"
# Under AddressSanitizer, an exception thrown on imp's own large stack (a script's deep
# recursion runs there) makes the runtime warn once that it cannot clean up a stack
# that size; the warning and its two lines of advice are the runtime's, not imp's.
if grep -q 'WARNING: ASan is ignoring requested __asan_handle_no_return' "$actual/stderr"; then
  sed -i -e '/^==[0-9]*==WARNING: ASan is ignoring requested __asan_handle_no_return/d' \
         -e '/^False positive error reports may follow$/d' \
         -e '/^For details see https:\/\/github.com\/google\/sanitizers\/issues\/189$/d' "$actual/stderr"
fi

if [ "${IMP_GOLDEN_UPDATE:-}" = 1 ]; then
  for part in stdout stderr; do
    if [ -s "$actual/$part" ]; then cp "$actual/$part" "$expected/$name.$part"; else rm -f "$expected/$name.$part"; fi
  done
  if [ "$(cat "$actual/code")" = 0 ]; then rm -f "$expected/$name.code"; else cp "$actual/code" "$expected/$name.code"; fi
  exit 0
fi

status=0
for part in stdout stderr code; do
  want="$expected/$name.$part"
  if [ ! -f "$want" ]; then
    want="$actual/empty.$part"
    if [ "$part" = code ]; then echo 0 >"$want"; else : >"$want"; fi
  fi
  if ! cmp -s "$want" "$actual/$part"; then
    echo "golden case $name: $part differs (expected, then actual):"
    diff -u --label expected --label actual "$want" "$actual/$part" | head -60
    status=1
  fi
done
exit $status
