#!/usr/bin/env bash
# One golden REPL transcript: runs `imp repl [ARGS]` in a scratch copy of the golden
# folder (so that files it writes, such as :mesh's, go away after) with NAME.in on
# standard input (so not a terminal: no prompt, no editing), and compares
# standard output, standard error and the exit status with NAME.stdout, NAME.stderr
# and NAME.code (a missing file means empty output, or status 0). NAME.args holds the
# command-line arguments, if any.
# Usage: run_golden.sh IMP GOLDEN_DIR NAME
# With IMP_UPDATE_GOLDEN=1 the expectations are rewritten from this run instead.
set -u
imp=$1
cd "$2" || exit 1
name=$3

args=()
[ -f "$name.args" ] && read -r -a args < "$name.args"
actual=$(mktemp -d)
trap 'rm -rf "$actual"' EXIT
mkdir "$actual/run"
cp -R . "$actual/run"
(cd "$actual/run" && "$imp" repl "${args[@]}" < "$name.in" > "$actual/stdout" 2> "$actual/stderr")
echo $? > "$actual/code"

if [ -n "${IMP_UPDATE_GOLDEN:-}" ]; then
    for part in stdout stderr; do
        if [ -s "$actual/$part" ]; then cp "$actual/$part" "$name.$part"; else rm -f "$name.$part"; fi
    done
    if [ "$(cat "$actual/code")" = 0 ]; then rm -f "$name.code"; else cp "$actual/code" "$name.code"; fi
    echo "updated $name"
    exit 0
fi

status=0
for part in stdout stderr; do
    expected=$name.$part
    [ -f "$expected" ] || expected=/dev/null
    diff -u --label "expected $name.$part" --label "actual $part" "$expected" "$actual/$part" || status=1
done
want=0
[ -f "$name.code" ] && want=$(cat "$name.code")
if [ "$(cat "$actual/code")" != "$want" ]; then
    echo "exit status $(cat "$actual/code"), expected $want"
    status=1
fi
exit $status
