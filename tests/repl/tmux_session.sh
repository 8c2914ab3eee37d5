#!/usr/bin/env bash
# An interactive `imp repl` under tmux: types keys into a detached session of fixed
# size and reads the screen back. Checks Tab completion, history recall (in the
# session and from the history file in the next one), a multi-line vector literal
# with its continuation prompt, Ctrl-C abandoning an input, :quit and Ctrl-D.
# Usage: tmux_session.sh IMP. Exits 77 (skipped) when tmux is not installed.
set -u
imp=$(realpath "$1") || exit 1
command -v tmux >/dev/null 2>&1 || { echo "tmux is not installed; skipping"; exit 77; }

work=$(mktemp -d)
socket=$work/tmux.sock
tm() { tmux -S "$socket" -f /dev/null "$@"; }
cleanup() { tm kill-server >/dev/null 2>&1; rm -rf "$work"; }
trap cleanup EXIT

fail() {
    echo "FAIL: $1"
    echo "--- screen ---"
    tm capture-pane -p -t repl 2>/dev/null
    [ -f "$work/exit" ] && echo "(imp repl exited with status $(cat "$work/exit"))"
    exit 1
}
screen() {
    tm has-session -t repl 2>/dev/null || fail "the tmux session ended (did imp repl start?)"
    tm capture-pane -p -t repl
}
type_text() { tm send-keys -t repl -l "$1"; }
press() { tm send-keys -t repl "$@"; }

# Each input waits for the prompt first: typed before imp's line editor reads the
# terminal, the keys echo ahead of the prompt, which is then drawn after them.
# Polls the screen (up to 10 s) until `grep -E PATTERN` finds at least COUNT lines.
wait_for() {
    local pattern=$1 count=${2:-1}
    for _ in $(seq 1 200); do
        [ "$(screen | grep -cE -- "$pattern")" -ge "$count" ] && return 0
        sleep 0.05
    done
    fail "timed out waiting for ${count}x /$pattern/"
}
# The last line of the screen that has text on it.
last_line() { screen | sed '/^$/d' | tail -n 1; }
wait_for_last() {
    for _ in $(seq 1 200); do
        [[ "$(last_line)" =~ $1 ]] && return 0
        sleep 0.05
    done
    fail "timed out waiting for the last line to match /$1/"
}
wait_for_exit() {
    for _ in $(seq 1 200); do
        [ -f "$work/exit" ] && return 0
        sleep 0.05
    done
    fail "imp repl did not exit"
}

# start [VAR=VALUE...]: a session, with those variables set.
start() {
    rm -f "$work/exit"
    tm new-session -d -x 100 -y 40 -s repl \
        "cd '$work' && env HOME='$work' IMP_HISTORY='$work/history' $* '$imp' repl; echo \$? > '$work/exit'"
    wait_for_last '^imp>$'
}
# tmux writes the screen's attributes back one by one: bold, then red.
coloured_error() { tm capture-pane -e -p -t repl | grep -q $'\033\\[31merror:'; }

# ---- First session
start

# Tab completes a builtin's prefix.
type_text "sph"
press Tab
wait_for_last '^imp> sphere$'
type_text "(1)"
press Enter
wait_for '^sphere shape, '

# Up recalls the previous line.
wait_for_last '^imp>$'
type_text "6 * 7"
press Enter
wait_for '^42$'
wait_for_last '^imp>$'
press Up
wait_for_last '^imp> 6 \* 7$'
press Enter
wait_for '^42$' 2

# A vector literal over two lines, with the continuation prompt between.
type_text "[1,"
press Enter
wait_for_last '^\.\.\.>$'
type_text "2]"
press Enter
wait_for '^\[1, 2\]$'
screen | grep -qE '^\.\.\.> 2\]$' || fail "the second line was not typed at the continuation prompt"

# Ctrl-C abandons a partial line...
wait_for_last '^imp>$'
type_text "[3, 4"
wait_for_last '^imp> \[3, 4$'
press C-c
wait_for_last '^imp>$'
type_text "100 + 1"
press Enter
wait_for '^101$'
# ... and a multi-line input, back to the main prompt.
wait_for_last '^imp>$'
type_text "[5,"
press Enter
wait_for_last '^\.\.\.>$'
press C-c
wait_for_last '^imp>$'
type_text "2 + 2"
press Enter
wait_for '^4$'
screen | grep -q 'error' && fail "an abandoned input was run"

wait_for_last '^imp>$'
type_text ":quit"
press Enter
wait_for_exit
[ "$(cat "$work/exit")" = 0 ] || fail ":quit exited with $(cat "$work/exit")"
[ -s "$work/history" ] || fail "no history file was written"

# ---- Second session: history comes back from the file; Ctrl-D leaves.
start
press Up
wait_for_last '^imp> :quit$'
press Up
wait_for_last '^imp> 2 \+ 2$'
press Up
wait_for_last '^imp> 100 \+ 1$'
press Up
wait_for_last '^imp> \[1, 2\]$'   # the two lines of the vector, as one entry
press C-u
wait_for_last '^imp>$'
press C-d
wait_for_exit
[ "$(cat "$work/exit")" = 0 ] || fail "Ctrl-D exited with $(cat "$work/exit")"

# ---- Third session: errors in colour on a terminal; Ctrl-C during a long :mesh
# stops the meshing, not the session.
start
type_text "nope"
press Enter
wait_for 'error: unknown name `nope`'
coloured_error || fail "an error at a terminal was not in colour"
wait_for_last '^imp>$'
type_text ":mesh gyroid(0.3, 0.05) & sphere(2) big.glb --resolution 900"
press Enter
wait_for '^meshing '
press C-c
wait_for '^imp: meshing cancelled; nothing was written$'
wait_for_last '^imp>$'
[ -e "$work/big.glb" ] && fail "a cancelled :mesh wrote its file"
type_text "3 * 3"
press Enter
wait_for '^9$'
wait_for_last '^imp>$'
press C-d
wait_for_exit

# ---- Fourth session: NO_COLOR turns colour off.
start NO_COLOR=1
type_text "nope"
press Enter
wait_for 'error: unknown name `nope`'
coloured_error && fail "NO_COLOR=1 still coloured an error"
wait_for_last '^imp>$'
press C-d
wait_for_exit

echo "ok: completion, history, multi-line input, Ctrl-C, :quit, Ctrl-D, a cancelled :mesh and colours"
