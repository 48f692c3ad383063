#!/usr/bin/env bash
# Installs faultbench's build and run dependencies from Debian 12 packages.
# Idempotent: it asks apt only for the packages that are not installed yet.
set -euo pipefail

packages=(
  build-essential clang lld cmake ninja-build pkg-config clang-format clang-tidy
  libbullet-dev liburdfdom-dev libeigen3-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libsqlite3-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libpng-dev libplplot-dev plplot-driver-cairo
  libsvm-dev
  libserd-dev libraptor2-dev librasqal3-dev libxml2-dev libicu-dev bison
  librosbag-storage-dev pluginlib-dev libclass-loader-dev librcpputils-dev librcutils-dev
  libament-index-cpp-dev
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev libactionlib-msgs-dev
  libdiagnostic-msgs-dev libtf2-msgs-dev libros-rosgraph-msgs-dev python3-rosbag
  openmpi-bin libopenmpi-dev
  konclude libowlapi-java default-jdk-headless weka
  python3
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
