#!/usr/bin/env bash
# The crate layering of ARCHITECTURE.md is a rule: world and brain are independent,
# sim knows no Python, only crates/py links pyo3. Inside each crate, no two modules
# depend on each other, directly or round a circle (tools/module_cycles.py).
set -euo pipefail
cd "$(dirname "$0")/.."
fail=0
deps() { cargo tree -p "$1" -e normal --prefix none --format '{p}' 2>/dev/null | awk '{print $1}' | sort -u; }
forbid() {
  local crate=$1; shift
  local list; list=$(deps "$crate")
  for bad in "$@"; do
    if grep -qx "$bad" <<<"$list"; then
      echo "layering: $crate must not depend on $bad"; fail=1
    fi
  done
}
forbid animat-world animat-brain animat-sim pyo3 numpy
forbid animat-brain animat-world animat-sim rapier2d pyo3 numpy
forbid animat-sim pyo3 numpy
python3 tools/module_cycles.py crates/world/src crates/brain/src crates/cells/src \
  crates/sim/src crates/py/src || fail=1
[ "$fail" = 0 ] && echo "layering: ok"
exit $fail
