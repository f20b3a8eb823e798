#!/usr/bin/env bash
# Installs every Debian 12 package omnitopo needs to build, test, fuzz, lint and benchmark (run as root).
# Idempotent: when everything is installed already it changes nothing and needs no network.
set -euo pipefail

# The one list of the project's Debian packages.
PACKAGES=(
  # toolchain
  cmake g++ make pkg-config python3
  # core
  libeigen3-dev
  # planner and solvers
  libompl-dev libnlopt-cxx-dev coinor-libipopt-dev
  # tests and benchmarks
  librapidcheck-dev libgtest-dev libgmock-dev libbenchmark-dev
  # perception: camera models' remap, stereo matching (StereoSGBM), image files in the tools
  libopencv-dev
  # simulator and application: world files, JSON output, command line, figures (and a font for their text)
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libcairo2-dev fonts-dejavu-core
  # the ROS1 node, replay and export (harness/ros, app/ros): roscpp, librosbag, the message headers, the .msg files
  # gencpp generates quadrotor_msgs and mavros_msgs from, roscore for the closed-loop test
  libroscpp-dev librosbag-dev libsensor-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libvisualization-msgs-dev
  libstd-srvs-dev libtf2-msgs-dev ros-std-msgs ros-geometry-msgs python3-genmsg python3-gencpp ros-core
  # fuzzing (libFuzzer, ASan, UBSan) and the format and lint checks
  clang libclang-rt-14-dev clang-format clang-tidy
  # API documentation of the public headers
  doxygen
)

missing=()
for p in "${PACKAGES[@]}"; do
  if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)" != "install ok installed" ]]; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install_deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install_deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
