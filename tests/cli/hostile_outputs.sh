#!/bin/sh
# Hostile environments for the outputs, through the real binary (README "What happens
# on bad input"). Usage: hostile_outputs.sh ROCKSHED EXAMPLES WORKDIR CASE
# Each CASE plants something, runs a command and checks what it left. Exit 0: held;
# 1: a guarantee broken (the reason on stderr); 77: this machine cannot set it up.
set -u
BIN=$1
EXAMPLES=$2
WORK=$3
CASE=$4
IMPACT=$EXAMPLES/paper_5_2_type1.toml
DEM=$EXAMPLES/dem_small_box.toml

fail() {
    echo "FAILED ($CASE): $*" >&2
    exit 1
}

# The command must fail with exactly one line on stderr matching $1, nothing on stdout.
expect_one_error() {
    regex=$1
    shift
    "$@" >"$D/stdout" 2>"$D/stderr" && fail "exit 0 from: $*"
    [ "$(wc -l <"$D/stderr")" -eq 1 ] || fail "stderr is not one line: $(cat "$D/stderr")"
    grep -Eq "$regex" "$D/stderr" || fail "stderr does not match '$regex': $(cat "$D/stderr")"
    [ -s "$D/stdout" ] && fail "stdout not empty on failure"
    return 0
}

# No temporary or backup of ours is left in a folder.
no_leftovers() {
    ls -A "$1" | grep -q '\.tmp-' && fail "a temporary was left in $1: $(ls -A "$1")"
    return 0
}

D=$WORK/$(echo "$CASE" | tr -c 'a-z0-9\n' '_')
rm -rf "$D"
mkdir -p "$D" || exit 1
export ROCKSHED_CACHE_DIR=$WORK/cache

case $CASE in
symlink-report)
    # A link planted at the report's path: refused, the link and what it names untouched.
    ln -s "$D/victim" "$D/report.txt"
    expect_one_error "report\.txt \\(-o\\): it is a symbolic link" "$BIN" impact "$IMPACT" -o "$D/report.txt"
    [ -e "$D/victim" ] && fail "the link was followed: $D/victim was written"
    [ -L "$D/report.txt" ] || fail "the link was replaced"
    no_leftovers "$D"
    ;;
symlink-waveform)
    # A link at one output of several: none of them is written.
    echo "keep" >"$D/victim"
    ln -s "$D/victim" "$D/wf.csv"
    expect_one_error "wf\.csv \\(--waveform\\): it is a symbolic link" \
        "$BIN" impact "$IMPACT" -w "$D/wf.csv" -p "$D/wf.svg" -o "$D/report.txt"
    [ "$(cat "$D/victim")" = keep ] || fail "the link's target was changed"
    [ -e "$D/wf.svg" ] && fail "the figure was written although the set failed"
    [ -e "$D/report.txt" ] && fail "the report was written although the set failed"
    no_leftovers "$D"
    ;;
symlink-save)
    echo "keep" >"$D/victim"
    ln -s "$D/victim" "$D/packing.txt"
    expect_one_error "packing\.txt \\(--save\\): it is a symbolic link" \
        "$BIN" dem pack "$DEM" -q --save "$D/packing.txt" -o "$D/report.txt"
    [ "$(cat "$D/victim")" = keep ] || fail "the link's target was changed"
    [ -e "$D/report.txt" ] && fail "the report was written although the set failed"
    no_leftovers "$D"
    ;;
device-save)
    # A device is written in place, never replaced by a regular file.
    [ -c /dev/null ] || exit 77
    "$BIN" dem pack "$DEM" -q --save /dev/null -o "$D/report.txt" || fail "dem pack --save /dev/null failed"
    [ -c /dev/null ] || fail "/dev/null is no longer a character device"
    [ -s "$D/report.txt" ] || fail "no report beside the device"
    "$BIN" impact "$IMPACT" -w /dev/null -o /dev/null || fail "impact -w /dev/null failed"
    [ -c /dev/null ] || fail "/dev/null is no longer a character device"
    ;;
fifo-waveform)
    # A pipe is written in place: the reader gets the whole waveform.
    mkfifo "$D/pipe" 2>/dev/null || exit 77
    cat "$D/pipe" >"$D/from_pipe" &
    reader=$!
    "$BIN" impact "$IMPACT" -w "$D/pipe" -o /dev/null || fail "impact -w FIFO failed"
    wait $reader
    [ -p "$D/pipe" ] || fail "the FIFO was replaced"
    head -1 "$D/from_pipe" | grep -q '^t_s,' || fail "the reader did not get the waveform"
    ;;
full-stdout)
    # A full disk under `> results.txt`: one error line, exit non-zero.
    [ -w /dev/full ] || exit 77
    expect_one_error "cannot write standard output: No space left on device" \
        sh -c "\"$BIN\" impact \"$IMPACT\" >/dev/full"
    expect_one_error "cannot write standard output" sh -c "\"$BIN\" list shapes >/dev/full"
    expect_one_error "cannot write standard output" sh -c "\"$BIN\" --help >/dev/full"
    ;;
full-report-with-files)
    # The report fails (full disk): the waveform and the figure are not left.
    [ -w /dev/full ] || exit 77
    expect_one_error "cannot write /dev/full \\(-o\\): No space left on device" \
        "$BIN" impact "$IMPACT" -w "$D/wf.csv" -p "$D/wf.svg" -o /dev/full
    [ -e "$D/wf.csv" ] && fail "the waveform was left"
    [ -e "$D/wf.svg" ] && fail "the figure was left"
    no_leftovers "$D"
    ;;
read-only-folder)
    # A folder the program may not write in: one error line, nothing replaced.
    if [ "$(id -u)" -ne 0 ]; then
        RO=$D/ro
        mkdir "$RO" && echo "old" >"$RO/report.txt" && chmod 0555 "$RO"
    elif [ -d /sys/kernel ] && ! touch /sys/kernel/rockshed-probe 2>/dev/null; then
        RO=/sys/kernel # root writes everywhere but in sysfs
    else
        exit 77
    fi
    expect_one_error "cannot write $RO/report\.txt \\(-o\\): (Permission denied|Read-only file system)" \
        "$BIN" impact "$IMPACT" -w "$D/wf.csv" -o "$RO/report.txt"
    [ -e "$D/wf.csv" ] && fail "the waveform was left although the report failed"
    if [ "$RO" = "$D/ro" ]; then
        [ "$(cat "$RO/report.txt")" = old ] || fail "the old report was changed"
        chmod 0755 "$RO"
    fi
    ;;
replace-keeps-old-on-failure)
    # A report that exists is replaced whole, or kept when the set fails.
    [ -w /dev/full ] || exit 77
    echo "old" >"$D/wf.csv"
    expect_one_error "cannot write /dev/full" "$BIN" impact "$IMPACT" -w "$D/wf.csv" -o /dev/full
    [ "$(cat "$D/wf.csv")" = old ] || fail "the old waveform was not kept"
    "$BIN" impact "$IMPACT" -w "$D/wf.csv" -o /dev/null || fail "impact -w failed"
    head -1 "$D/wf.csv" | grep -q '^t_s,' || fail "the waveform was not replaced"
    no_leftovers "$D"
    ;;
*)
    fail "unknown case"
    ;;
esac
exit 0
