#!/bin/sh
# One row of tests/cli/bad_input_messages.md through the real binary: the row's input is
# written (printf %b of its `input` cell) to its file, its command is run, and the
# command must fail with one line on stderr that matches the row's `must match` regex
# (grep -E; FILE stands for the file's name), nothing on stdout. A row whose regex is
# `(runs)` is a choice: the command must succeed.
# Usage: bad_input_messages.sh ROCKSHED TABLE EXAMPLES WORKDIR ID
set -u
BIN=$1
TABLE=$2
EXAMPLES=$3
WORK=$4
ID=$5
fail() {
    echo "FAILED (row $ID): $*" >&2
    exit 1
}
ROW=$(grep "^| $ID |" "$TABLE") || fail "no row $ID in $TABLE"
# The cells between " | " (a cell holds no " | "); the code spans lose their backticks.
cell() {
    printf '%s\n' "$ROW" | awk -F ' [|] ' -v n="$1" '{ v = $n; sub(/ [|]$/, "", v); gsub(/^`|`$/, "", v); print v }'
}
COMMAND=$(cell 2)
NAME=$(cell 3)
INPUT=$(cell 4)
REGEX=$(cell 8)
mkdir -p "$WORK" || exit 1
FILE=$WORK/$NAME
rm -f "$FILE" "$WORK/$ID.out" "$WORK/$ID.err"
printf '%b' "$INPUT" >"$FILE" || exit 1
ESCAPED=$(printf '%s' "$NAME" | sed 's/[.]/\\./g')
REGEX=$(printf '%s' "$REGEX" | sed "s|FILE|$ESCAPED|g")
# The command's words: FILE the input, EX/ the examples folder.
ARGS=$(printf '%s' "$COMMAND" | sed "s|FILE|$FILE|g; s|EX/|$EXAMPLES/|g")
if [ "$REGEX" = "(runs)" ]; then
    # shellcheck disable=SC2086 # the words of the command, split on purpose
    (cd "$WORK" && "$BIN" $ARGS) >"$WORK/$ID.out" 2>"$WORK/$ID.err" ||
        fail "expected to run: $(cat "$WORK/$ID.err")"
    echo "held (row $ID): runs"
    exit 0
fi
# shellcheck disable=SC2086 # the words of the command, split on purpose
(cd "$WORK" && "$BIN" $ARGS) >"$WORK/$ID.out" 2>"$WORK/$ID.err" && fail "exit 0 from: $COMMAND"
[ "$(wc -l <"$WORK/$ID.err")" -eq 1 ] || fail "stderr is not one line: $(cat "$WORK/$ID.err")"
[ -s "$WORK/$ID.out" ] && fail "stdout not empty on failure"
grep -Eq -- "$REGEX" "$WORK/$ID.err" || fail "stderr does not match '$REGEX': $(cat "$WORK/$ID.err")"
echo "held (row $ID): $(cat "$WORK/$ID.err")"
