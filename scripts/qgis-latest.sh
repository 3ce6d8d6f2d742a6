#!/usr/bin/env bash
# make test-qgis-latest: the whole suite inside a root of Debian's unstable suite, whose QGIS, Python and
# numpy are the newest Debian has (QGIS 3.44 on Python 3.14 with numpy 2, where Debian 12 has 3.40, 3.11, 1.24).
#
# The root is built once under build/qgis-latest (or $TINEDGES_QGIS_LATEST_CACHE, for CI runs that share a
# cache) and refreshed by stages, each redone when its inputs change: the root itself (this script's package
# list; rebuilt from nothing when it does not run QGIS), the test tools (requirements-test.txt), and the
# plugin's packages, installed as a user gets them: by the plugin's own Install code (tinedges:
# installdependencies) into the QGIS profile, for QGIS's Python and for the worker Python that holds pymeshlab.
# The working tree is bound in at its own path, with /proc and /dev; every mount is undone however the run ends.
#
#   scripts/qgis-latest.sh [build|test [pytest arguments…]|shell|run COMMAND…]
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
. "$here/scripts/debian-source.sh"
[ "$(id -u)" -eq 0 ] || exec sudo --preserve-env=TINEDGES_QGIS_LATEST_CACHE,PIP_INDEX_URL,PIP_CERT,HTTP_PROXY,HTTPS_PROXY \
    bash "$0" "$@"  # chroot and mount need root
cache=${TINEDGES_QGIS_LATEST_CACHE:-$here/build/qgis-latest}
root=$cache/root
suite=unstable
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
# what a user of Debian's QGIS has, the worker Python beside it, and what the suite needs (make test's tools)
packages="qgis python3-qgis qgis-providers xvfb xauth python3-pip python3-venv python3-scipy python3-matplotlib
    python3.13 python3.13-venv libopengl0 qttools5-dev-tools zip unzip git make ca-certificates"
venv=/opt/tinedges-venv                   # the test tools, inside the root
apt_options=(-o Acquire::Check-Valid-Until=false -o Acquire::Retries=5 -o APT::Install-Recommends=false)
shared=$(dirname "$here")/shared          # the real samples beside the repository (tests/conftest.py)

log() { printf 'qgis-latest: %s\n' "$*" >&2; }

# the URI of the machine's own Debian entry (scripts/debian-source.sh): no mirror is ever named here
debian_uri() {
    local codename uri
    codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
    uri=$(debian_field URIs "$codename")
    [ -n "$uri" ] || { log "no Debian '$codename' entry in the apt sources to derive $suite from"; exit 1; }
    echo "$uri"
}

# a command, up to four times with a growing pause: the mirror and the index sometimes fail for a moment
retry() {
    local attempt
    for attempt in 1 2 3 4; do
        "$@" && return 0
        [ "$attempt" -lt 4 ] || break
        log "failed (attempt $attempt), retrying in $((attempt * 15)) s: $*"
        sleep $((attempt * 15))
    done
    return 1
}

stamp_of() { printf '%s\n' "$@" | sha256sum | cut -c1-16; }

# --- mounts: /proc, /dev, the tree and the samples inside the root, undone on any exit -----------------------
mounted=()
bind() {  # bind SOURCE TARGET-inside-root [ro]
    mkdir -p "$2"
    mount --bind "$1" "$2"
    mounted+=("$2")
    [ "${3:-}" != ro ] || mount -o remount,bind,ro "$2"
}
unmount_all() {
    local i
    for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
        umount "${mounted[i]}" 2>/dev/null || umount -l "${mounted[i]}" 2>/dev/null || true
    done
    mounted=()
}
trap unmount_all EXIT
trap 'exit 130' INT TERM HUP

