#!/usr/bin/env bash
# format.sh: apply the repository's .clang-format to every C++ source it tracks.
#   scripts/format.sh          rewrite the files in place
#   scripts/format.sh --check  change nothing; list the files that differ, exit 1 if any
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
if ! command -v clang-format >/dev/null; then
  echo "format.sh: clang-format is not installed (apt-get install clang-format)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [[ "${1:-}" == "--check" ]]; then
  differ=0
  for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
      echo "$f"
      differ=1
    fi
  done
  exit "$differ"
elif [[ $# -gt 0 ]]; then
  echo "format.sh: unknown argument '$1' (expected nothing or --check)" >&2
  exit 2
fi
clang-format -i "${files[@]}"
