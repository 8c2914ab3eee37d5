#!/usr/bin/env bash
# An interactive `imp repl` (on a pseudo-terminal from `script`) with IMP_HISTORY
# naming files that are not history: each is left as it was, with a warning. A real
# history file is loaded and rewritten as history.
#   history_file_safety.sh IMP. Exits 77 (skipped) without `script`.
set -u
imp=$(realpath "$1") || exit 1
command -v script >/dev/null 2>&1 || { echo "script is not installed; skipping"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
session() {   # session HISTORY_FILE INPUT: the session's screen
  printf '%s\n:quit\n' "$2" | IMP_HISTORY=$1 timeout 20 script -qec "$imp repl" /dev/null
}

head -c 1000000 /dev/zero | tr '\0' 'n' | fold -w 80 >notes.txt
cp notes.txt notes.orig
screen=$(session notes.txt '1+1')
cmp -s notes.txt notes.orig || fail "a file of notes was changed ($(wc -c <notes.txt) bytes)"
grep -q "imp: warning: history is off: \`notes.txt\` is not a history file" <<<"$screen" || fail "no warning: $screen"
grep -q '^2' <<<"$screen" || fail "the session did not run: $screen"

printf '_HiStOrY_V2_\n' >big
head -c 5000000 /dev/zero | tr '\0' 'x' >>big
size=$(wc -c <big)
screen=$(session big '1+1')
[ "$(wc -c <big)" = "$size" ] || fail "an oversized history file was rewritten"
grep -q "is larger than a history file" <<<"$screen" || fail "no warning for the large file: $screen"

mkfifo fifo
screen=$(session fifo '1+1')
grep -q "\`fifo\` is not a regular file" <<<"$screen" || fail "no warning for a FIFO: $screen"
screen=$(session /dev/zero '1+1')
grep -q "is not a regular file" <<<"$screen" || fail "no warning for /dev/zero: $screen"

session history '1+1' >/dev/null
session history '2+2' >/dev/null
[ "$(cat history)" = "$(printf '_HiStOrY_V2_\n1+1\n:quit\n2+2\n:quit')" ] || fail "history file: $(cat history)"

[ $failures = 0 ] && echo "history files are safe"
exit $((failures > 0))
