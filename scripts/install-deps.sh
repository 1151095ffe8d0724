#!/usr/bin/env bash
# Installs every Debian package exoservo builds and tests with. Idempotent: packages already
# present are left alone, so a second run only checks. Debian packages only (bookworm or newer).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # core / kinematics (Boost: header-only lockfree::spsc_queue for the loop's mailbox)
  libeigen3-dev libyaml-cpp-dev libboost-dev
  # apps (cpp-httplib: robot-server's MJPEG camera stream)
  libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libcpp-httplib-dev
  # vision
  libopencv-dev libvisp-dev libapriltag-dev libfreenect-dev
  # sim
  libmujoco-dev libqhull-dev  # mujoco's CMake target names /usr/include/libqhull_r
  # calibration
  libceres-dev
  # tests and benchmarks (Orocos KDL is a reference implementation, used only there)
  libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev
)

if [[ ${EUID:-$(id -u)} -ne 0 ]]; then
  echo "install-deps.sh: must run as root (it calls apt-get); try: sudo bash scripts/install-deps.sh" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps.sh: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps.sh: installing ${#missing[@]} package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
if ! apt-get update -qq; then
  echo "install-deps.sh: apt-get update failed (is the Debian archive reachable?)" >&2
  exit 1
fi

unavailable=()
for p in "${missing[@]}"; do
  candidate=$(apt-cache policy "$p" 2>/dev/null | awk '/Candidate:/ {print $2}')
  if [[ -z "$candidate" || "$candidate" == "(none)" ]]; then
    unavailable+=("$p")
  fi
done
if [[ ${#unavailable[@]} -gt 0 ]]; then
  echo "install-deps.sh: not available from the configured Debian archive: ${unavailable[*]}" >&2
  exit 1
fi

if ! apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/exoservo-install-deps.log 2>&1; then
  tail -n 30 /tmp/exoservo-install-deps.log >&2
  echo "install-deps.sh: apt-get install failed; full log in /tmp/exoservo-install-deps.log" >&2
  exit 1
fi
echo "install-deps.sh: done"
