#!/usr/bin/env bash
# Runs the README's quick-start commands on a freshly debootstrapped Debian (no cmake, no libclang,
# no g++), to prove that the Makefile installs everything the build needs. Optional, needs root,
# debootstrap and the network to Debian's mirror; never run by `make test`.
#
#   sudo scripts/fresh_system_check.sh [ROOTFS] [MAKE TARGETS...]     (default: /tmp/strider-rootfs demo)
#
# The rootfs gets only what every machine of this project's kind has before the project touches it:
# make, gcc (the linker Rust needs), git, ca-certificates and python3. The Rust toolchain is bind-mounted from
# the host (rustup cannot be fetched here). The repository is cloned into the rootfs from this checkout.
# The machine's network trusts an egress CA (the host's /usr/local/share/ca-certificates and the
# SSL_CERT_FILE / NODE_EXTRA_CA_CERTS / PIP_CERT variables every machine of this kind sets): the
# rootfs gets the same CA and variables, nothing else of the host's configuration.
set -euo pipefail
root=${1:-/tmp/strider-rootfs}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(demo)
repo=$(cd "$(dirname "$0")/.." && pwd)
mirror=$(grep -m1 -h '^URIs:' /etc/apt/sources.list.d/debian.sources 2>/dev/null | awk '{print $2}')
mirror=${mirror:-http://deb.debian.org/debian}

if [ ! -x "$root/usr/bin/apt-get" ]; then
  debootstrap --variant=minbase bookworm "$root" "$mirror"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"
mounts=()
cleanup() { for ((i=${#mounts[@]}-1; i>=0; i--)); do umount -l "${mounts[$i]}" 2>/dev/null || true; done; }
trap cleanup EXIT
bind() { mkdir -p "$root$2"; mount --bind "$1" "$root$2"; mounts+=("$root$2"); }
mount -t proc proc "$root/proc"; mounts+=("$root/proc")
bind /dev /dev
bind "${RUSTUP_HOME:-$HOME/.rustup}" /root/.rustup
bind "${CARGO_HOME:-$HOME/.cargo}" /root/.cargo

mkdir -p "$root/usr/local/share/ca-certificates"
cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/" 2>/dev/null || true
ca=/etc/ssl/certs/ca-certificates.crt
env_vars=(HOME=/root PATH=/root/.cargo/bin:/usr/sbin:/usr/bin:/sbin:/bin
  SSL_CERT_FILE=$ca NODE_EXTRA_CA_CERTS=$ca PIP_CERT=$ca REQUESTS_CA_BUNDLE=$ca CURL_CA_BUNDLE=$ca)
chroot "$root" /usr/bin/env -i "${env_vars[@]}" bash -euc '
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq make gcc git ca-certificates python3 >/dev/null
  update-ca-certificates >/dev/null'
chroot "$root" /usr/bin/env -i "${env_vars[@]}" bash -euc '
  for p in cmake libclang-dev g++ nodejs npm chromium python3-venv; do
    if dpkg-query -W -f="\${Status}" $p 2>/dev/null | grep -q "install ok installed"; then
      echo "the rootfs already has $p: not a fresh system"; exit 1
    fi
  done
  echo "rootfs has none of cmake, libclang-dev, g++, nodejs, npm, chromium, python3-venv"
'
rm -rf "$root/root/strider"
git clone -q "$repo" "$root/root/strider"
for t in "${targets[@]}"; do
  echo "== make $t in the fresh rootfs"
  chroot "$root" /usr/bin/env -i "${env_vars[@]}" CI=true \
    bash -euc "cd /root/strider && make $t"
done
echo "fresh-system check passed: make ${targets[*]}"
