#!/usr/bin/env bash
# Installs what the plugin needs on Debian 12: QGIS 3.40 LTR from the
# backports suite, Xvfb, Qt 5 tools, and the Python packages pinned in
# requirements*.txt. Idempotent: each step is skipped when already done.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
. "$here/scripts/debian-source.sh"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
. /etc/os-release
codename=${VERSION_CODENAME:-bookworm}
backports="${codename}-backports"
backports_list=/etc/apt/sources.list.d/tinedges-backports.sources

qgis_is_recent() {
    command -v qgis_process >/dev/null 2>&1 || return 1
    /usr/bin/python3 - <<'PY' 2>/dev/null
import sys
from qgis.core import Qgis
sys.exit(0 if Qgis.QGIS_VERSION_INT >= 34000 else 1)
PY
}

# The backports entry copies the URI and key of the machine's own Debian
# entry, so no mirror is ever named here.
write_backports_source() {
    [ -f "$backports_list" ] && return 0
    local uri keyring
    uri=$(debian_field URIs "$codename")
    keyring=$(debian_field Signed-By "$codename")
    if [ -z "$uri" ]; then
        echo "setup: no Debian '$codename' entry found in the apt sources to derive $backports from" >&2
        exit 1
    fi
    keyring=${keyring:-/usr/share/keyrings/debian-archive-keyring.gpg}
    printf 'Types: deb\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: %s\n' \
        "$uri" "$backports" "$keyring" | $sudo tee "$backports_list" >/dev/null
    echo "setup: wrote $backports_list from the existing Debian entry"
}

install_debian_packages() {
    local wanted="xvfb xauth zip unzip python3-venv python3-pip python3-scipy python3-matplotlib qttools5-dev-tools"
    local missing=""
    for p in $wanted; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
    if ! qgis_is_recent; then
        write_backports_source
        $sudo apt-get update -q
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends \
            -t "$backports" qgis python3-qgis qgis-providers $missing
    elif [ -n "$missing" ]; then
        $sudo apt-get update -q
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends $missing
    fi
}

# The runtime packages go into ext-libs/, which the plugin puts on sys.path,
# so QGIS desktop, qgis_process and the decimation worker all see them.
# --no-deps keeps Debian's numpy, which GDAL's bindings are built against.
install_runtime_packages() {
    local stamp="$here/ext-libs/.requirements"
    if [ -f "$stamp" ] && cmp -s "$stamp" "$here/requirements.txt"; then return 0; fi
    rm -rf "$here/ext-libs"
    /usr/bin/python3 -m pip install -q --disable-pip-version-check --no-deps \
        --target "$here/ext-libs" -r "$here/requirements.txt"
    cp "$here/requirements.txt" "$stamp"
}

# The wheels of requirements.txt in build/wheelhouse, for the test of a new
# user's install (tests/test_install_path.py), which installs from them offline.
download_wheelhouse() {
    local wheels="$here/build/wheelhouse" stamp="$here/build/wheelhouse/.requirements"
    if [ -f "$stamp" ] && cmp -s "$stamp" "$here/requirements.txt"; then return 0; fi
    mkdir -p "$wheels"
    /usr/bin/python3 -m pip download -q --disable-pip-version-check --no-deps -d "$wheels" \
        -r "$here/requirements.txt"
    cp "$here/requirements.txt" "$stamp"
}

# The test venv sees Debian's QGIS and numpy (--system-site-packages) and
# ext-libs (through a .pth file), and adds the pinned test tools.
install_test_venv() {
    local venv="$here/.venv" stamp="$here/.venv/.requirements-test"
    [ -x "$venv/bin/python" ] || /usr/bin/python3 -m venv --system-site-packages "$venv"
    local site
    site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
    echo "$here/ext-libs" > "$site/tin_edge_detection_ext_libs.pth"
    if [ -f "$stamp" ] && cmp -s "$stamp" "$here/requirements-test.txt"; then return 0; fi
    "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$here/requirements-test.txt"
    cp "$here/requirements-test.txt" "$stamp"
}

case "${1:-all}" in
    debian) install_debian_packages ;;
    python) install_runtime_packages; install_test_venv; download_wheelhouse ;;
    wheelhouse) download_wheelhouse ;;
    all) install_debian_packages; install_runtime_packages; install_test_venv; download_wheelhouse ;;
    *) echo "usage: $0 [debian|python|wheelhouse|all]" >&2; exit 2 ;;
esac
