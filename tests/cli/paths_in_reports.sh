#!/bin/sh
# A case file whose name holds control characters (a newline, ESC [ 31 m) reaches no
# report raw: every format writes them as \xNN (files::printable), one line of text.
# Usage: paths_in_reports.sh ROCKSHED EXAMPLES WORKDIR FORMAT
# FORMAT: text, markdown, csv, json (impact), html (report), batch (a folder's row names).
set -u
BIN=$1
EXAMPLES=$2
WORK=$3
FORMAT=$4
D=$WORK/$FORMAT
rm -rf "$D"
mkdir -p "$D" || exit 1
NAME=$(printf 'e\033[31m\nx')
CASE="$D/$NAME.toml"
cp "$EXAMPLES/paper_5_2_type1.toml" "$CASE" || exit 77 # a file system without such names
OUT=$WORK/$FORMAT.out # outside the folder batch reads
case $FORMAT in
html) "$BIN" report "$CASE" -o "$OUT" || exit 1 ;;
batch) "$BIN" batch "$D" -f csv -o "$OUT" || exit 1 ;;
*) "$BIN" impact "$CASE" -f "$FORMAT" -o "$OUT" || exit 1 ;;
esac
if LC_ALL=C grep -q "$(printf '\033')" "$OUT"; then
    echo "FAILED ($FORMAT): a raw ESC reached the report" >&2
    exit 1
fi
# The name as every report shows it; JSON escapes its backslashes once more.
SHOWN='e\x1b[31m\x0ax.toml'
[ "$FORMAT" = json ] && SHOWN='e\\x1b[31m\\x0ax.toml'
grep -F "$SHOWN" "$OUT" >/dev/null || {
    printf "FAILED (%s): the escaped name %s is not in the report\n" "$FORMAT" "$SHOWN" >&2
    exit 1
}
# No line ends inside the name: the raw newline would leave "e" alone before "x.toml".
if grep -q '^x\.toml' "$OUT"; then
    echo "FAILED ($FORMAT): a raw newline of the name split a line" >&2
    exit 1
fi
echo "held ($FORMAT)"
