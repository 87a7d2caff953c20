#!/usr/bin/env python3
"""SciPy / python-control peer for the standard workloads `h2_full` and `h2_lsm2`.

LQG/H2 design of docs/model.md §10-§11 the way a Python user with numpy, SciPy and python-control
would do it: Table 4.1 weights, rho = 1e-8, sensor noise V = 1e-6; `control.lqr` with the cross
term N for the gain, `control.lqe` for the Kalman filter (both SciPy's Schur-method CARE without
slycot), the 46-state closed loop on [x; x_hat] (5.39-5.40), its covariance with
`scipy.linalg.solve_continuous_lyapunov` (5.43) and the 14 variants mu_i E[z_i^2] (5.44).
The model (thesis-optimum preset, 90 km/h, smooth road, Pade-1) is built once, outside the timed
region, by `peer.py`'s functions. Each time is the median of repeats after one warm-up.

Prints one JSON object on stdout: {"h2_full": s, "h2_lsm2": s, "checks": {...}, "details": {...}}.
`checks.filter_at_v_1e-10` reports what SciPy's CARE does with full-state measurement at
V = 1e-10 (it is expected to fail or lose accuracy there).

    env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python3 bench/peer_control.py [--repeats N]
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import scipy  # noqa: E402
import scipy.linalg  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peer import (  # noqa: E402
    deflection_rows, load_vehicle, mechanics, median_time, noise_intensity, state_space,
)

try:
    import control
except ImportError:
    sys.exit("python-control is needed: pip install control")

WEIGHTS_JSON = Path(__file__).resolve().parent.parent / "core" / "data" / "control-weights.json"
RHO = 1e-8
SENSOR_NOISE = 1e-6


def actuator_input(veh):
    """B_u (23x5): forces in parallel with the suspensions, [-M^-1 G^T; 0; 0] (4.10)."""
    m, _, _, _ = mechanics(veh)
    g, _ = deflection_rows(veh)
    bu = np.zeros((23, 5))
    bu[:9] = -np.linalg.solve(m, g.T)
    return bu


def measurement_matrices(veh, a):
    """C_y of the measurement sets full, lsm1 (d_i' and d_i), lsm2 (rows 1..4 of A)."""
    g, _ = deflection_rows(veh)
    lsm1 = np.zeros((10, 23))
    lsm1[:5, :9] = g
    lsm1[5:, 9:18] = g
    return {"full": np.eye(23), "lsm1": lsm1, "lsm2": a[:4].copy()}


def care_residual(a, b, q, r, x, n=None):
    """Relative residual of A^T X + X A + Q - (XB + N) R^-1 (B^T X + N^T) = 0."""
    n = np.zeros_like(b) if n is None else n
    f = b.T @ x + n.T
    fk = f.T @ np.linalg.solve(r, f)
    atx = a.T @ x
    res = atx + atx.T + q - fk
    return float(np.linalg.norm(res) / (np.linalg.norm(q) + 2 * np.linalg.norm(atx) + np.linalg.norm(fk)))


def h2_design(model, cy, v=SENSOR_NOISE, rho=RHO):
    """Both Riccati equations, the 46-state loop, its covariance and the 14 variants."""
    a, b, bu, cz, dz, mu, w = (model[k] for k in ("a", "b", "bu", "cz", "dz", "mu", "w"))
    q = np.diag(mu)
    q_tilde = cz.T @ q @ cz
    r_tilde = rho * np.eye(5) + dz.T @ q @ dz
    # python-control insists on exactly symmetric weights
    k, _, _ = control.lqr(a, bu, (q_tilde + q_tilde.T) / 2, (r_tilde + r_tilde.T) / 2, cz.T @ q @ dz)
    ny = cy.shape[0]
    lk, _, _ = control.lqe(a, b, cy, w * np.eye(1), v * np.eye(ny))
    bk = bu @ k
    acl = np.block([[a, -bk], [lk @ cy, a - bk - lk @ cy]])
    bn = np.block([[b, np.zeros((23, ny))], [np.zeros((23, 1)), lk]])
    sn = np.diag(np.r_[w, np.full(ny, v)])
    x = scipy.linalg.solve_continuous_lyapunov(acl, -bn @ sn @ bn.T)
    cz46 = np.hstack([cz, -dz @ k])
    return mu * np.einsum("ij,jk,ik->i", cz46, x, cz46)


def filter_at_tiny_noise(model, cy, v=1e-10):
    """What SciPy's CARE gives for the Kalman filter at V = 1e-10."""
    a, b, w = model["a"], model["b"], model["w"]
    try:
        p = scipy.linalg.solve_continuous_are(a.T, cy.T, w * (b @ b.T), v * np.eye(cy.shape[0]))
    except Exception as e:  # noqa: BLE001 - report whatever SciPy raises
        return {"ok": False, "error": f"{type(e).__name__}: {e}"}
    return {"ok": True, "relative_residual": care_residual(a.T, cy.T, w * (b @ b.T),
                                                           v * np.eye(cy.shape[0]), p)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=11, help="repeats per workload (>= 5)")
    args = parser.parse_args()
    veh = load_vehicle()
    a, b, cz = state_space(veh)
    bu = actuator_input(veh)
    dz = np.zeros((14, 5))
    dz[:4] = bu[:4]
    mu = np.array(json.loads(WEIGHTS_JSON.read_text())["table_4_1_mu"])
    model = {"a": a, "b": b, "bu": bu, "cz": cz, "dz": dz, "mu": mu, "w": noise_intensity()}
    sets = measurement_matrices(veh, a)

    passive = scipy.linalg.solve_continuous_lyapunov(a, -noise_intensity() * (b @ b.T))
    passive_ms = np.einsum("ij,jk,ik->i", cz, passive, cz)
    checks = {}
    for name in ("full", "lsm2"):
        variants = h2_design(model, sets[name])
        checks[f"h2_{name}_improvement_percent"] = (100 * (1 - variants / (mu * passive_ms))).tolist()
    checks["filter_at_v_1e-10"] = {name: filter_at_tiny_noise(model, cy) for name, cy in sets.items()}

    repeats = max(args.repeats, 5)
    t_full, times_full = median_time(lambda: h2_design(model, sets["full"]), repeats)
    t_lsm2, times_lsm2 = median_time(lambda: h2_design(model, sets["lsm2"]), repeats)
    print(json.dumps({
        "h2_full": t_full,
        "h2_lsm2": t_lsm2,
        "checks": checks,
        "details": {
            "times_s": {"h2_full": times_full, "h2_lsm2": times_lsm2},
            "numpy": np.__version__,
            "scipy": scipy.__version__,
            "control": control.__version__,
            "control_uses_slycot": bool(control.exception.slycot_check()),
        },
    }))


if __name__ == "__main__":
    main()
