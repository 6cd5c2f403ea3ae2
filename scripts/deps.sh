#!/usr/bin/env bash
# Installs the Debian 12 packages stegnav builds against, when any is missing.
# Runs `apt-get update` first (a fresh machine has no package lists).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libembree-dev libassimp-dev libosmesa6-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-dnn-dev
  liboctomap-dev libeigen3-dev nlohmann-json3-dev libcurl4-openssl-dev librecast-dev
  catch2 libtbb-dev zlib1g-dev
  # the perception tests write tiny ONNX models with it (tests/perception/make_tiny_onnx.py)
  python3-onnx
)
# extra groups: deps.sh [extra ...]; see the README
for extra in "$@"; do
  case "$extra" in
    # scripts/fuzz.sh: clang and its libFuzzer / sanitizer runtimes
    fuzz) packages+=(clang libclang-rt-14-dev) ;;
    # the report's browser test (tests/system/report_browser*): headless Chromium driven over WebDriver
    browser) packages+=(chromium chromium-driver python3-selenium) ;;
    # the one-node Slurm cluster test (tests/system/slurm*)
    slurm) packages+=(slurm-wlm munge) ;;
    *) packages+=("$extra") ;;
  esac
done

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
