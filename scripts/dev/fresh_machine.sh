#!/usr/bin/env bash
# The README on a new machine: a clean Debian 12 root (debootstrap --variant=minbase, from the
# Debian mirror this machine's apt uses), a clean clone of HEAD in it, and in that root, as root
# like a new user on a fresh install:
#   1. the README's two commands exactly as written, each timed (scripts/quickstart.sh, then
#      scripts/test.sh: the whole test suite);
#   2. scripts/dev/install_check.sh (cmake --install, find_package(drpack), the Python module from the
#      prefix and from `pip install .`);
#   3. the peers (lammps, liggghts, yade), installed only now so that the README's commands ran
#      without them, and the tests that run their decks and import the specimen.
# Any failure fails the run. Needs root; removes the root at the end unless KEEP_ROOT=1.
#   scripts/dev/fresh_machine.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$PWD
[ "$(id -u)" -eq 0 ] || { echo "fresh_machine.sh: needs root (debootstrap, chroot)" >&2; exit 2; }
if ! command -v debootstrap >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap >/dev/null
fi

# The mirror of the host's Debian suites: deb822 sources first, then a one-line sources.list.
mirror=$(sed -n 's/^URIs: *\([^ ]*\/debian\)$/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n1)
[ -n "$mirror" ] || mirror=$(awk '$1 == "deb" && $3 == "bookworm" { print $2; exit }' /etc/apt/sources.list 2>/dev/null)
[ -n "$mirror" ] || { echo "fresh_machine.sh: no Debian mirror found in /etc/apt" >&2; exit 2; }

root=$(mktemp -d /var/tmp/drpack-fresh.XXXXXX)
chmod 755 "$root"  # a root file system, which apt's unprivileged _apt user must traverse
unmount() {
  for m in dev/pts dev/shm dev proc sys; do umount -l "$root/$m" 2>/dev/null || true; done
}
cleanup() {
  unmount
  if [ "${KEEP_ROOT:-0}" = 1 ]; then echo "the root is kept: $root"; else rm -rf --one-file-system "$root"; fi
}
trap cleanup EXIT

timed() {  # timed LABEL COMMAND...: runs it, then prints how long it took
  local label=$1 start=$SECONDS
  shift
  "$@"
  echo "fresh machine: $label passed in $((SECONDS - start)) s"
}
in_root() {  # runs a command line in the root's clone, with a new user's environment
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -c "cd /root/drpack && $1"
}

bootstrap() {  # quiet unless it fails
  local log
  log=$(mktemp)
  debootstrap --variant=minbase bookworm "$root" "$mirror" >"$log" 2>&1 || { tail -n 30 "$log"; exit 1; }
  rm -f "$log"
}
timed "debootstrap --variant=minbase bookworm" bootstrap
# The suites a Debian 12 install has: updates and security beside the release, as on this host.
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/" && : >"$root/etc/apt/sources.list"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"
mount -t sysfs sys "$root/sys"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"
mount --bind /dev/shm "$root/dev/shm"  # Open MPI's shared memory between ranks
git clone --quiet --no-hardlinks "$src" "$root/root/drpack"

timed "scripts/quickstart.sh (README, first command)" in_root "scripts/quickstart.sh"
in_root "./build/drpack --version"
timed "scripts/test.sh (README, second command)" in_root "scripts/test.sh"
timed "scripts/dev/install_check.sh" in_root "scripts/dev/install_check.sh"
timed "the peers' install (lammps liggghts yade)" in_root \
  "DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends lammps liggghts yade >/dev/null"
timed "the tests that run the peers" in_root \
  "ctest --test-dir build --output-on-failure -R 'PeerDecks|LammpsImport'"
