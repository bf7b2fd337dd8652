#!/usr/bin/env bash
# Installs the Debian packages leidenfrost needs, if any is missing.
# As root: apt-get update && apt-get install. Otherwise: prints the exact line and exits 1.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev libfftw3-dev libsundials-dev libgsl-dev libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib python3-numpy python3-h5py python3-scipy
  python3-xarray python3-h5netcdf
)
# Peers for side-by-side benchmarks (bench/peers/); not needed to build or test.
OPTIONAL=(
  xmds2  # bench/peers/xmds2_sh.sh (stochastic Swift-Hohenberg side by side)
  lammps  # bench/peers/lammps_narrow.sh (granular Hookean DEM of the narrow scene)
)

want=("${PACKAGES[@]}")
if [[ "${1:-}" == "--with-peers" ]]; then want+=("${OPTIONAL[@]}"); fi

missing=()
for p in "${want[@]}"; do
  [[ -z "$p" ]] && continue
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then exit 0; fi

line="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "leidenfrost needs these Debian packages: ${missing[*]}" >&2
  echo "run as root:  $line" >&2
  exit 1
fi
echo "installing: ${missing[*]}" >&2
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
