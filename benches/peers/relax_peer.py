#!/usr/bin/env python3
"""Relax a knitc model with plain numpy/scipy: the script a researcher would otherwise write.

Reads the model JSON of `knitc build FILE -o model.json` (MODEL.md §6) and relaxes it by
(a) the paper's damped position Verlet exactly as MODEL.md §4, and (b) scipy's L-BFGS-B on the
elastic energy. Prints one JSON line per method on stdout and, with --positions, writes the
final positions so that benches/peers.rs can compare them with knitc's.

    python relax_peer.py model.json --positions out.json [--methods verlet,lbfgs]

Timing (time.perf_counter) covers the solve only: loading the JSON into arrays is excluded, as
knitc's timing excludes the model build. The forces are summed per spring with np.bincount, the
idiomatic way; --knitc-order sums them in knitc's order instead, which makes the Verlet
trajectory bitwise equal to knitc's. On single-bed fabrics the order does not matter (1e-13); on
double-bed ones it does: compressed springs make the flat start unstable, rounding differences
grow, and on cable2x2 the two orders stop 3 pitches apart (docs/performance.md, "Peers").
"""

import argparse
import json
import math
import sys
import time

import numpy as np
import scipy
from scipy.optimize import minimize


def load(path):
    """The model as numpy arrays: positions (n, 3), spring ends a, b, stiffness k, rest L."""
    with open(path) as f:
        doc = json.load(f)
    if doc.get("format") != "knitc-model":
        sys.exit(f"{path}: not a knitc-model file")
    x = np.array([m["position"] for m in doc["masses"]], dtype=float).reshape(-1, 3)
    springs = doc["springs"]
    a = np.array([s["a"] for s in springs], dtype=np.intp)
    b = np.array([s["b"] for s in springs], dtype=np.intp)
    k = np.array([s["k"] for s in springs], dtype=float)
    rest = np.array([s["rest"] for s in springs], dtype=float)
    return doc["params"], x, a, b, k, rest


class Springs:
    """Forces and energy of the spring network; every spring joins masses a and b."""

    def __init__(self, params, n, a, b, k, rest, knitc_order=False):
        self.n, self.a, self.b, self.k, self.rest = n, a, b, k, rest
        p = params["wale_pitch"]
        self.tiny = 1e-12 * p  # shorter springs exert no force (MODEL.md §4)
        self.unit = params["k_yarn"] * p  # one unit of yarn tension, the residual's scale
        self.evaluations = 0
        self.order = None
        if knitc_order:
            # Every spring end sorted by (mass, spring), knitc's adjacency order, so that each
            # mass's force is summed in the same order as knitc's and rounds the same way.
            ends = np.concatenate([a, b])
            spring = np.concatenate([np.arange(len(a)), np.arange(len(a))])
            self.order = np.lexsort((spring, ends))
            self.ends = ends[self.order]

    def forces(self, x, with_energy=False):
        """Net spring force on every mass: F_a += k(|d|-L) d/|d|, F_b -= the same.

        With with_energy, also E = sum 1/2 k (|d| - L)^2 from the same lengths.
        """
        self.evaluations += 1
        d = x[self.b] - x[self.a]
        length = np.sqrt(d[:, 0] ** 2 + d[:, 1] ** 2 + d[:, 2] ** 2)
        stretch = self.k * (length - self.rest)
        scale = np.divide(stretch, length, out=np.zeros_like(length), where=length >= self.tiny)
        f = scale[:, None] * d
        out = np.empty((self.n, 3))
        if self.order is None:
            for c in range(3):
                on_a = np.bincount(self.a, f[:, c], self.n)
                out[:, c] = on_a - np.bincount(self.b, f[:, c], self.n)
        else:
            w = np.concatenate([f, -f])[self.order]
            for c in range(3):
                out[:, c] = np.bincount(self.ends, w[:, c], self.n)
        if with_energy:
            return out, 0.5 * np.sum(self.k * (length - self.rest) ** 2)
        return out

    def energy_and_gradient(self, flat):
        """The energy and its gradient (minus the forces), as scipy.optimize wants them."""
        forces, energy = self.forces(flat.reshape(-1, 3), with_energy=True)
        return energy, -forces.ravel()

    def residual(self, forces):
        """rho = max_i |F_i| / (k_y p)."""
        return float(np.max(np.linalg.norm(forces, axis=1), initial=0.0)) / self.unit

    def gershgorin(self):
        """lambda = max_i sum_j 2 k_ij, a bound on the stiffness matrix's largest eigenvalue."""
        per_mass = np.bincount(self.a, 2 * self.k, self.n)
        per_mass += np.bincount(self.b, 2 * self.k, self.n)
        return float(np.max(per_mass, initial=0.0))


