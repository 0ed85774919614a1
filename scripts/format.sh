#!/usr/bin/env bash
# Apply the project's code style (.clang-format, OMPL's) to every tracked C++ file, or with
# --check only report the files that differ (exit 1), as the test layout.clang_format does.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
CLANG_FORMAT="${CLANG_FORMAT:-$(command -v clang-format || command -v clang-format-14 || true)}"
if [ -z "$CLANG_FORMAT" ]; then
  echo "error: clang-format not found (Debian package clang-format)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files -- '*.cpp' '*.h' ':!:tests/layout/bad-tree/*' 2>/dev/null ||
                     find src include apps benchmark demos tests -name '*.cpp' -o -name '*.h')
if [ "${1:-}" = "--check" ]; then
  bad=0
  for f in "${files[@]}"; do
    if ! "$CLANG_FORMAT" --dry-run -Werror "$f" >/dev/null 2>&1; then
      echo "not formatted: $f (run ./scripts/format.sh)"
      bad=1
    fi
  done
  [ $bad -eq 0 ] && echo "format: ${#files[@]} files follow .clang-format"
  exit $bad
fi
"$CLANG_FORMAT" -i "${files[@]}"
echo "format: ${#files[@]} files formatted"
