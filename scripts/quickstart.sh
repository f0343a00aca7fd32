#!/usr/bin/env bash
# First command of the README's quick start: installs missing build dependencies (Debian
# packages), configures and builds cellframe in ./build, runs the walkthrough example and shows the
# command-line tool (build/cellframe) and its commands.
# Usage: scripts/quickstart.sh [--deps-only]
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian 12 packages cellframe needs to build, test and benchmark.
packages=(g++ cmake make pkg-config ccache libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
          libcli11-dev nlohmann-json3-dev liborocos-kdl-dev python3 pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest chromium)
# CI's extra tools: clang and its runtime for the fuzzer, clang-format for the layout check.
if [[ "${CELLFRAME_FUZZ_DEPS:-0}" == 1 ]]; then packages+=(clang libclang-rt-14-dev clang-format); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "quickstart: installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
[[ "${1:-}" == "--deps-only" ]] && exit 0

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build build -j"$(nproc)" --target walkthrough cellframe_cli
./build/examples/walkthrough
# The Python module (docs/python.md), when CMake found pybind11 and the Python headers.
targets=$(cmake --build build --target help)  # (not `| grep -q`: with pipefail its early exit fails the pipe)
if [[ "$targets" == *cellframe_python* ]]; then
  cmake --build build -j"$(nproc)" --target cellframe_python
  python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' build/CMakeCache.txt)
  echo
  echo "quickstart: the Python module is built: $PWD/build/python (PYTHONPATH=build/python $python, or"
  echo "quickstart: cmake --install build puts it in the interpreter's site-packages):"
  PYTHONPATH=build/python "$python" -c "import cellframe; print(cellframe.Pose.from_xyzwpr(550,0,300,180,0,90))"
else
  echo
  echo "quickstart: the Python module is NOT built: CMake did not find pybind11 (pybind11-dev) or the Python"
  echo "quickstart: development files (python3-dev) for its interpreter; see the configure output above."
fi
if [[ -x build/cellframe ]]; then
  echo
  echo "quickstart: the command-line tool is built: $PWD/build/cellframe (cmake --install build puts it in"
  echo "quickstart: <prefix>/bin, with the docs in <prefix>/share/doc/cellframe). Its commands:"
  echo
  ./build/cellframe --help
fi