def verlet(params, x0, springs):
    """The paper's damped position Verlet from rest, stopping when rho < tolerance."""
    m, c, tol = params["mass"], params["damping"], params["tolerance"]
    max_steps = int(params["max_steps"])
    lam = springs.gershgorin()
    bound = 0.9 * 2.0 * math.sqrt(m / lam) if lam > 0 else 1.0
    dt = params["dt"] if 0 < params["dt"] <= bound else bound  # a larger dt is clamped
    keep = 1.0 - c * dt / m
    push = dt * dt / m
    x, previous = x0.copy(), x0.copy()
    f = springs.forces(x)
    steps = 0
    while True:
        rho = springs.residual(f)
        if not math.isfinite(rho) or rho < tol or steps >= max_steps:
            break
        x, previous = x + keep * (x - previous) + push * f, x
        steps += 1
        f = springs.forces(x)
    return x, steps, rho, {"dt": dt}


def lbfgs(params, x0, springs):
    """scipy's L-BFGS-B on the elastic energy with the analytic gradient.

    gtol bounds each gradient component; dividing by sqrt(3) makes every mass's force norm,
    and so rho, fall below the tolerance. ftol = 0 leaves gtol as the only stopping rule.
    """
    tol = params["tolerance"]
    result = minimize(
        springs.energy_and_gradient,
        x0.ravel(),
        jac=True,
        method="L-BFGS-B",
        options={
            "gtol": tol * springs.unit / math.sqrt(3.0),
            "ftol": 0.0,
            "maxiter": int(params["max_steps"]),
            "maxfun": 10 * int(params["max_steps"]),
        },
    )
    x = result.x.reshape(-1, 3)
    rho = springs.residual(springs.forces(x))
    springs.evaluations -= 1  # the check above is not part of the solve
    return x, int(result.nit), rho, {"message": str(result.message)}


METHODS = {"verlet": verlet, "lbfgs": lbfgs}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", help="model JSON from `knitc build FILE -o model.json`")
    parser.add_argument("--positions", help="write the final positions per method (JSON) here")
    parser.add_argument("--methods", default="verlet,lbfgs", help="comma-separated: verlet, lbfgs")
    parser.add_argument(
        "--knitc-order",
        action="store_true",
        help="sum each mass's forces in knitc's order (for the exactness check, not for timing)",
    )
    parser.add_argument(
        "--best-of",
        type=int,
        default=1,
        help="repeat each solve up to N times (while one takes under 2 s); report the fastest",
    )
    args = parser.parse_args()
    params, x0, a, b, k, rest = load(args.model)
    final = {}
    for name in args.methods.split(","):
        seconds = math.inf
        for _ in range(max(args.best_of, 1)):
            springs = Springs(params, len(x0), a, b, k, rest, args.knitc_order)
            clock = time.perf_counter()
            x, steps, rho, extra = METHODS[name](params, x0, springs)
            elapsed = time.perf_counter() - clock
            seconds = min(seconds, elapsed)
            if elapsed > 2.0:
                break
        final[name] = x.tolist()
        _, energy = Springs(params, len(x0), a, b, k, rest).forces(x, with_energy=True)
        line = {
            "method": name,
            "steps": steps,
            "force_evaluations": springs.evaluations,
            "seconds": seconds,
            "residual": rho,
            "converged": bool(rho < params["tolerance"]),
            "energy": float(energy),
            "masses": len(x0),
            "numpy": np.__version__,
            "scipy": scipy.__version__,
        }
        line.update(extra)
        print(json.dumps(line), flush=True)
    if args.positions:
        with open(args.positions, "w") as f:
            json.dump(final, f)


if __name__ == "__main__":
    main()
