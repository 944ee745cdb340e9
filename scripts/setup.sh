#!/usr/bin/env bash
# Installs what ivrl needs from Debian 12 packages (only what is missing; quiet when nothing is), then
# configures and builds one preset (default: release). IVRL_BUILD_TESTS=OFF leaves the test suites out of the
# release/debug/asan presets (the main job does: it needs only the tools); the fuzz preset never builds them.
#   scripts/setup.sh [release|debug|asan|fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"

packages=(
  g++ cmake ninja-build pkg-config git
  libtorch-dev libopenblas0-pthread libgloo-dev
  libopencv-dev libfmt-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev
  gnuplot-nox
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "installed" ]] || missing+=("$package")
done

if ((${#missing[@]} > 0)); then
  sudo=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "setup.sh: run as root or install sudo to install: ${missing[*]}" >&2; exit 2; }
    sudo=(sudo)
  fi
  echo "setup.sh: installing ${missing[*]}"
  # A fresh machine's apt-daily may hold dpkg's lock for a while: wait for it rather than fail. (sudo drops
  # exported variables: DEBIAN_FRONTEND goes through env.)
  apt=(env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600)
  "${sudo[@]}" "${apt[@]}" update -qq
  "${sudo[@]}" "${apt[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# CI (CI=true) treats warnings as errors; local builds only warn.
werror=OFF
[[ "${CI:-}" == "true" ]] && werror=ON
tests=()
[[ "$preset" != "fuzz" ]] && tests=(-DIVRL_BUILD_TESTS="${IVRL_BUILD_TESTS:-ON}")
cmake --preset "$preset" -DIVRL_WERROR="$werror" "${tests[@]}" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
