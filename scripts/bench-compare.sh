#!/usr/bin/env bash
# Runs the project's benchmark and the SciPy/python-control peer in the same run and prints
# both, with the speed-up of each workload (peer seconds / project seconds).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! python3 -c "import numpy, scipy, control" 2>/dev/null; then
  python3 -m pip install --quiet numpy scipy control
fi
cargo build --release -q --bin bench
ours=$(target/release/bench)
peer=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python3 bench/peer.py 2>/dev/null)
peer_control="{}"
if [ -f bench/peer_control.py ]; then
  peer_control=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python3 bench/peer_control.py 2>/dev/null || echo '{}')
fi
python3 - "$ours" "$peer" "$peer_control" <<'PY'
import json, sys
ours, peer, peer_control = (json.loads(a) for a in sys.argv[1:4])
peer = {**{k: v for k, v in peer.items() if isinstance(v, (int, float))},
        **{k: v for k, v in peer_control.items() if isinstance(v, (int, float))}}
rows = {}
for key, t in ours.items():
    if not isinstance(t, float):
        continue
    p = peer.get(key)
    rows[key] = {"truckride_s": t, "peer_s": p, "speedup": (p / t) if p else None}
print(json.dumps(rows, indent=2))
PY
