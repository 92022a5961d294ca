#!/usr/bin/env bash
# Installs, with apt-get, the Debian 12 packages that building, testing and benchmarking
# rastrum need, and only those that are missing. Quiet when nothing is missing.
set -euo pipefail

packages=(
  # toolchain
  g++ make cmake pkgconf
  # library dependencies
  libspng-dev zlib1g-dev libgmp-dev nlohmann-json3-dev libcli11-dev
  # tests (libFuzzer and the sanitizer runtime come with clang; script(1) is in bsdutils)
  libgtest-dev libgmock-dev clang libclang-rt-14-dev bsdutils
  # test oracle for polygon clipping (GEOS) and a benchmark anchor (GEOS, Clipper)
  libgeos-dev libpolyclipping-dev
  # benchmarks and the libraries they compare against
  libbenchmark-dev libopencv-imgproc-dev libcairo2-dev liblcms2-dev
  # halftone quality and end-to-end dithering figures are measured beside ImageMagick
  imagemagick
  # 3D: OBJ meshes (library); glm and Mesa's OSMesa are test and benchmark oracles only
  libtinyobjloader-dev libglm-dev libosmesa6-dev
  # animation: glTF 2.0 import (tinygltf), animated WebP (libwebp) and GIF (giflib) output
  libtinygltf-dev libwebp-dev libgif-dev
  # GLUT's fonts, rendered at build time: FreeType, Liberation (Times, Helvetica, fixed)
  # and the Hershey stroke fonts; Mesa's GLU for GLUT's reference build over OSMesa
  libfreetype-dev fonts-liberation hershey-fonts-data libglu1-mesa-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root (or install sudo)" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
