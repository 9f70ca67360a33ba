#!/usr/bin/env bash
# ESyS-Particle 2.3.5 (Debian package esys-particle), only for the benchmark rule esys_vs_ours
# (not needed by `make reproduce` or `make test`). Idempotent: nothing to do when installed.
set -euo pipefail
if [ -x /usr/bin/esysparticle ] && command -v mpirun >/dev/null; then exit 0; fi
as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"
    elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then sudo "$@"
    else
        echo "[esys] need root: run 'sudo apt-get update && sudo apt-get install -y esys-particle'" >&2
        exit 1
    fi
}
echo "[esys] installing Debian package esys-particle"
as_root apt-get update -qq
as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq esys-particle >/dev/null
[ -x /usr/bin/esysparticle ] || { echo "[esys] /usr/bin/esysparticle missing after install" >&2; exit 1; }
