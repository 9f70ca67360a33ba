#!/usr/bin/env bash
# One-time (idempotent) set-up: Debian's YADE, a venv on Debian's python3.11, pinned packages.
# Fast when everything is present: it only compares a stamp and runs one import check.
set -euo pipefail
cd "$(dirname "$0")/.."

PY=/usr/bin/python3.11
VENV=.venv
STAMP="$VENV/.installed"

say() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"
    elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then sudo "$@"
    else die "need root to run: $* -- run 'sudo apt-get update && sudo apt-get install -y yade python3.11-venv' yourself, then re-run make"
    fi
}

apt_install() {
    say "installing Debian packages: $*"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null
}

# 1. Debian's python3.11: the only interpreter that loads YADE's compiled modules.
[ -x "$PY" ] || apt_install python3.11 python3.11-venv
[ -x "$PY" ] || die "$PY not found; YADE 2023.02a needs Debian's python3.11 (apt-get install python3.11)"
"$PY" -c 'import ensurepip' 2>/dev/null || apt_install python3.11-venv

# 2. YADE from Debian.
if [ ! -x /usr/bin/yade ] || [ ! -d /usr/lib/x86_64-linux-gnu/yade-double/py ]; then
    apt_install yade
fi

# 2b. Debian's chromium for the test that opens the HTML report (make test sets WITH_BROWSER=1;
#     ~1-2 min once). Without root the browser part of that test is skipped, with the reason.
if [ "${WITH_BROWSER:-0}" = 1 ] && ! command -v chromium >/dev/null; then
    if [ "$(id -u)" = 0 ] || { command -v sudo >/dev/null && sudo -n true 2>/dev/null; }; then
        apt_install chromium
    else
        say "chromium missing and no root: the report's browser check will be skipped"
    fi
fi

# 3. The venv, rebuilt if it was made from another interpreter.
if [ -x "$VENV/bin/python" ]; then
    base=$("$VENV/bin/python" -c 'import sys; print(sys.base_prefix)')
    if [ "$base" != "/usr" ]; then
        say "$VENV was built from $base, not Debian's /usr/bin/python3.11: rebuilding it"
        rm -rf "$VENV"
    fi
fi
[ -x "$VENV/bin/python" ] || { say "creating $VENV from $PY"; "$PY" -m venv "$VENV"; }

want=$(cat requirements.txt constraints.txt | sha256sum | cut -d' ' -f1)
if [ "$(cat "$STAMP" 2>/dev/null)" != "$want" ]; then
    say "installing pinned Python packages (constraints.txt)"
    "$VENV/bin/python" -m pip install -q --upgrade pip
    "$VENV/bin/python" -m pip install -q -r requirements.txt -c constraints.txt
    echo "$want" > "$STAMP"
fi

# 4. The check that matters: YADE, numba, pandas and pyvista in one process (vtk first).
"$VENV/bin/python" scripts/check_env.py || die "environment check failed (see above); run 'rm -rf .venv && make test' to rebuild"
