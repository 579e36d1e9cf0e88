# Shared by scripts/setup.sh and scripts/test.sh: install missing Debian packages, configure, build.
# Sourced, not run.
set -euo pipefail
WB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WB_BUILD="${WB_BUILD:-$WB_ROOT/build}"
WB_JOBS="${WB_JOBS:-$(nproc 2>/dev/null || echo 2)}"

# Debian 12 packages the build needs (third_party_notes/ says why each one is here).
WB_PACKAGES=(build-essential cmake pkg-config libbullet-dev libeigen3-dev
             libgtest-dev libgmock-dev libbenchmark-dev libfftw3-dev zlib1g-dev libcli11-dev
             libtomlplusplus-dev
             python3-dev python3-numpy python3-pytest pybind11-dev
             libglfw3-dev libgl-dev libegl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri  # wb_view
             nlohmann-json3-dev
             clang libfuzzer-14-dev libclang-rt-14-dev libomp-dev)  # fuzz/: clang, libFuzzer, its
             # sanitizer runtimes (only a Recommends of clang), clang's OpenMP
# wb_ensemble across MPI ranks (the build works without them: one process)
WB_PACKAGES+=(libopenmpi-dev openmpi-bin)

wb_install_deps() {
  local missing=()
  for p in "${WB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "windborne: installing missing packages: ${missing[*]}"
    local SUDO=""
    [[ $(id -u) -eq 0 ]] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
}

# wb_build [cmake -D options...]: configures $WB_BUILD (Release unless an option says otherwise)
# and builds it
wb_build() {
  cmake -S "$WB_ROOT" -B "$WB_BUILD" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$WB_BUILD" -j "$WB_JOBS"
}
