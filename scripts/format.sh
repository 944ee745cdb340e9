#!/usr/bin/env bash
# Formats (default) or checks (--check) every C++ source with the committed .clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=(-i)
[[ "${1:-}" == "--check" ]] && mode=(--dry-run -Werror)
command -v clang-format >/dev/null || { echo "format.sh: clang-format is not installed (apt-get install clang-format)" >&2; exit 2; }
git ls-files -co --exclude-standard -- '*.cpp' '*.h' | xargs -r clang-format "${mode[@]}"