# What a killed run left mounted under a folder is unmounted before the folder is removed: rm -rf would
# otherwise reach through a bind into /dev or the working tree.
release() {  # release DIR: unmount everything under DIR, or stop
    local dir point
    dir=$(readlink -m "$1")
    for point in $(awk -v d="$dir/" 'index($2, d) == 1 {print $2}' /proc/mounts | sort -r); do
        umount "$point" 2>/dev/null || umount -l "$point"
    done
    ! awk -v d="$dir/" 'index($2, d) == 1 {found=1} END {exit !found}' /proc/mounts ||
        { log "cannot unmount what is mounted under $dir; not removing it"; exit 1; }
}

remove() {  # remove DIR: release it, then delete it
    [ -e "$1" ] || return 0
    release "$1"
    rm -rf --one-file-system "$1"
}

mount_system() {  # mount_system ROOT
    bind /proc "$1/proc"
    bind /dev "$1/dev"
    [ ! -d /dev/pts ] || bind /dev/pts "$1/dev/pts"
    [ ! -d /dev/shm ] || bind /dev/shm "$1/dev/shm"
    copy_network_settings "$1"
}

# pip inside the root reaches the package index as the machine's pip does: its settings and certificates
host_cert=${PIP_CERT:-$(sed -n 's/^ *cert *= *//p' /etc/pip.conf 2>/dev/null | head -1)}
root_cert=/etc/tinedges-host-ca.crt
copy_network_settings() {  # copy_network_settings ROOT
    rm -f "$1/etc/resolv.conf"
    cp -L /etc/resolv.conf "$1/etc/resolv.conf"
    [ ! -f /etc/pip.conf ] || cp /etc/pip.conf "$1/etc/pip.conf"
    [ -z "$host_cert" ] || [ ! -f "$host_cert" ] || cp -L "$host_cert" "$1$root_cert"
}

in_root() {  # in_root ROOT COMMAND…: a clean environment, as a login would give, and pip's network settings
    local where=$1 keep=()
    shift
    local name
    for name in PIP_INDEX_URL PIP_EXTRA_INDEX_URL PIP_DEFAULT_TIMEOUT HTTP_PROXY HTTPS_PROXY NO_PROXY; do
        [ -z "${!name:-}" ] || keep+=("$name=${!name}")
    done
    [ ! -f "$where$root_cert" ] || keep+=("PIP_CERT=$root_cert")
    env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
        TERM="${TERM:-dumb}" DEBIAN_FRONTEND=noninteractive "${keep[@]}" chroot "$where" "$@"
}

# --- stage 1: the root ------------------------------------------------------------------------------------------
root_runs() {  # the cache is usable: its stamp is complete and its QGIS starts
    [ -f "$root/.tinedges-root" ] && [ -x "$root/usr/bin/qgis_process" ] || return 1
    mount_system "$root"
    local ok=0
    in_root "$root" env QT_QPA_PLATFORM=offscreen qgis_process --version >/dev/null 2>&1 || ok=1
    in_root "$root" dpkg --audit >/dev/null 2>&1 || ok=1
    unmount_all
    return $ok
}

apt_install() {  # apt_install ROOT: the package list, with apt's own retries and ours
    retry in_root "$1" apt-get "${apt_options[@]}" update -q
    retry in_root "$1" apt-get "${apt_options[@]}" install -y -q $packages
    in_root "$1" apt-get clean
}

debootstrap_into() {  # debootstrap_into DIR URI: a minimal root, from nothing
    remove "$1"
    debootstrap --variant=minbase --keyring="$keyring" "$suite" "$1" "$2"
}

build_root() {
    local uri fresh=$cache/root.new
    uri=$(debian_uri)
    if ! command -v debootstrap >/dev/null; then
        retry apt-get "${apt_options[@]}" update -q
        retry apt-get "${apt_options[@]}" install -y -q debootstrap
    fi
    log "building a root of Debian $suite in $root (a few minutes, about 3 GB)"
    remove "$fresh"
    mkdir -p "$cache"
    # signatures are checked against Debian's keyring; a failed download starts the root again
    retry debootstrap_into "$fresh" "$uri"
    mount_system "$fresh"
    apt_install "$fresh"
    unmount_all
    stamp_of "$packages" >"$fresh/.tinedges-root"
    remove "$root"
    mv "$fresh" "$root"
}

