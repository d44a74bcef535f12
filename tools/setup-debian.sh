#!/usr/bin/env bash
# Installs what building and testing emDavid needs on a fresh Debian 12 (run as
# root). Everything comes from Debian's archive; nothing is downloaded at build
# or run time. Re-running is cheap: apt skips what is installed.
set -euo pipefail
packages=(
  cmake g++ make pkg-config python3            # build; python3 (>= 3.11, tomllib) runs hw_regs/gen_regs.py
  clang libclang-rt-14-dev                     # libFuzzer campaigns (tools/fuzz.sh)
  libgtest-dev libgmock-dev libbenchmark-dev   # tests and benchmarks
  libpng-dev zlib1g-dev libglm-dev nlohmann-json3-dev
  libgles-dev libegl-dev                       # Khronos GLES 1.1 / EGL headers
  libgles1 libegl1 libegl-mesa0 libgl1-mesa-dri libglapi-mesa  # Mesa llvmpipe, the conformance peer (tests/conformance)
  libcli11-dev libfmt-dev libopenexr-dev       # host tools of sve/ and cachesim/ (CLI, formatting, float frames)
  python3-matplotlib                           # sve-sweep's error-against-run-time plot (docs/VERIFICATION.md)
  libdraco-dev draco                           # the demo apps' Draco mesh assets (apps/assets)
  libusb-1.0-0-dev                             # the USB link (links/, docs/USB.md)
  crossbuild-essential-armel crossbuild-essential-arm64 qemu-user  # cross builds, apps under qemu (docs/CROSS.md)
)
# The cross builds link the apps against Debian's Draco for the target, the
# USB link against its libusb and the CLIs against its fmt. Their runtime
# libraries are named too, and installed in a second apt-get after the host's
# packages. The suite cross-builds for armel only; `setup-debian.sh arm64`
# adds the aarch64 target (tools/cross-build.sh arm64, docs/CROSS.md).
# libc6 is Multi-Arch: same (one version on every architecture) and the
# security archive has no armel: unpinned, apt may take a target's libc6 from
# bookworm-security, which then needs the host and armel at that version. So
# the targets' libc6 is pinned to the build host's.
targets=(armel)
for a in "$@"; do
  case $a in
    arm64) targets+=(arm64) ;;
    -h | --help)
      echo "usage: tools/setup-debian.sh [arm64]   (as root) installs the build, test and armel cross packages;"
      echo "       arm64 also installs the aarch64 cross packages (tools/cross-build.sh arm64)"
      exit 0 ;;
    *) echo "setup-debian: unknown target '$a' (the suite needs none; 'arm64' adds the aarch64 cross packages)" >&2; exit 2 ;;
  esac
done
cross_packages=()
for a in "${targets[@]}"; do
  cross_packages+=(libc6:$a libgcc-s1:$a libstdc++6:$a libdraco-dev:$a libusb-1.0-0-dev:$a libfmt-dev:$a)
  # A new foreign architecture leaves its packages missing below, so the
  # apt-get update that follows fetches its package lists.
  dpkg --print-foreign-architectures | grep -qx "$a" || dpkg --add-architecture "$a"
done
missing() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
host_missing=($(missing "${packages[@]}"))
cross_missing=($(missing "${cross_packages[@]}"))
if ((${#host_missing[@]} + ${#cross_missing[@]})); then
  echo "setup-debian: installing ${host_missing[*]} ${cross_missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  ((${#host_missing[@]} == 0)) || apt-get install -y -qq "${host_missing[@]}"
  if ((${#cross_missing[@]})); then
    libc_version=$(dpkg-query -W -f='${Version}' "libc6:$(dpkg --print-architecture)")
    apt-get install -y -qq $(printf '%s\n' "${cross_missing[@]}" | sed "s/^libc6:.*/&=$libc_version/")
  fi
fi
