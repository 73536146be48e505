#!/usr/bin/env python3
"""Relax a knitc model with plain numpy/scipy: the script a researcher would otherwise write.

Reads the model JSON of `knitc build FILE -o model.json` (MODEL.md §6, version 1 or 2) and
relaxes it by (a) the paper's damped position Verlet exactly as MODEL.md §4, and (b) scipy's
L-BFGS-B on the energy. Version 2 adds the bending hinges (§3: energy k·(1 − cos(θ − θ₀)) on
the in-plane turning angle θ) and, with `planar` = 1, drops the z of every force so each mass
keeps its layer's z (L-BFGS-B then works on x and y only). Prints one JSON line per method on
stdout and, with --positions PREFIX, writes each method's final positions to PREFIX.METHOD.f64
(little-endian float64, x, y, z per mass: exact, where a JSON reader may round the last bit)
so that benches/peers.rs can compare them with knitc's.

    python relax_peer.py model.json --positions out [--methods verlet,lbfgs]

Timing (time.perf_counter) covers the solve only: loading the JSON into arrays is excluded, as
knitc's timing excludes the model build. The forces are scattered onto the masses with
np.bincount, the idiomatic way. --knitc-order sums each mass's forces as knitc does instead:
its spring ends in adjacency order (sorted by mass, then spring) dealt into four lanes that are
added pairwise, then the hinges' shares in hinge order; with it the Verlet trajectory is
knitc's, bit for bit where numpy's elementwise arithmetic rounds as Rust's does (it is there for
that check, not for timing). The automatic time step is knitc's rule (MODEL.md §4,
`Run::time_step`), which the JSON does not carry: Δt = 0.9·2·sqrt(m/λ̄), λ̄ the largest over
masses of Σ 2k over its springs plus, for each hinge on it, 2·16·k·(1/|e₁| + 1/|e₂|)² at the
initial positions (the hinge's stiffness scale with its edges shortened to a quarter).
"""

import argparse
import json
import math
import sys
import time

import numpy as np
import scipy
from scipy.optimize import minimize

LANES = 4


def load(path):
    """The model as a dict of numpy arrays (positions (n, 3), springs, hinges) and its params."""
    with open(path) as f:
        doc = json.load(f)
    if doc.get("format") != "knitc-model":
        sys.exit(f"{path}: not a knitc-model file")
    springs = doc["springs"]
    hinges = doc.get("hinges", [])  # version 1 has none
    model = {
        "x": np.array([m["position"] for m in doc["masses"]], dtype=float).reshape(-1, 3),
        "a": np.array([s["a"] for s in springs], dtype=np.intp),
        "b": np.array([s["b"] for s in springs], dtype=np.intp),
        "k": np.array([s["k"] for s in springs], dtype=float),
        "rest": np.array([s["rest"] for s in springs], dtype=float),
        "hinges": np.array([[h["a"], h["b"], h["c"]] for h in hinges], dtype=np.intp)
        .reshape(-1, 3),
        "angle": np.array([h["angle"] for h in hinges], dtype=float),
        "k_hinge": np.array([h["k"] for h in hinges], dtype=float),
    }
    return doc["params"], model


