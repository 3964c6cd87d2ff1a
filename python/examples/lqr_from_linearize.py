"""An LQR designed in Python from quadsim's linearisation, flown on the full model.

``linearize`` gives the exact model's A and B at hover; the zero-order hold at the controller
period (4 ms) is the matrix exponential of [[A, B], [0, 0]] dt (a Taylor series: its norm is
small at this period); the discrete Riccati equation is iterated to a fixed point; the gain
holds a 0.5 m offset start at the origin. numpy only.

    python python/examples/lqr_from_linearize.py
"""

from pathlib import Path

import numpy as np

import quadsim

ROOT = Path(__file__).resolve().parents[2]
af = quadsim.Airframe.from_urdf(str(ROOT / "models" / "quadrotor.urdf"))
A, B = quadsim.linearize(af)
period = 0.004


def expm(m: np.ndarray, terms: int = 30) -> np.ndarray:
    out = np.eye(len(m))
    term = np.eye(len(m))
    for k in range(1, terms):
        term = term @ m / k
        out = out + term
    return out


n, m = B.shape
aug = np.zeros((n + m, n + m))
aug[:n, :n] = A
aug[:n, n:] = B
e = expm(aug * period)
Ad, Bd = e[:n, :n], e[:n, n:]
# Weights: position 10, yaw 1, the rest 0.1; throttles 10 (Bryson-like).
Q = np.diag([10, 10, 10, 1, 1, 1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1])
R = np.eye(m) * 10.0
P = Q.copy()
for _ in range(200_000):
    K = np.linalg.solve(R + Bd.T @ P @ Bd, Bd.T @ P @ Ad)
    P_next = Q + Ad.T @ P @ (Ad - Bd @ K)
    if np.max(np.abs(P_next - P)) < 1e-10 * np.max(np.abs(P)):
        P = P_next
        break
    P = P_next
K = np.linalg.solve(R + Bd.T @ P @ Bd, Bd.T @ P @ Ad)
poles = np.linalg.eigvals(Ad - Bd @ K)
print(f"largest closed-loop |pole| {np.max(np.abs(poles)):.5f} (< 1: stable)")

trim = af.hover_trim()
x_ref = np.array([0, 0, 10.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
model = quadsim.Model("full", af, state=x_ref + np.array([0.5, -0.5, 0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0]))
for k in range(round(8.0 / period)):
    u = np.clip(trim - K @ (model.state - x_ref), 0.0, 1.0)
    model.step_n(u, 0.001, 4)
err = np.linalg.norm(model.state[:3] - x_ref[:3])
print(f"after 8 s on the full model: {err * 1000:.3f} mm from the reference")
assert np.max(np.abs(poles)) < 1 and err < 0.01
