#!/usr/bin/env bash
# Installs the Debian packages flightsim needs (only those missing), builds the library and the
# command line (Release) in build/, then the Python module: a virtual environment .venv (Debian's
# /usr/bin/python3) with the pinned python/requirements.txt, and `flightsim` built into it,
# linking the library just built (build dir build/python, or FLIGHTSIM_PYTHON_BUILD_DIR). Only
# what the main job needs: the tests and benchmarks are scripts/test.sh's.
# Safe to run again: it installs nothing that is there and rebuilds only what changed.
# Environment: FLIGHTSIM_EXTRA_PACKAGES (more Debian packages), FLIGHTSIM_BUILD_DIR (default
# build), FLIGHTSIM_CMAKE_ARGS (first configure only), FLIGHTSIM_BUILD_TARGET (default
# flightsim_cli: the library and the program), FLIGHTSIM_PYTHON=0 (no Python module: the
# sanitizer and fuzzer builds).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build libgtest-dev libeigen3-dev libsundials-dev
  libceres-dev libyaml-cpp-dev libexpat1-dev libcli11-dev libfmt-dev libbenchmark-dev gnuplot-nox
  python3-venv python3-dev pybind11-dev)
if [ "${FLIGHTSIM_EXTRA_PACKAGES:-}" != "" ]; then
  read -r -a extra <<<"$FLIGHTSIM_EXTRA_PACKAGES"
  packages+=("${extra[@]}")
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

build_dir=${FLIGHTSIM_BUILD_DIR:-build}
python=${FLIGHTSIM_PYTHON:-1}

# The Python environment: the pinned requirements are installed again only when the file's hash
# changed. Mostly downloading and unpacking, so it runs while the library compiles.
venv=.venv
requirements=python/requirements.txt
requirements_pid=""
if [ "$python" != 0 ]; then
  if [ ! -x "$venv/bin/python" ]; then
    echo "setup: creating $venv"
    /usr/bin/python3 -m venv "$venv"
  fi
  requirements_hash=$(sha256sum "$requirements" | cut -d' ' -f1)
  if [ "$(cat "$venv/.requirements.sha256" 2>/dev/null)" != "$requirements_hash" ]; then
    echo "setup: installing $requirements into $venv (beside the build)"
    rm -f "$venv/.requirements.sha256"
    ("$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$requirements" &&
      echo "$requirements_hash" >"$venv/.requirements.sha256") &
    requirements_pid=$!
    # A failed build stops the script: the install beside it stops too.
    trap '[ -z "$requirements_pid" ] || kill "$requirements_pid" 2>/dev/null || true' EXIT
  fi
fi

if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${FLIGHTSIM_CMAKE_ARGS:-} >/dev/null
fi
cmake --build "$build_dir" -j "$(nproc)" --target "${FLIGHTSIM_BUILD_TARGET:-flightsim_cli}"
[ "$python" = 0 ] && exit 0
if [ -n "$requirements_pid" ]; then
  status=0
  wait "$requirements_pid" || status=$?
  requirements_pid=""
  if [ "$status" -ne 0 ]; then
    echo "setup: installing $requirements into $venv failed" >&2
    exit 1
  fi
fi

# The module, only when a file it is built from is newer than the last install.
stamp=$venv/.flightsim-module
changed=""
if [ -f "$stamp" ]; then
  changed=$(find python include "$build_dir/libflightsim.a" -type f -newer "$stamp" \
    -not -path 'python/tests/*' -not -name '*.pyc' -print -quit)
fi
if [ ! -f "$stamp" ] || [ -n "$changed" ]; then
  # The module links this build's library (FLIGHTSIM_LIBRARY_DIR, python/CMakeLists.txt): src/
  # is compiled once, for the program and the module alike.
  echo "setup: building the Python module into $venv"
  touch "$stamp.new"
  launcher=""
  command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
  CMAKE_ARGS="$launcher -DFLIGHTSIM_LIBRARY_DIR=$PWD/$build_dir" "$venv/bin/python" -m pip \
    install --quiet --disable-pip-version-check --no-build-isolation --no-deps \
    --config-settings=build-dir="$PWD/${FLIGHTSIM_PYTHON_BUILD_DIR:-$build_dir/python}" ./python
  mv "$stamp.new" "$stamp"
fi