class Fabric:
    """Forces and energy of the springs and hinges; every spring joins masses a and b, every
    hinge (a, b, c) bends the chain a → b → c at b."""

    def __init__(self, params, model, knitc_order=False):
        self.n = len(model["x"])
        self.a, self.b, self.k, self.rest = model["a"], model["b"], model["k"], model["rest"]
        self.ha, self.hb, self.hc = model["hinges"].T
        self.kh = model["k_hinge"]
        p = params["wale_pitch"]
        self.tiny = 1e-12 * p  # shorter springs and hinge edges exert no force (MODEL.md §4)
        self.unit = params["k_yarn"] * p  # one unit of yarn tension, the residual's scale
        self.planar = bool(params.get("planar", 0))
        self.evaluations = 0
        self.knitc_order = knitc_order
        if knitc_order:
            # cos θ₀, sin θ₀ by the C library, as Rust's f64::cos (numpy may use its own SIMD).
            self.rest_cos = np.array([math.cos(t) for t in model["angle"]])
            self.rest_sin = np.array([math.sin(t) for t in model["angle"]])
            # Every spring end sorted by (mass, spring), knitc's adjacency order, and dealt
            # into four lanes per mass: end j of a mass goes to lane j mod 4.
            ends = np.concatenate([self.a, self.b])
            spring = np.concatenate([np.arange(len(self.a)), np.arange(len(self.a))])
            self.order = np.lexsort((spring, ends))
            ends = ends[self.order]
            first = np.searchsorted(ends, np.arange(self.n))
            self.lane_bins = ends * LANES + (np.arange(len(ends)) - first[ends]) % LANES
            # Each mass's spring sum first, then each hinge's share on a, b, c in hinge order.
            self.hinge_bins = np.concatenate([np.arange(self.n), model["hinges"].ravel()])
        else:
            self.rest_cos, self.rest_sin = np.cos(model["angle"]), np.sin(model["angle"])
            self.hinge_bins = np.concatenate([self.ha, self.hb, self.hc])

    def spring_forces(self, x, with_energy):
        """Net spring force on every mass: F_a += k(|d|-L) d/|d|, F_b -= the same; with
        with_energy also sum 1/2 k (|d| - L)^2."""
        d = x[self.b] - x[self.a]
        length = np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2])
        stretch = self.k * (length - self.rest)
        scale = np.divide(stretch, length, out=np.zeros_like(length), where=length >= self.tiny)
        f = scale[:, None] * d
        out = np.empty((self.n, 3))
        if self.knitc_order:
            w = np.concatenate([f, -f])[self.order]
            for c in range(3):
                lanes = np.bincount(self.lane_bins, w[:, c], LANES * self.n).reshape(-1, LANES)
                out[:, c] = (lanes[:, 0] + lanes[:, 1]) + (lanes[:, 2] + lanes[:, 3])
        else:
            for c in range(3):
                on_a = np.bincount(self.a, f[:, c], self.n)
                out[:, c] = on_a - np.bincount(self.b, f[:, c], self.n)
        energy = 0.5 * np.sum(self.k * (length - self.rest) ** 2) if with_energy else 0.0
        return out, energy

    def hinge_terms(self, x):
        """Per hinge: the in-plane edges, whether both are long enough, and sin φ, cos φ of
        φ = θ - θ₀ (θ from the edges' cross and dot products), and 1/|e₁|², 1/|e₂|²."""
        e1 = x[self.hb, :2] - x[self.ha, :2]
        e2 = x[self.hc, :2] - x[self.hb, :2]
        l1 = e1[:, 0] * e1[:, 0] + e1[:, 1] * e1[:, 1]
        l2 = e2[:, 0] * e2[:, 0] + e2[:, 1] * e2[:, 1]
        ok = (l1 >= self.tiny * self.tiny) & (l2 >= self.tiny * self.tiny)
        with np.errstate(divide="ignore", invalid="ignore"):
            r1 = 1.0 / l1
            r2 = 1.0 / l2
            inverse_norm = np.sqrt(r1 * r2)
            cos_t = (e1[:, 0] * e2[:, 0] + e1[:, 1] * e2[:, 1]) * inverse_norm
            sin_t = (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) * inverse_norm
        sin = sin_t * self.rest_cos - cos_t * self.rest_sin
        cos = cos_t * self.rest_cos + sin_t * self.rest_sin
        return e1, e2, r1, r2, ok, sin, cos

    def forces(self, x, with_energy=False):
        """Net force on every mass (springs, then hinges: minus the gradient of k(1 - cos φ),
        -k sin φ ∇θ with ∂θ/∂x_a = perp(e₁)/|e₁|², ∂θ/∂x_c = perp(e₂)/|e₂|², ∂θ/∂x_b minus
        their sum), z dropped on a planar model. With with_energy, also the energy."""
        self.evaluations += 1
        out, energy = self.spring_forces(x, with_energy)
        if len(self.kh):
            e1, e2, r1, r2, ok, sin, cos = self.hinge_terms(x)
            t = self.kh * sin
            with np.errstate(invalid="ignore"):
                on_a = np.stack([t * (-e1[:, 1] * r1), t * (e1[:, 0] * r1)], axis=1)
                on_c = np.stack([t * (-e2[:, 1] * r2), t * (e2[:, 0] * r2)], axis=1)
            on_a[~ok] = 0.0
            on_c[~ok] = 0.0
            # The shares on a, b, c: -t ∂θ/∂x_a, -t ∂θ/∂x_b, -t ∂θ/∂x_c.
            shares = (-on_a, on_a + on_c, -on_c)
            if self.knitc_order:
                w = np.concatenate([out[:, :2], np.stack(shares, axis=1).reshape(-1, 2)])
                for c in range(2):
                    out[:, c] = np.bincount(self.hinge_bins, w[:, c], self.n)
            else:
                w = np.concatenate(shares)
                for c in range(2):
                    out[:, c] += np.bincount(self.hinge_bins, w[:, c], self.n)
            if with_energy:
                # 1 - cos φ as sin²φ / (1 + cos φ) where cos φ > 0: a nearly straight hinge's
                # energy keeps its digits, which L-BFGS-B's line search needs near the end.
                with np.errstate(divide="ignore", invalid="ignore"):
                    bent = np.where(cos > 0, sin * sin / (1 + cos), 1 - cos)
                energy += np.sum(np.where(ok, self.kh * bent, 0.0))
        if self.planar:
            out[:, 2] = 0.0
        return out, energy

    def residual(self, forces):
        """rho = max_i |F_i| / (k_y p)."""
        return float(np.max(np.linalg.norm(forces, axis=1), initial=0.0)) / self.unit

    def gershgorin(self, x):
        """λ̄: the largest row of Σ 2k over each mass's springs plus its hinges' bound (the
        module docstring), knitc's bound on the stiffness matrix's largest eigenvalue."""
        if self.knitc_order:
            # Each mass's sum in adjacency order, then the hinges in hinge order, as knitc.
            twice = np.concatenate([2 * self.k, 2 * self.k])[self.order]
            rows = np.bincount(self.lane_bins // LANES, twice, self.n)
        else:
            rows = np.bincount(self.a, 2 * self.k, self.n) + np.bincount(self.b, 2 * self.k, self.n)
        if len(self.kh):
            e1, e2, _, _, ok, _, _ = self.hinge_terms(x)
            with np.errstate(divide="ignore"):
                inverse = 1.0 / np.hypot(e1[:, 0], e1[:, 1]) + 1.0 / np.hypot(e2[:, 0], e2[:, 1])
            bound = np.where(ok, 32.0 * self.kh * inverse * inverse, 0.0)
            if self.knitc_order:
                w = np.concatenate([rows, np.repeat(bound, 3)])
                rows = np.bincount(self.hinge_bins, w, self.n)
            else:
                rows += np.bincount(self.hinge_bins, np.tile(bound, 3), self.n)
        return float(np.max(rows, initial=0.0))


def verlet(params, x0, fabric):
    """The paper's damped position Verlet from rest, stopping when rho < tolerance."""
    m, c, tol = params["mass"], params["damping"], params["tolerance"]
    max_steps = int(params["max_steps"])
    lam = fabric.gershgorin(x0)
    bound = 0.9 * 2.0 * math.sqrt(m / lam) if lam > 0 else 1.0
    dt = params["dt"] if 0 < params["dt"] <= bound else bound  # a larger dt is clamped
    keep = 1.0 - c * dt / m
    push = dt * dt / m
    x, previous = x0.copy(), x0.copy()
    f, _ = fabric.forces(x)
    steps = 0
    while True:
        rho = fabric.residual(f)
        if not math.isfinite(rho) or rho < tol or steps >= max_steps:
            break
        x, previous = x + keep * (x - previous) + push * f, x
        steps += 1
        f, _ = fabric.forces(x)
    return x, steps, rho, {"dt": dt}


def lbfgs(params, x0, fabric):
    """scipy's L-BFGS-B on the energy with the analytic gradient, over x, y only on a planar
    model (z stays at its layer).

    gtol bounds each gradient component; dividing by sqrt(number of free coordinates per mass)
    makes every mass's force norm, and so rho, fall below the tolerance. ftol = 0 leaves gtol
    as the only stopping rule.
    """
    tol = params["tolerance"]
    free = 2 if fabric.planar else 3

    def unpack(flat):
        x = x0.copy()
        x[:, :free] = flat.reshape(-1, free)
        return x

    def energy_and_gradient(flat):
        forces, energy = fabric.forces(unpack(flat), with_energy=True)
        return energy, -forces[:, :free].ravel()

    result = minimize(
        energy_and_gradient,
        x0[:, :free].ravel(),
        jac=True,
        method="L-BFGS-B",
        options={
            "gtol": tol * fabric.unit / math.sqrt(free),
            "ftol": 0.0,
            "maxiter": int(params["max_steps"]),
            "maxfun": 10 * int(params["max_steps"]),
        },
    )
    x = unpack(result.x)
    rho = fabric.residual(fabric.forces(x)[0])
    fabric.evaluations -= 1  # the check above is not part of the solve
    return x, int(result.nit), rho, {"message": str(result.message)}


METHODS = {"verlet": verlet, "lbfgs": lbfgs}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", help="model JSON from `knitc build FILE -o model.json`")
    parser.add_argument(
        "--positions", help="write each method's final positions to PREFIX.METHOD.f64 (raw <f8)"
    )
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
    params, model = load(args.model)
    x0 = model["x"]
    for name in args.methods.split(","):
        seconds = math.inf
        for _ in range(max(args.best_of, 1)):
            fabric = Fabric(params, model, args.knitc_order)
            clock = time.perf_counter()
            x, steps, rho, extra = METHODS[name](params, x0, fabric)
            elapsed = time.perf_counter() - clock
            seconds = min(seconds, elapsed)
            if elapsed > 2.0:
                break
        if args.positions:
            x.astype("<f8").tofile(f"{args.positions}.{name}.f64")
        _, energy = Fabric(params, model).forces(x, with_energy=True)
        line = {
            "method": name,
            "steps": steps,
            "force_evaluations": fabric.evaluations,
            "seconds": seconds,
            "residual": rho,
            "converged": bool(rho < params["tolerance"]),
            "energy": float(energy),
            "masses": len(x0),
            "hinges": len(model["k_hinge"]),
            "numpy": np.__version__,
            "scipy": scipy.__version__,
        }
        line.update(extra)
        print(json.dumps(line), flush=True)


if __name__ == "__main__":
    main()
