#!/usr/bin/env bash
# Builds the tools of one commit (a grid's pinned build) into DIR, so that a grid finishes on the code its
# other cells ran on (the tuned grid's is cba4053, docs/results.md):
#   docs/experiments/pinned-tools.sh COMMIT DIR
#   IVRL_BIN=DIR docs/experiments/paper-rerun/run.sh tuned
# Builds from `git archive COMMIT` in a temporary directory (the checkout is not touched) with what
# scripts/setup.sh installs; ~5 min on 2 cores. DIR/COMMIT names the commit built; a DIR that already holds
# that commit's tools is kept as it is.
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: docs/experiments/pinned-tools.sh COMMIT DIR" >&2
  exit 2
fi
commit=$1
out=$(realpath -m -- "$2")  # a relative DIR is the caller's, not the repository root's
cd "$(dirname "$0")/../.."
if ! full=$(git rev-parse --verify --quiet "$commit^{commit}"); then
  echo "pinned-tools.sh: '$commit' is not a commit of this repository; fetch it or check the name" >&2
  exit 2
fi
tools=(ivrl-train ivrl-sweep ivrl-report ivrl-rollout ivrl-eval)
if [[ -f $out/COMMIT && $(<"$out/COMMIT") == "$full" ]]; then
  echo "$out: holds the tools of $full"
  exit 0
fi
if [[ -e $out && ! -d $out ]]; then
  echo "pinned-tools.sh: $out exists and is not a directory; give a directory" >&2
  exit 2
fi
src=$(mktemp -d "${TMPDIR:-/tmp}/ivrl-pinned.XXXXXX")
trap 'rm -rf "$src"' EXIT
git archive "$full" | tar -x -C "$src"
(cd "$src" && cmake --preset release -DIVRL_BUILD_TESTS=OFF >/dev/null && cmake --build --preset release -j "$(nproc)" \
  --target "${tools[@]}" >/dev/null)
mkdir -p "$out"
rm -f "$out/COMMIT"  # until every tool is in place, DIR holds no commit's tools
for tool in "${tools[@]}"; do cp "$src/build/release/tools/$tool" "$out/$tool.tmp" && mv "$out/$tool.tmp" "$out/$tool"; done
echo "$full" >"$out/COMMIT"
echo "$out: the tools of $full (${tools[*]})"
