#!/usr/bin/env bash
# Installs the Debian bookworm packages LocalRemesh needs. paraview-dev does not pull in the
# -dev packages its bundled VTK's CMake config looks for (HDF5, NetCDF, GDAL, FFMPEG, Qt5, ...).
# Idempotent and non-interactive: packages already present are skipped.
set -euo pipefail

PKGS=(
  paraview paraview-dev python3-paraview libopenmesh-dev libeigen3-dev libgtest-dev
  qtbase5-dev libqt5opengl5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev
  libhdf5-dev libnetcdf-dev libgdal-dev libavcodec-dev libavformat-dev libavutil-dev
  libswscale-dev libtheora-dev libgl2ps-dev libglew-dev liblz4-dev liblzma-dev
  libexpat1-dev libfreetype-dev libjpeg-dev libpng-dev libtiff-dev libutfcpp-dev
  libxml2-dev libopenmpi-dev openmpi-bin libdouble-conversion-dev xvfb xauth cmake ninja-build g++ make
  python3 python3-numpy python3-meshio python3-matplotlib python3-pytest python3-dev python3-venv pybind11-dev gmsh tetgen libcgal-dev libhypre-dev
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