refresh_root() {  # the package list changed: install what it adds into the root there is
    log "installing the changed package list into $root"
    mount_system "$root"
    apt_install "$root"
    unmount_all
    stamp_of "$packages" >"$root/.tinedges-root"
}

ensure_root() {
    if ! root_runs; then
        build_root
    elif [ "$(cat "$root/.tinedges-root")" != "$(stamp_of "$packages")" ]; then
        refresh_root
    fi
}

# --- the tree inside the root -------------------------------------------------------------------------------
# The tree is bound in at its own path. Three of its folders are the root's own there: QGIS's settings
# (.qgis-settings, pytest-qgis's profile), the wheelhouse (wheels for the root's Pythons) and ext-libs, the
# developer's packages folder, which inside the root is the profile's folder that the plugin's Install filled.
settings=$here/.qgis-settings
mount_tree() {
    mount_system "$root"
    bind "$here" "$root$here"
    mkdir -p "$cache/qgis-settings" "$cache/wheelhouse"
    bind "$cache/qgis-settings" "$root$(readlink -m "$settings")"
    bind "$cache/wheelhouse" "$root$(readlink -m "$here/build/wheelhouse")"
    [ ! -d "$shared" ] || bind "$shared" "$root$shared" ro
    local common  # a worktree's .git names the repository's, which make package (git archive) reads
    common=$(git -C "$here" rev-parse --path-format=absolute --git-common-dir 2>/dev/null || true)
    [ -z "$common" ] || [ "${common#"$here"/}" != "$common" ] || bind "$common" "$root$common" ro
}

qgis_in_root() {  # qgis_in_root COMMAND…: as QGIS and the tests run there (offscreen, the tree's plugin path)
    in_root "$root" env QT_QPA_PLATFORM=offscreen QGIS_PLUGINPATH="$here/build/qgis-plugins" \
        QGIS_CUSTOM_CONFIG_PATH="$settings" QGIS_OPTIONS_PATH="$settings" "$@"
}

# --- stage 2: the test tools and the wheelhouse ---------------------------------------------------------------
ensure_venv() {
    local stamp
    stamp=$(stamp_of "$(cat "$here/requirements-test.txt")")
    [ "$(cat "$root$venv/.tinedges-stamp" 2>/dev/null)" != "$stamp" ] || return 0
    log "installing the test tools (requirements-test.txt) into $venv"
    rm -rf "$root$venv"
    in_root "$root" python3 -m venv --system-site-packages "$venv"
    retry in_root "$root" "$venv/bin/python" -m pip install -q --disable-pip-version-check \
        -r "$here/requirements-test.txt"
    echo "$here/ext-libs" >"$(echo "$root$venv"/lib/python3*/site-packages)/tin_edge_detection_ext_libs.pth"
    echo "$stamp" >"$root$venv/.tinedges-stamp"
}

