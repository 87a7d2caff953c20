#!/usr/bin/env bash
# Runs the project's benchmark and the SciPy/python-control peers in the same run and prints
# both, with the speed-up of each workload (peer seconds / project seconds), and the ratio of
# the closed-form exact-delay mean squares to their quadrature measured in the same run.
# A peer that fails stops the script with its error.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! python3 -c "import numpy, scipy, control" 2>/dev/null; then
  python3 -m pip install --quiet numpy scipy control
fi
cargo build --release -q --bin bench
ours=$(target/release/bench)
# Prints the peer's JSON; on failure its stderr and exit status 1 (which stops the script).
run_peer() {
  local out err
  err=$(mktemp)
  if ! out=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python3 "$@" 2>"$err"); then
    echo "bench-compare: peer '$*' failed:" >&2
    cat "$err" >&2
    rm -f "$err"
    return 1
  fi
  rm -f "$err"
  printf '%s' "$out"
}
peer=$(run_peer bench/peer.py)
peer_control=$(run_peer bench/peer_control.py)
peer_exact=$(run_peer bench/peer_exact.py --bench)
python3 - "$ours" "$peer" "$peer_control" "$peer_exact" <<'PY'
import json, sys
ours, *peers = (json.loads(a) for a in sys.argv[1:])
peer = {k: v for p in peers for k, v in p.items() if isinstance(v, (int, float))}
rows = {}
for key, t in ours.items():
    if not isinstance(t, float):
        continue
    p = peer.get(key)
    rows[key] = {"truckride_s": t, "peer_s": p, "speedup": (p / t) if p else None}
rows["exact_ms_quadrature_over_closed_form"] = ours["exact_ms_quadrature"] / ours["exact_ms"]
print(json.dumps(rows, indent=2))
PY
