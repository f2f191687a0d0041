#!/usr/bin/env bash
# The C++ sources follow the project's .clang-format (clang-format 14, Debian 12):
#   scripts/check_format.sh          list the files that do not, exit 1 if any
#   scripts/check_format.sh --fix    format them in place
# Tables that read better by hand are fenced with `// clang-format off` / `on`.
set -uo pipefail
cd "$(dirname "$0")/.."
fmt=$(command -v clang-format-14 || command -v clang-format) || {
  echo "check_format: clang-format not found (Debian package clang-format)"; exit 2; }
mapfile -t files < <(find src include tests bench fuzz -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)
if [ "${1:-}" = --fix ]; then "$fmt" -i "${files[@]}"; exit 0; fi
bad=0
for f in "${files[@]}"; do
  "$fmt" --dry-run -Werror "$f" >/dev/null 2>&1 || { echo "not formatted: $f"; bad=1; }
done
[ $bad = 0 ] && echo "all ${#files[@]} sources formatted"
exit $bad