# the wheels of requirements.txt for QGIS's Python and the worker's, for the offline install tests; the stamp
# is the one scripts/setup-debian.sh writes, so the tests' wheelhouse fixture takes it as it is
ensure_wheelhouse() {
    local python
    cmp -s "$cache/wheelhouse/.requirements" "$here/requirements.txt" && return 0
    log "downloading the wheels of requirements.txt for the root's Pythons"
    rm -rf "$cache/wheelhouse"/*.whl
    for python in python3 python3.13; do
        retry in_root "$root" "$python" -m pip download -q --disable-pip-version-check --no-deps \
            -d "$here/build/wheelhouse" -r "$here/requirements.txt"
    done
    cp "$here/requirements.txt" "$cache/wheelhouse/.requirements"
}

# --- stage 3: the plugin's packages, through the plugin's own Install -----------------------------------------
# With the worker's Python set to python3.13 the Install fills both folders: QGIS's (py314) and the worker's.
set_worker_python() {  # set_worker_python PATH: the provider setting ('' clears it), in the profile's QGIS3.ini
    qgis_in_root python3 -c '
import sys
from qgis.PyQt.QtCore import QSettings
settings = QSettings(sys.argv[1], QSettings.Format.IniFormat)
key = "Processing/Configuration/TINEDGES_PYTHON_INTERPRETER"
settings.setValue(key, sys.argv[2]) if sys.argv[2] else settings.remove(key)
settings.sync()
' "$settings/profiles/default/QGIS/QGIS3.ini" "$1"
}

ensure_plugin_packages() {
    local stamp folder
    stamp=$(stamp_of "$(cat "$here/requirements.txt")" "$(cat "$here/core/workers/packages.py")")
    if [ "$(cat "$cache/qgis-settings/.tinedges-stamp" 2>/dev/null)" != "$stamp" ]; then
        log "installing the plugin's packages with its Install code (tinedges:installdependencies)"
        qgis_in_root qgis_process plugins enable tin_edge_detection >/dev/null 2>&1 || true
        set_worker_python /usr/bin/python3.13
        retry qgis_in_root stdbuf -oL qgis_process run tinedges:installdependencies -- REINSTALL=true ||
            { set_worker_python ""; exit 1; }
        set_worker_python ""
        echo "$stamp" >"$cache/qgis-settings/.tinedges-stamp"
    fi
    folder=$(qgis_in_root python3 -c '
import sys
sys.path.insert(0, sys.argv[1])
from tin_edge_detection.core.workers import packages
print(packages.packages_folder(sys.argv[2], packages.read_requirements()))
' "$here/build/qgis-plugins" "$settings/profiles/default")
    bind "$root$folder" "$root$(readlink -m "$here/ext-libs")" ro
    share_packages_with_workers
}

# pytest-xdist's workers each have a QGIS profile of their own (pytest-qgis: .qgis-settings/gwN): each sees the
# packages folders the Install filled in the profile (QGIS's Python's and the worker Python's), as links
share_packages_with_workers() {
    local python="$cache/qgis-settings/profiles/default/python" worker folder
    for worker in $(seq 0 $(($(nproc) - 1))); do
        mkdir -p "$cache/qgis-settings/gw$worker/profiles/default/python"
        for folder in "$python"/tinedges-packages-*; do
            [ -d "$folder" ] || continue
            ln -sfn "../../../../profiles/default/python/$(basename "$folder")" \
                "$cache/qgis-settings/gw$worker/profiles/default/python/$(basename "$folder")"
        done
    done
}

versions() {
    qgis_in_root qgis_process --version 2>/dev/null | grep -E '^(QGIS [0-9]|Qt |Python |GDAL|PROJ)' |
        sed 's/^/qgis-latest: /' >&2 || true
    in_root "$root" "$venv/bin/python" -c 'import numpy; print("qgis-latest: numpy", numpy.__version__)' >&2
    in_root "$root" python3.13 --version | sed 's/^/qgis-latest: worker (second) /' >&2
}

prepare() {
    ensure_root
    mkdir -p "$here/build/qgis-plugins"
    ln -sfn "$here" "$here/build/qgis-plugins/tin_edge_detection"
    mount_tree
    ensure_venv
    ensure_wheelhouse
    ensure_plugin_packages
    versions
}

case "${1:-test}" in
    build) prepare ;;
    test)
        shift || true
        prepare
        qgis_in_root bash -c 'cd "$1" && for ts in i18n/*.ts; do lrelease -silent "$ts" -qm "${ts%.ts}.qm"; done' \
            _ "$here"
        [ $# -gt 0 ] || set -- -n auto tests  # the whole suite on every core, as make test runs it
        qgis_in_root bash -c 'cd "$1" && shift && exec "$0" -m pytest "$@"' "$venv/bin/python" "$here" "$@"
        ;;
    shell) prepare; qgis_in_root bash -c 'cd "$1" && exec bash -i' _ "$here" ;;
    run) shift; ensure_root; mount_tree; qgis_in_root bash -c 'cd "$0" && exec "$@"' "$here" "$@" ;;  # as is
    *) echo "usage: $0 [build|test [pytest arguments…]|shell|run COMMAND…]" >&2; exit 2 ;;
esac
