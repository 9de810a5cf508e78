#!/usr/bin/env bash
# One entry point for a fresh machine: sets up .venv on first use, then runs a job.
#   ./run.sh demo    draw a town and drive its tracks with the shipped default (outputs in out/)
#   ./run.sh test    run the test suite
#   ./run.sh setup   only create/refresh the environment
# Environment: PYTHON (default python3), PML_TORCH_SPEC (default torch==2.13.0, a CPU build here),
# TORCH_INDEX_URL (e.g. https://download.pytorch.org/whl/cpu elsewhere, to avoid a CUDA download).
set -euo pipefail
cd "$(dirname "$0")"
VENV=.venv
PY=${PYTHON:-python3}

setup() {
  if [ ! -x "$VENV/bin/python" ]; then
    "$PY" -m venv "$VENV"
  fi
  if ! "$VENV/bin/python" -c "import torch" 2>/dev/null; then
    "$VENV/bin/pip" install -q "${PML_TORCH_SPEC:-torch==2.13.0}" ${TORCH_INDEX_URL:+--index-url "$TORCH_INDEX_URL"}
  fi
  if ! "$VENV/bin/python" -c "import pml_sumo, pytest" 2>/dev/null; then
    "$VENV/bin/pip" install -q -e ".[test]"
  fi
}

case "${1:-demo}" in
  setup) setup ;;
  test)  # from inside tests/, so that no process (pytest, its subprocesses, Ray workers) imports the
          # source folder pml_sumo/ in place of the installed package; paths may start with tests/
    setup; shift || true
    args=(); for a in "$@"; do args+=("${a#tests/}"); done
    cd tests && exec "../$VENV/bin/pytest" -p no:cacheprovider ${args[@]+"${args[@]}"} ;;
  demo) setup; shift || true; exec "$VENV/bin/pml-sumo" demo "$@" ;;
  *) echo "usage: ./run.sh [demo|test|setup]" >&2; exit 2 ;;
esac
