#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs .ci/run on a clean clone inside a fresh Debian 12 root: debootstrap --variant=minbase
# plus git, nothing else installed, no compiler cache. This is the cold machine CI must fit
# on; the stage times it prints are the ones README quotes.
#   tools/fresh_root_ci.sh [--root DIR] [--rev REV] [--shared DIR] [--keep] [--first-result]
# --first-result runs the README's first command (setup, then segmenting the sample) instead
# of .ci/run: how long a new user waits for a first result.
# Needs root and debootstrap (apt-get install debootstrap). The clone goes to
# DIR/ci/choreoseg and ../shared beside it is bind-mounted read-only (as CI has it), so the
# shared-data tests run too. The log is DIR/ci/ci.log; the exit code is .ci/run's.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
root=/var/tmp/choreoseg-fresh-root
rev=HEAD
shared="$src/../shared"
keep=0
first_result=0
while (($#)); do
  case "$1" in
    --root) root=$2; shift 2 ;;
    --rev) rev=$2; shift 2 ;;
    --shared) shared=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    --first-result) first_result=1; shift ;;
    *) echo "usage: $0 [--root DIR] [--rev REV] [--shared DIR] [--keep] [--first-result]" >&2; exit 2 ;;
  esac
done
[[ $(id -u) -eq 0 ]] || { echo "fresh_root_ci: must run as root (debootstrap, chroot, mounts)" >&2; exit 2; }
command -v debootstrap >/dev/null || { echo "fresh_root_ci: needs debootstrap (apt-get install debootstrap)" >&2; exit 2; }
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}

mounts=()
cleanup() {
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do umount -l "${mounts[i]}" 2>/dev/null || true; done
  ((keep)) || rm -rf --one-file-system "$root"
}
trap cleanup EXIT
mount_into() {  # mount_into TARGET mount-args...
  mkdir -p "$1"; mount "${@:2}" "$1"; mounts+=("$1")
}

if [[ -e "$root" ]]; then
  echo "fresh_root_ci: $root exists; remove it or pass another --root" >&2
  keep=1; exit 2
fi
start=$SECONDS
debootstrap --variant=minbase --include=git,ca-certificates bookworm "$root" "$mirror" >"$root.debootstrap.log" 2>&1 ||
  { echo "fresh_root_ci: debootstrap failed ($root.debootstrap.log)" >&2; exit 1; }
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
cp /etc/resolv.conf "$root/etc/resolv.conf"
# The host's own certificate authorities (/usr/local/share/ca-certificates): a network whose
# egress re-signs TLS needs them for npm's registry, as the host does. Nothing else is copied.
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
  chroot "$root" update-ca-certificates >/dev/null 2>&1 ||
    echo "fresh_root_ci: update-ca-certificates failed in the root" >&2
fi
echo "fresh_root_ci: debootstrap took $((SECONDS - start)) s" >&2

mount_into "$root/proc" -t proc proc
mount_into "$root/sys" -t sysfs sys
mount_into "$root/dev" --bind /dev
mount_into "$root/dev/pts" --bind /dev/pts
mount_into "$root/dev/shm" -t tmpfs tmpfs  # Chromium needs a writable /dev/shm
if [[ -d "$shared" ]]; then
  mount_into "$root/ci/shared" --bind -o ro "$shared"
else
  echo "fresh_root_ci: no shared data at $shared; the shared-data tests will skip" >&2
fi
git clone -q --no-local "$src" "$root/ci/choreoseg"
git -C "$root/ci/choreoseg" checkout -q --detach "$(git -C "$src" rev-parse "$rev")"

what='.ci/run'
run='time bash .ci/run'
if ((first_result)); then
  # The README's first command, word for word.
  what='the first command'
  run='time bash -c "tools/setup.sh && build/choreoseg segment data/sample/dance.bvh --audio data/sample/song.wav --offset 0.25 >/dev/null"'
fi
echo "fresh_root_ci: running $what in $root (log: $root/ci/ci.log)" >&2
status=0
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  LANG=C.UTF-8 CI=true bash -c "cd /ci/choreoseg && $run" </dev/null >"$root/ci/ci.log" 2>&1 ||
  status=$?
grep -E "^ci: |tests passed|tests failed|skipped|^real" "$root/ci/ci.log" >&2 || true
echo "fresh_root_ci: $what exited $status after $((SECONDS - start)) s in all" >&2
((keep)) && echo "fresh_root_ci: kept $root" >&2
exit "$status"
