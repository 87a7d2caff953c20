#!/usr/bin/env python3
"""Independent numpy/SciPy implementation of the exact-delay mean squares in closed form.

Each wheel i gets its own copy of the road filter, driven by the same white noise w (intensity
W = 2 alpha v sigma^2) delayed by tau_i = L_i / v:

    x' = A x + sum_i b_i w(t - tau_i),   A = [[A_mech, B_mech], [0, -alpha v I_5]]   (23 states)

The stationary covariance is P = sum_{i,j} M_ij with, for d = tau_i - tau_j,

    M_ij = X_ij expm(A^T d)      if d >= 0,      M_ij = expm(-A d) X_ij      if d < 0,
    A X_ij + X_ij A^T + W b_i b_j^T = 0.

Derivation: x(t) = int_0^inf expm(A s) sum_i b_i w(t - s - tau_i) ds, so
E[x x^T] = W sum_ij int expm(A s) b_i b_j^T expm(A^T u) with u = s + d and s, u >= 0.
For d >= 0 the integral runs over s >= 0 and factors as X_ij expm(A^T d); for d < 0 it runs over
s >= -d and factors as expm(-A d) X_ij.

This is the straightforward pairwise form a SciPy user would write (25 Sylvester solves with
scipy.linalg.solve_continuous_lyapunov, which accepts a non-symmetric right-hand side, and one
scipy.linalg.expm per distinct delay difference); it shares no code with the project's Rust
implementation. `--verify` checks it against adaptive quadrature of
the exact-delay PSD, (W / pi) int_0^inf |C_z (j w I - A)^-1 sum_i b_i e^{-j w tau_i}|^2 dw, with
scipy.integrate.quad_vec (QUADPACK's Gauss-Kronrod-21 rule on vector integrands) on a fine
piecewise split of [0, inf).

Prints the 24 mean squares (14 performance variables, 5 axle accelerations, 5 dynamic tire
forces, in the project's variable order) as JSON; with `--bench`, {"exact_ms": median seconds}
of the closed form from the parameters (state space, solves, exponentials, outputs; the file is
read once outside the timing), 5 repeats after one warm-up, single-thread BLAS.

    python3 bench/peer_exact.py [--vehicle core/data/concave-vehicle.json] [--speed-kmh 90]
                                [--road smooth] [--verify] [--bench]
"""

import os

# Single-thread BLAS/LAPACK, as the other peers; must be set before numpy is imported.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import scipy.integrate  # noqa: E402
import scipy.linalg  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peer import N_DOF, VEHICLE_JSON, deflection_rows, load_vehicle, mechanics  # noqa: E402

ROADS_JSON = Path(__file__).resolve().parent.parent / "core" / "data" / "roads.json"
N_MECH = 2 * N_DOF
N_STATES = N_MECH + 5

KEYS = (
    ["tractor_bounce_acc", "tractor_pitch_acc", "semitrailer_bounce_acc", "semitrailer_pitch_acc"]
    + [f"suspension_{i}_deflection" for i in range(1, 6)]
    + [f"tire_{i}_deflection" for i in range(1, 6)]
    + [f"axle_{i}_acc" for i in range(1, 6)]
    + [f"tire_{i}_force" for i in range(1, 6)]
)


def road(name):
    """(alpha 1/m, sigma m) of a road preset of core/data/roads.json."""
    for r in json.loads(ROADS_JSON.read_text())["roads"]:
        if r["name"] == name:
            return r["alpha_per_m"], r["sigma_m"]
    raise SystemExit(f"unknown road {name!r}")


def delays(veh, v):
    """tau_i = L_i / v, L_i the distance of axle i behind axle 1 (docs/model.md §3)."""
    tractor_to_trailer = veh["A1"] + veh["B5"] + veh["A2"]
    lengths = np.array([
        0.0, veh["A1"] + veh["B1"], veh["A1"] + veh["B2"],
        tractor_to_trailer + veh["B3"], tractor_to_trailer + veh["B4"],
    ])
    return lengths / v


def exact_delay_system(veh, v, alpha):
    """A (23x23), the input columns b_i (23x5) and C_z (24x23) with one road filter per wheel."""
    m, c, k, kq = mechanics(veh)
    minv = np.linalg.inv(m)
    a = np.zeros((N_STATES, N_STATES))
    a[:N_DOF, :N_DOF] = -minv @ c
    a[:N_DOF, N_DOF:N_MECH] = -minv @ k
    a[:N_DOF, N_MECH:] = minv @ kq
    a[N_DOF:N_MECH, :N_DOF] = np.eye(N_DOF)
    a[N_MECH:, N_MECH:] = -alpha * v * np.eye(5)
    b = np.zeros((N_STATES, 5))
    b[N_MECH:, :] = np.eye(5)
    g, _ = deflection_rows(veh)
    cz = np.zeros((24, N_STATES))
    cz[0:4] = a[0:4]  # body accelerations r''
    cz[4:9, N_DOF:N_MECH] = g  # suspension deflections
    tire = np.zeros((5, N_STATES))  # u_i - q_i
    tire[:, N_DOF + 4:N_MECH] = np.eye(5)
    tire[:, N_MECH:] = -np.eye(5)
    cz[9:14] = tire
    cz[14:19] = a[4:9]  # axle accelerations
    cz[19:24] = np.diag(veh["kt"]) @ tire  # dynamic tire forces
    return a, b, cz


