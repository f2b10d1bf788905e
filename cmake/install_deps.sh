#!/usr/bin/env bash
# Installs the Debian packages bipedgen needs, only when some are missing.
# As root it runs apt-get itself; otherwise via sudo; otherwise it prints the
# exact command and stops, so nothing half-configured is left behind.
set -euo pipefail
packages=(cmake g++ make pkg-config
          libginac-dev libcln-dev libyaml-cpp-dev libeigen3-dev libfmt-dev
          catch2 libcli11-dev nlohmann-json3-dev libbenchmark-dev gnuplot-nox libmujoco-dev
          coinor-libipopt-dev           # biped optimize (IPOPT, the NLP solver)
          libfccp-dev                   # biped simulate --plan (reads a gait.csv back)
          libsundials-dev               # biped passive (CVODE, its root finding for heel strike)
          clang libclang-rt-14-dev      # make fuzz (libFuzzer)
          clang-tidy clang-format       # make lint, make format
          python3-sympy                 # make bench: the SymPy peer (bench/sympy_pipeline.py)
          python3-dev python3-pybind11 python3-numpy python3-pytest python3-yaml  # import bipedgen (python/) and its tests
          python3-scipy                 # tests/passive_goswami.py: the passive walk by an independent route
          python3-matplotlib python3-pil   # examples/plot_walk.py and its test
          python3-distributed              # examples/design_sweep.py, gait_library.py (dask.distributed)
          liburdfdom-dev liburdfdom-tools  # bipedgen import-urdf (urdfdom), and check_urdf for its tests
          libosmesa6-dev)                  # biped simulate --video: MuJoCo offscreen, headless (the GIF by python3-pil)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "bipedgen: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  sudo apt-get update -qq
  sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "bipedgen: cannot install packages without root. Run:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