def closed_form_covariance(a, b, tau, w):
    """P = sum_ij M_ij (module docstring): 25 Sylvester solves and the matrix exponentials."""
    n, count = b.shape
    p = np.zeros((n, n))
    exps = {}
    for i in range(count):
        for j in range(count):
            x = scipy.linalg.solve_continuous_lyapunov(a, -w * np.outer(b[:, i], b[:, j]))
            d = tau[i] - tau[j]
            if d == 0.0:
                p += x
                continue
            if abs(d) not in exps:
                exps[abs(d)] = scipy.linalg.expm(a * abs(d))
            e = exps[abs(d)]
            p += x @ e.T if d > 0.0 else e @ x
    return 0.5 * (p + p.T)


def closed_form_mean_squares(veh, v, alpha, sigma):
    a, b, cz = exact_delay_system(veh, v, alpha)
    p = closed_form_covariance(a, b, delays(veh, v), 2.0 * alpha * v * sigma**2)
    return np.einsum("ij,jk,ik->i", cz, p, cz), a, p


def quadrature_mean_squares(veh, v, alpha, sigma, scale):
    """(W/pi) int_0^inf |H_k(jw)|^2 dw of every output, each divided by scale[k]."""
    a, b, cz = exact_delay_system(veh, v, alpha)
    tau = delays(veh, v)
    w = 2.0 * alpha * v * sigma**2

    def integrand(omega):
        rhs = b @ np.exp(-1j * omega * tau)
        h = cz @ np.linalg.solve(1j * omega * np.eye(N_STATES) - a, rhs)
        return (w / np.pi) * np.abs(h) ** 2 / scale

    # Panels of 2 rad/s (a fraction of the delay-difference periods 2 pi / tau_ij) up to
    # 400 rad/s, then widths growing by 1/8 per panel, then the tail [1e5, inf) mapped by quad_vec.
    edges = list(np.arange(0.0, 400.0, 2.0))
    while edges[-1] < 1e5:
        edges.append(edges[-1] * 1.125)
    edges[-1] = 1e5
    total = np.zeros(len(scale))
    error = np.zeros(len(scale))
    for lo, hi in zip(edges[:-1], edges[1:]):
        val, err = scipy.integrate.quad_vec(integrand, lo, hi, epsabs=1e-15, epsrel=1e-12)
        total += val
        error += err
    val, err = scipy.integrate.quad_vec(integrand, 1e5, np.inf, epsabs=1e-15, epsrel=1e-12)
    return total + val, error + err


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicle", type=Path, default=VEHICLE_JSON)
    parser.add_argument("--speed-kmh", type=float, default=90.0)
    parser.add_argument("--road", default="smooth")
    parser.add_argument("--verify", action="store_true",
                        help="also integrate the exact-delay PSD and report the relative difference")
    parser.add_argument("--bench", action="store_true",
                        help="print {\"exact_ms\": median seconds} of the closed form only")
    args = parser.parse_args()
    veh = load_vehicle(args.vehicle)
    v = args.speed_kmh / 3.6
    alpha, sigma = road(args.road)

    if args.bench:
        work = lambda: closed_form_mean_squares(veh, v, alpha, sigma)  # noqa: E731
        work()
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            work()
            times.append(time.perf_counter() - t0)
        print(json.dumps({"exact_ms": statistics.median(times)}))
        return

    ms, _, p = closed_form_mean_squares(veh, v, alpha, sigma)
    eig = np.linalg.eigvalsh(p)
    out = {
        "vehicle": str(args.vehicle.name),
        "speed_kmh": args.speed_kmh,
        "road": args.road,
        "mean_squares": dict(zip(KEYS, ms.tolist())),
        "covariance_min_eig_over_max": float(eig[0] / eig[-1]),
    }
    if args.verify:
        ratio, err = quadrature_mean_squares(veh, v, alpha, sigma, ms)
        out["quadrature_over_closed_form_minus_1"] = dict(zip(KEYS, (ratio - 1.0).tolist()))
        out["quadrature_error_estimate_relative"] = float(err.max())
        out["max_relative_difference"] = float(np.abs(ratio - 1.0).max())
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
