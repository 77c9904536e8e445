#!/usr/bin/env python3
"""High-precision reference for the vibromotor model: closed-form modes, mpmath at 40 digits.

What it computes
----------------
The steady (periodic) motion of the paper's model, eqs. (1)-(7), for two coupling models:

* penalty (the paper's):  u1'' + h1 u1' + n1^2 u1 + s*lam*(u1' - u2') = a sin(wt),
                          mu u2'' + h2 u2' - s*lam*(u1' - u2') = f2,  s = 1 iff u1' > u2';
* clutch (lam -> oo): free mode (s = 0) while v1 < v2; when v1 catches up with v2 the masses
  lock and move as one body of mass 1+mu; they stay locked while the contact force on mass 2,
  N = mu v' + h2 v - f2, is >= 0 and separate where it turns negative.  As in the engine
  (crate/src/integrators/clutch.rs) an initial state with v1 > v2 locks at once, conserving
  momentum.

and, over one period T = 2 pi / w of it, mean_v2 = (u2(T) - u2(0))/T, A_n = f2 (u2(T) - u2(0)),
A_v = a * int_T v1 sin(wt) dt, eta = A_n/A_v, and the energy residual
(A_v + A_n - h1 int v1^2 - h2 int v2^2 - lam int s (v1-v2)^2) / (|A_v| + |A_n|).

How it differs from the Rust engine
-----------------------------------
The engine integrates with Newmark's average-acceleration rule, and its exact integrator
(crate/src/integrators/exact*) writes each mode in closed form too, in double precision (an
eigen-decomposition, or divided differences where exponents come close), finds the switches by
sampling with the exact slope, and the orbit by Newton with the exact Jacobian.  This script
shares that idea but none of the code, and differs in precision, in how it finds the switches
(certified isolation, below) and the orbit, and in how it integrates.  Within each mode the equations
are linear with constant coefficients and harmonic forcing, x' = A x + b sin(wt) + c, so each
smooth piece is written IN CLOSED FORM as a finite exponential sum
    x(t0 + tau) = Re sum_m C_m exp(beta_m tau),  beta in {eig(A), +i w, -i w, 0},
i.e. the harmonic particular solution Im(Z e^{iwt}) + R, (iw - A) Z = b, A R = -c, plus the
homogeneous solution from the eigen-decomposition of A (mpmath.eig; distinct eigenvalues are
checked).  Consequences:
  * switching instants are zeros of an exponential sum (w = v1 - v2, or N for the locked
    clutch).  They are isolated rigorously by bisection with Lipschitz certificates built from
    the exact derivatives (|g^(k)| <= sum |C_m| |beta_m|^k e^{Re beta_m tau}): an interval is
    discarded only when the bound proves g keeps its sign there, and a root is accepted only on
    an interval where g' provably keeps its sign (a unique simple root).  Thus a relative
    velocity that leaves zero and returns within a short interval cannot be missed, and a true
    tangency (grazing) is reported instead of being guessed.  The isolated root is found with
    mpmath.findroot (solver 'anderson', a bracketing method) and polished by Newton steps with
    the exact derivative, to ~1e-38;
  * u2, int v1 sin(wt), int v1^2, int v2^2 and int (v1 - v2)^2 are exact integrals of products
    of exponential sums (expm1(s tau)/s); a self-check compares them with mpmath.quad;
  * the periodic orbit is found by Newton shooting (mpmath.findroot, 'mdnewton') on the period
    map at t = 0 mod T in (u1, v1, v2) (or (u1, v) if the clutch is locked at t = 0), started
    from the state reached by plain periods from the paper's initial conditions (14).  The
    plain periods are run with the same closed form in double precision (complex floats) for
    speed; everything reported is recomputed at mp.dps digits.  The orbit is confirmed by one
    more plain period (relative change < 1e-25) with the same mode sequence, and the energy
    residual is asserted below 1e-24.  A case whose plain periods settle on a subharmonic (or
    do not settle) is recorded with the reason instead of numbers.

Usage
-----
    python3 crate/tests/reference/exact_mpmath.py > crate/tests/reference/exact_mpmath.json
    python3 crate/tests/reference/exact_mpmath.py --out FILE [--jobs 2] [--dps 40]
    python3 crate/tests/reference/exact_mpmath.py --one penalty 1.0 '{"mu": 2}'   # one case
Needs only mpmath (tested with 1.3.0).  compare_exact.py, next to this file, compares the
output with the Newmark engine's CLI and with scipy.json.
"""

import argparse
import cmath
import json
import math
import sys
import time
from multiprocessing import Pool

import mpmath
from mpmath import mp, fp

DPS = 40

PAPER = dict(mu=2.0, h1=0.1, h2=0.1, n1=1.0, a=0.5, f2=0.001, lam=100.0)
INITIAL = (0.0, 0.0, 0.05, 0.15)  # u1, u2, v1, v2 (eq. 14)

SETS = [
    ("paper", {}),
    ("light mass 2", dict(mu=0.5)),
    ("heavy mass 2, stiff spring", dict(mu=5.0, n1=2.0)),
    ("light damping", dict(h1=0.03, h2=0.05)),
    ("very light damping", dict(h1=0.01, h2=0.02)),
    ("stiff coupling", dict(lam=1000.0)),
    ("resisting load", dict(f2=-0.002)),
]


def omegas():
    grid = [0.05 * 100 ** (i / 12) for i in range(13)]
    out = list(grid)
    for extra in (0.1, 0.5, 1.0, 3.0):
        if all(abs(extra - g) > 1e-12 * extra for g in grid):
            out.append(extra)
    return sorted(out)


class Grazing(Exception):
    """A switching function touches zero without a certified crossing, or chatters."""


# --------------------------------------------------------------------------------------------
# Number backends: the closed form is written once, evaluated with mpmath (mp) for the
# reported results and with Python complex floats for the plain warm-up periods.
# --------------------------------------------------------------------------------------------

class MPBackend:
    name = "mp"

    def __init__(self):
        self.zero = mp.mpf(0)
        self.one = mp.mpf(1)

    def cnum(self, z):
        return mp.mpc(z)

    def rnum(self, x):
        return mp.mpf(x)

    exp = staticmethod(mp.exp)
    re = staticmethod(mp.re)

    @staticmethod
    def absval(z):
        return abs(z)

    @staticmethod
    def expm1_over(s, tau):
        # (e^{s tau} - 1)/s, = tau at s = 0
        if s == 0:
            return tau
        return mp.expm1(s * tau) / s

    def root(self, f, a, b):
        return mp.findroot(f, (a, b), solver="anderson", verify=False)

    @property
    def rel(self):
        return mp.mpf(10) ** (-(mp.dps - 10))

    @property
    def min_width_factor(self):
        return mp.mpf(2) ** (-int(mp.prec * 0.7))

    polish_steps = 3
    strict = True


class FloatBackend:
    name = "float"
    zero = 0.0
    one = 1.0

    @staticmethod
    def cnum(z):
        return complex(z)

    @staticmethod
    def rnum(x):
        return float(x)

    exp = staticmethod(cmath.exp)

    @staticmethod
    def re(z):
        return z.real

    @staticmethod
    def absval(z):
        return abs(z)

    @staticmethod
    def expm1_over(s, tau):
        if s == 0:
            return tau
        z = s * tau
        if abs(z) < 1e-5:
            return tau * (1 + z / 2 + z * z / 6)
        return (cmath.exp(z) - 1) / s

    @staticmethod
    def root(f, a, b):
        return fp.findroot(f, (a, b), solver="anderson", verify=False)

    rel = 1e-10
    min_width_factor = 2.0 ** -40
    polish_steps = 1
    strict = False


MPB = MPBackend()
FLB = FloatBackend()


# --------------------------------------------------------------------------------------------
# One mode: x' = A x + b sin(wt) + c in closed form.
# --------------------------------------------------------------------------------------------

class Mode:
    def __init__(self, name, A, b, c, omega):
        self.name = name
        n = len(A)
        self.n = n
        Am = mp.matrix(A)
        E, V = mp.eig(Am)
        # checks: residual of the eigen-decomposition and distinct eigenvalues
        scale = max(abs(e) for e in E)
        for k in range(n):
            r = Am * V[:, k] - E[k] * V[:, k]
            assert mp.norm(r) <= mp.mpf(10) ** (-(mp.dps - 8)) * scale * mp.norm(V[:, k]), name
        sep = min(abs(E[i] - E[j]) for i in range(n) for j in range(i + 1, n))
        assert sep > mp.mpf(10) ** -8 * scale, "near-repeated eigenvalues in mode %s" % name
        Vinv = mp.inverse(V)
        iw = mp.mpc(0, omega)
        Z = mp.lu_solve(iw * mp.eye(n) - Am, mp.matrix(b))
        R = -mp.lu_solve(Am, mp.matrix(c))
        self.omega = mp.mpf(omega)
        self.eigs = [mp.mpc(e) for e in E]
        self.V = [[mp.mpc(V[i, j]) for j in range(n)] for i in range(n)]
        self.Vinv = [[mp.mpc(Vinv[i, j]) for j in range(n)] for i in range(n)]
        self.Z = [mp.mpc(Z[i]) for i in range(n)]
        self.R = [mp.mpf(R[i]) for i in range(n)]
        self.betas = self.eigs + [iw, -iw, mp.mpc(0)]
        self._float = None

    def data(self, B):
        """(omega, betas, V, Vinv, Z, R) in backend B's numbers."""
        if B is MPB:
            return (self.omega, self.betas, self.V, self.Vinv, self.Z, self.R)
        if self._float is None:
            c = complex
            self._float = (float(self.omega), [c(x) for x in self.betas],
                           [[c(x) for x in row] for row in self.V],
                           [[c(x) for x in row] for row in self.Vinv],
                           [c(x) for x in self.Z], [float(x) for x in self.R])
        return self._float


class Piece:
    """The closed-form solution of one mode from (t0, x0): x_j(t0+tau) = Re sum C[j][m] e^{beta_m tau}."""

    def __init__(self, B, mode, t0, x0):
        omega, betas, V, Vinv, Z, R = mode.data(B)
        n = mode.n
        self.B, self.mode, self.t0, self.n = B, mode, t0, n
        self.betas = betas
        e = B.exp(B.cnum(1j) * omega * t0) if B is FLB else mp.expj(omega * t0)
        hz = [Z[j] * e / (2j if B is FLB else mp.mpc(0, 2)) for j in range(n)]
        xp0 = [2 * B.re(hz[j]) + R[j] for j in range(n)]  # Im(Z e) = 2 Re(Z e/(2i))
        d = [x0[j] - xp0[j] for j in range(n)]
        y = [sum(Vinv[k][j] * d[j] for j in range(n)) for k in range(n)]
        self.C = [[V[j][k] * y[k] for k in range(n)] + [hz[j], hz[j].conjugate(), R[j]]
                  for j in range(n)]

    def expv(self, tau):
        B = self.B
        return [B.exp(b * tau) for b in self.betas]

    @staticmethod
    def dot(row, ev):
        s = 0
        for r, e in zip(row, ev):
            s += r * e
        return s

    def state(self, tau):
        ev = self.expv(tau)
        return [self.B.re(self.dot(self.C[j], ev)) for j in range(self.n)]

    def integral(self, row, tau):
        """int_0^tau Re(sum row_m e^{beta_m s}) ds."""
        B = self.B
        return B.re(sum(r * B.expm1_over(b, tau) for r, b in zip(row, self.betas)))

    def integral_product(self, r1, b1, r2, b2, tau):
        """int_0^tau f g for two real exponential sums f = sum r1 e^{b1 s}, g = sum r2 e^{b2 s}."""
        B = self.B
        s = 0
        for x, bx in zip(r1, b1):
            if x == 0:
                continue
            for y, by in zip(r2, b2):
                if y == 0:
                    continue
                s += x * y * B.expm1_over(bx + by, tau)
        return B.re(s)


class SwitchFn:
    """A switching function g(tau) = Re sum row_m e^{beta_m tau} with exact derivatives,
    and the first zero after 0 where it leaves sign sigma, isolated with certificates."""

    def __init__(self, piece, row, sigma):
        self.p = piece
        self.B = piece.B
        self.betas = piece.betas
        self.sigma = sigma
        self.rows = [row]
        self.abs_rows = []
        self._cache = {}

    def drow(self, k):
        while len(self.rows) <= k:
            last = self.rows[-1]
            self.rows.append([r * b for r, b in zip(last, self.betas)])
        return self.rows[k]

    def absrow(self, k):
        while len(self.abs_rows) <= k:
            j = len(self.abs_rows)
            self.abs_rows.append([self.B.absval(r) for r in self.drow(j)])
        return self.abs_rows[k]

    def ev(self, tau):
        v = self._cache.get(tau)
        if v is None:
            v = self.p.expv(tau)
            self._cache[tau] = v
        return v

    def g(self, k, tau, ev=None):
        if ev is None:
            ev = self.ev(tau)
        return self.B.re(Piece.dot(self.drow(k), ev))

    def bound(self, k, a, ev_a):
        """Upper bound of |g^(k)| on [a, b] for any b > a (all Re beta <= 0: max at a)."""
        s = 0
        for r, e in zip(self.absrow(k), ev_a):
            s += r * abs(e)
        return s * 1.001 + 0  # small safety margin against rounding

    def order_at_zero(self, start):
        """Smallest m >= start with g^(m)(0) clearly nonzero (g starts at a switch; g^(m) for
        m < start vanishes there by construction)."""
        ev0 = self.ev(self.B.zero)
        for m in range(start, 4):
            scale = sum(self.absrow(m))
            val = self.g(m, self.B.zero, ev0)
            if abs(val) > self.B.rel * scale:
                if self.sigma * val > 0:
                    return m
                if self.B.strict:
                    raise Grazing("switching function starts with the wrong sign (order %d)" % m)
        if self.B.strict:
            raise Grazing("switching function vanishes to 4th order at a switch")
        return max(start, 1)

    def first_zero(self, tau_end, order):
        B = self.B
        sig = self.sigma
        zero = B.zero
        tau_end = B.rnum(tau_end)
        min_w = tau_end * B.min_width_factor
        stack = [(zero, tau_end)]
        while stack:
            a, b = stack.pop()
            eva, evb = self.ev(a), self.ev(b)
            w = b - a
            if a == 0 and order > 0:
                m = order
                da = sig * self.g(m, a, eva)
                db = sig * self.g(m, b, evb)
                if da > 0 and db > 0 and da + db > self.bound(m + 1, a, eva) * w:
                    continue  # g^(m) keeps sign sigma: g has no zero in (0, b]
            else:
                ga = sig * self.g(0, a, eva)
                gb = sig * self.g(0, b, evb)
                if ga <= 0:
                    if a == 0:
                        return zero  # already past the mode's limit: switch at once
                    raise AssertionError("lost track of the sign")
                d1a = self.g(1, a, eva)
                d1b = self.g(1, b, evb)
                monotone = (d1a * d1b > 0 and abs(d1a) + abs(d1b) > self.bound(2, a, eva) * w)
                if gb > 0:
                    if ga + gb > self.bound(1, a, eva) * w or monotone:
                        continue  # certified: no zero in [a, b]
                else:
                    if gb == 0:
                        return b
                    if monotone:
                        return self.solve(a, b)
            if w < min_w:
                if B.strict:
                    raise Grazing("cannot certify the switching function near t = %s"
                                  % mp.nstr(self.p.t0 + a, 15))
                # float warm-up: accept the best guess
                if a != 0 or order == 0:
                    gb = sig * self.g(0, b, evb)
                    if gb <= 0:
                        return self.solve(a, b)
                continue
            mid = (a + b) / 2
            stack.append((mid, b))
            stack.append((a, mid))
        return None

    def solve(self, a, b):
        B = self.B
        f = lambda tau: self.g(0, tau, self.p.expv(tau))
        x = B.root(f, a, b)
        x = B.re(x) if not isinstance(x, float) else x
        for _ in range(B.polish_steps):
            ev = self.p.expv(x)
            d = self.g(1, x, ev)
            if d == 0:
                break
            xn = x - self.g(0, x, ev) / d
            if not (a <= xn <= b):
                break
            x = xn
        return x


# --------------------------------------------------------------------------------------------
# The two models.
# --------------------------------------------------------------------------------------------

class System:
    def __init__(self, model, params, omega):
        self.model = model
        self.p = {k: mp.mpf(v) for k, v in params.items()}
        self.omega = mp.mpf(omega)
        self.T = 2 * mp.pi / self.omega
        self.Tf = float(self.T)
        mu, h1, h2, n1, a, f2, lam = (self.p[k] for k in ("mu", "h1", "h2", "n1", "a", "f2", "lam"))
        k = n1 * n1
        free = Mode("free", [[0, 1, 0], [-k, -h1, 0], [0, 0, -h2 / mu]], [0, a, 0], [0, 0, f2 / mu],
                    self.omega)
        self.modes = {"free": free}
        if model == "penalty":
            self.modes["engaged"] = Mode(
                "engaged", [[0, 1, 0], [-k, -h1 - lam, lam], [0, lam / mu, -(h2 + lam) / mu]],
                [0, a, 0], [0, 0, f2 / mu], self.omega)
        else:
            M = 1 + mu
            self.modes["locked"] = Mode(
                "locked", [[0, 1], [-k / M, -(h1 + h2) / M]], [0, a / M], [0, f2 / M], self.omega)

    # rows of v1, v2 in a piece of mode `name`
    @staticmethod
    def vrows(name, piece):
        if name == "locked":
            return piece.C[1], piece.C[1]
        return piece.C[1], piece.C[2]

    def switch_fn(self, name, piece, B):
        if name == "locked":
            mu, h2, f2 = (B.rnum(self.p[k]) for k in ("mu", "h2", "f2"))
            row = [(mu * b + h2) * r for r, b in zip(piece.C[1], piece.betas)]
            row[-1] = row[-1] - f2  # the beta = 0 term
            return SwitchFn(piece, row, +1)
        w = [x - y for x, y in zip(piece.C[1], piece.C[2])]
        return SwitchFn(piece, w, +1 if name == "engaged" else -1)

    def initial(self, B):
        """The engine's start state from eq. (14): mode and coordinates."""
        u1, u2, v1, v2 = (B.rnum(x) for x in INITIAL)
        if self.model == "penalty":
            return ("engaged" if v1 > v2 else "free"), [u1, v1, v2]
        if v1 > v2:
            mu = B.rnum(self.p["mu"])
            v = (v1 + mu * v2) / (1 + mu)
            name, x = "locked", [u1, v]
            if self.contact_force(B, 0, x) < 0:
                name, x = "free", [u1, v, v]
            return name, x
        return "free", [u1, v1, v2]

    def contact_force(self, B, t, x):
        mu, h1, h2, n1, a, f2 = (B.rnum(self.p[k]) for k in ("mu", "h1", "h2", "n1", "a", "f2"))
        s = (mp.sin if B is MPB else math.sin)(B.rnum(self.omega) * t)
        acc = (a * s - (h1 + h2) * x[1] - n1 * n1 * x[0] + f2) / (1 + mu)
        return mu * acc + h2 * x[1] - f2

    def switch(self, name, x, B):
        if self.model == "penalty":
            return ("free" if name == "engaged" else "engaged"), x
        if name == "locked":
            return "free", [x[0], x[1], x[1]]
        mu = B.rnum(self.p["mu"])
        return "locked", [x[0], (x[1] + mu * x[2]) / (1 + mu)]

    def period(self, B, name, x, integrals=False, max_switches=200):
        """One period t in [0, T] from mode `name`, coordinates x at t = 0.
        Returns dict(name, x, du2, seq, switches, integrals)."""
        T = B.rnum(self.T)
        t = B.zero
        du2 = B.zero
        seq = [name]
        switches = 0
        at_switch = False
        sums = [B.zero] * 4  # int v1 sin, int v1^2, int v2^2, int s w^2
        while True:
            piece = Piece(B, self.modes[name], t, x)
            g = self.switch_fn(name, piece, B)
            order = g.order_at_zero(0 if name == "locked" else 1) if at_switch else 0
            tau = g.first_zero(T - t, order)
            tend = T - t if tau is None else tau
            x_end = piece.state(tend)
            r1, r2 = self.vrows(name, piece)
            du2 += piece.integral(r2, tend)
            if integrals:
                sums = self._integrals(B, piece, name, tend, sums)
            if tau is None:
                return dict(name=name, x=x_end, du2=du2, seq=seq, switches=switches, sums=sums)
            switches += 1
            if switches > max_switches:
                raise Grazing("more than %d switches in one period (chatter)" % max_switches)
            name, x = self.switch(name, x_end, B)
            t = t + tau
            seq.append(name)
            at_switch = True

    def _integrals(self, B, piece, name, tend, sums):
        r1, r2 = self.vrows(name, piece)
        om = B.rnum(self.omega)
        if B is MPB:
            e = mp.expj(om * piece.t0)
            half = mp.mpc(0, 2)
        else:
            e = cmath.exp(1j * om * piece.t0)
            half = 2j
        srow = [e / half, (e / half).conjugate()]
        sbet = [piece.betas[-3], piece.betas[-2]]
        bet = piece.betas
        vs = piece.integral_product(r1, bet, srow, sbet, tend)
        i11 = piece.integral_product(r1, bet, r1, bet, tend)
        i22 = piece.integral_product(r2, bet, r2, bet, tend)
        iww = B.zero
        if name == "engaged":
            w = [x - y for x, y in zip(r1, r2)]
            iww = piece.integral_product(w, bet, w, bet, tend)
        return [sums[0] + vs, sums[1] + i11, sums[2] + i22, sums[3] + iww]


# --------------------------------------------------------------------------------------------
# Steady state: plain periods (float), Newton shooting (float, then mp), confirmation.
# --------------------------------------------------------------------------------------------

def rel_change(x, y):
    scale = max(abs(v) for v in x)
    return max(abs(a - b) for a, b in zip(x, y)) / scale


def float_newton(sysm, name, x0, maxit=30):
    """Newton on P(x) - x in double precision with forward-difference Jacobian; returns x or None."""
    x = list(x0)
    n = len(x)
    for _ in range(maxit):
        r = sysm.period(FLB, name, x)
        if r["name"] != name:
            return None
        F = [a - b for a, b in zip(r["x"], x)]
        if max(abs(v) for v in F) <= 1e-13 * max(abs(v) for v in x):
            return x
        J = [[0.0] * n for _ in range(n)]
        for j in range(n):
            h = 1e-7 * max(abs(x[j]), max(abs(v) for v in x), 1e-12)
            xj = list(x)
            xj[j] += h
            rj = sysm.period(FLB, name, xj)
            if rj["name"] != name:
                return None
            for i in range(n):
                J[i][j] = (rj["x"][i] - xj[i] - F[i]) / h
        try:
            s = fp.lu_solve(fp.matrix(J), fp.matrix([-v for v in F]))
        except ZeroDivisionError:
            return None
        x = [x[i] + s[i] for i in range(n)]
        if not all(math.isfinite(v) for v in x):
            return None
    return None


def warmup(sysm, budget_s=240.0, tol=1e-9, max_periods=200000):
    """Plain periods from eq. (14) in double precision until the change per period is below tol.
    Every so often a float Newton shot is tried; it is accepted only if the plain iterates are
    visibly approaching it and the plain periods then come within 1e-8 of it.  Returns dict
    with name, x, periods, history, status and the mode sequence of the last period."""
    name, x = sysm.initial(FLB)
    hist = []
    t_start = time.time()
    k = 0
    next_try = 10
    while True:
        r = sysm.period(FLB, name, x)
        k += 1
        ch = rel_change(r["x"], x) if r["name"] == name else float("inf")
        name, x = r["name"], r["x"]
        hist.append((name, list(x), ch, r["seq"]))
        if len(hist) > 64:
            hist.pop(0)
        if ch < tol:
            return dict(name=name, x=x, periods=k, status="converged", hist=hist, seq=r["seq"])
        if k >= next_try and ch < 1e-2:
            next_try = int(k * 1.5) + 5
            xs = float_newton(sysm, name, x)
            if xs is not None:
                # the plain iterates must approach x*: distances over the last 8 periods decrease
                ds = [rel_change(xs, h[1]) if h[0] == name else float("inf") for h in hist[-8:]]
                if len(ds) >= 4 and all(ds[i + 1] < ds[i] for i in range(len(ds) - 1)) \
                        and ds[-1] < 1e-2:
                    # ... and must actually reach it: continue the plain periods to 1e-8
                    n2, x2, k2 = name, list(x), k
                    while k2 < 20 * k + 2000:
                        r2 = sysm.period(FLB, n2, x2)
                        n2, x2, k2 = r2["name"], r2["x"], k2 + 1
                        if n2 == name and rel_change(xs, x2) < 1e-8:
                            return dict(name=name, x=xs, periods=k2, status="newton", hist=hist,
                                        newton_at=k, seq=r2["seq"])
        if k >= max_periods or time.time() - t_start > budget_s:
            return dict(name=name, x=x, periods=k, status="not settled", hist=hist)


def subharmonic(hist, tol=1e-7):
    """The smallest p in 2..16 with x_k == x_{k-p} over the last periods, else None."""
    xs = [(h[0], h[1]) for h in hist]
    for p in range(2, 17):
        if len(xs) < 2 * p + 1:
            break
        ok = all(xs[-1 - i][0] == xs[-1 - i - p][0] and
                 rel_change(xs[-1 - i][1], xs[-1 - i - p][1]) < tol for i in range(p))
        if ok:
            return p
    return None


def solve_case(model, params, omega, dps=DPS, quad_check=False):
    mp.dps = dps
    t0 = time.time()
    sysm = System(model, params, omega)
    out = dict(model=model, omega=omega)
    wu = warmup(sysm)
    out["warmup_periods"] = wu["periods"]
    if wu["status"] == "not settled":
        p = subharmonic(wu["hist"])
        reason = ("plain periods settle on a period-%d subharmonic" % p) if p else \
            ("plain periods did not settle within %d periods (last change %.2e)"
             % (wu["periods"], wu["hist"][-1][2]))
        out["no_periodic_orbit"] = reason
        out["seconds"] = time.time() - t0
        return out
    name = wu["name"]
    seq_float = wu["seq"]

    def Pmap(*xs):
        r = sysm.period(MPB, name, list(xs))
        if r["name"] != name:
            raise Grazing("the mode at t = 0 changes under Newton perturbation")
        return [a - b for a, b in zip(r["x"], xs)]

    x0 = [mp.mpf(v) for v in wu["x"]]
    tol = mp.mpf(10) ** (-(dps - 8))
    xs = mp.findroot(Pmap, x0, solver="mdnewton", tol=tol, verify=False, maxsteps=12)
    xs = [xs[i] for i in range(len(x0))]
    # confirm by one more plain period, with integrals
    r = sysm.period(MPB, name, xs, integrals=True)
    change = rel_change(xs, r["x"])
    if not change < mp.mpf(10) ** -25:
        raise AssertionError("periodic orbit not confirmed: change %s" % mp.nstr(change, 5))
    if r["name"] != name:
        raise AssertionError("mode at t = T differs")
    if r["seq"] != seq_float:
        raise AssertionError("mode sequence differs from the warm-up: %s vs %s" % (r["seq"], seq_float))
    p = sysm.p
    ivs, i11, i22, iww = r["sums"]
    T = sysm.T
    du2 = r["du2"]
    a_n = p["f2"] * du2
    a_v = p["a"] * ivs
    lam_term = p["lam"] * iww if model == "penalty" else 0
    resid = (a_v + a_n - p["h1"] * i11 - p["h2"] * i22 - lam_term) / (abs(a_v) + abs(a_n))
    assert abs(resid) < mp.mpf(10) ** -24, "energy residual %s" % mp.nstr(resid, 5)
    # Floquet multipliers (stability of the orbit reached from eq. 14)
    J = mp.jacobian(lambda *v: [a + b for a, b in zip(Pmap(*v), v)], xs)
    mults = mp.eig(J, left=False, right=False)
    if name == "locked":
        orbit = dict(u1=xs[0], v1=xs[1], v2=xs[1])
    else:
        orbit = dict(u1=xs[0], v1=xs[1], v2=xs[2])
    vals = dict(mean_v2=du2 / T, a_n=a_n, a_v=a_v, eta=a_n / a_v, energy_residual=resid,
                dissipated_h1=p["h1"] * i11, dissipated_h2=p["h2"] * i22,
                dissipated_coupling=lam_term)
    out.update({k: float(v) for k, v in vals.items()})
    out["digits"] = {k: mp.nstr(v, 25) for k, v in vals.items() if k != "energy_residual"}
    out["switches_per_period"] = r["switches"]
    out["mode_sequence"] = r["seq"]
    out["mode_at_t0"] = name
    out["orbit"] = {k: float(v) for k, v in orbit.items()}
    out["orbit_digits"] = {k: mp.nstr(v, 25) for k, v in orbit.items()}
    out["orbit_change"] = float(change)
    out["max_floquet_multiplier"] = float(max(abs(m) for m in mults))
    out["warmup"] = wu["status"]
    ca = closest_approach(sysm, name, xs)
    if ca is not None:
        out["closest_approach"] = dict(ratio=float(ca[0]), t=float(ca[1]), mode=ca[2])
    if quad_check:
        out["quad_check"] = float(quad_check_case(sysm, name, xs, r))
    out["seconds"] = round(time.time() - t0, 2)
    return out


def walk_pieces(sysm, name, xs):
    """Yield (mode name, piece, switching function, piece length) over one period from xs."""
    B = MPB
    T = sysm.T
    t = mp.mpf(0)
    x = list(xs)
    at_switch = False
    while True:
        piece = Piece(B, sysm.modes[name], t, x)
        g = sysm.switch_fn(name, piece, B)
        order = g.order_at_zero(0 if name == "locked" else 1) if at_switch else 0
        tau = g.first_zero(T - t, order)
        tend = T - t if tau is None else tau
        yield name, piece, g, tend
        if tau is None:
            return
        name, x = sysm.switch(name, piece.state(tend), B)
        t = t + tau
        at_switch = True


def closest_approach(sysm, name, xs, n=600):
    """The closest approach to zero of the switching function at an interior local extremum of
    a piece (where it turns back toward zero without crossing), relative to the largest |g| on
    that piece: a small value flags near-grazing.  Returns (ratio, t, mode) or None."""
    best = None
    for mode, piece, g, tend in walk_pieces(sysm, name, xs):
        sig = g.sigma
        taus = sorted(set([tend * mp.mpf(i) / n for i in range(n + 1)] +
                          [tend * mp.mpf(10) ** (-k / mp.mpf(8)) for k in range(8, 120)]))
        vals = [sig * g.g(0, tt) for tt in taus]
        big = max(abs(v) for v in vals)
        noise = big * mp.mpf(10) ** (-(mp.dps - 15))
        for i in range(1, len(taus) - 1):
            if vals[i] < vals[i - 1] and vals[i] < vals[i + 1] and vals[i - 1] > noise:
                a, b = taus[i - 1], taus[i + 1]
                da, db = sig * g.g(1, a), sig * g.g(1, b)
                te = taus[i]
                if da < 0 < db:
                    tr = mp.findroot(lambda tt: g.g(1, tt), (a, b), solver="anderson",
                                     verify=False)
                    if a <= tr <= b:
                        te = tr
                r = sig * g.g(0, te) / big
                if best is None or r < best[0]:
                    best = (r, piece.t0 + te, mode)
    return best


def quad_check_case(sysm, name, xs, r):
    """Largest relative difference between the closed-form integrals and mpmath.quad on each
    smooth piece (pieces found by re-running the period), plus an ODE residual check."""
    sums = [mp.mpf(0)] * 4
    om = sysm.omega
    worst_ode = mp.mpf(0)
    p = sysm.p
    for name, piece, g, tend in walk_pieces(sysm, name, xs):
        r1, r2 = sysm.vrows(name, piece)
        t0 = piece.t0

        def v(row, s):
            return mp.re(Piece.dot(row, piece.expv(s)))
        f_vs = lambda s: v(r1, s) * mp.sin(om * (t0 + s))
        sums[0] += mp.quad(f_vs, [0, tend / 2, tend])
        sums[1] += mp.quad(lambda s: v(r1, s) ** 2, [0, tend / 2, tend])
        sums[2] += mp.quad(lambda s: v(r2, s) ** 2, [0, tend / 2, tend])
        if name == "engaged":
            sums[3] += mp.quad(lambda s: (v(r1, s) - v(r2, s)) ** 2, [0, tend / 2, tend])
        # ODE residual inside the piece: x' from the closed form vs the right-hand side
        s = tend / 3
        ev = piece.expv(s)
        xv = [mp.re(Piece.dot(piece.C[j], ev)) for j in range(piece.n)]
        dx = [mp.re(Piece.dot([c * b for c, b in zip(piece.C[j], piece.betas)], ev))
              for j in range(piece.n)]
        sn = mp.sin(om * (t0 + s))
        mu, h1, h2, n1, a, f2, lam = (p[k] for k in ("mu", "h1", "h2", "n1", "a", "f2", "lam"))
        if name == "locked":
            rhs = [xv[1], (a * sn - (h1 + h2) * xv[1] - n1 ** 2 * xv[0] + f2) / (1 + mu)]
        else:
            c = lam * (xv[1] - xv[2]) if name == "engaged" else 0
            rhs = [xv[1], a * sn - h1 * xv[1] - n1 ** 2 * xv[0] - c, (f2 - h2 * xv[2] + c) / mu]
        worst_ode = max(worst_ode, max(abs(d - q) for d, q in zip(dx, rhs)) /
                        max(abs(q) for q in rhs))
    rel = max(abs(a - b) / max(abs(b), mp.mpf(10) ** -30) for a, b in zip(sums, r["sums"])
              if b != 0 or a != 0)
    assert worst_ode < mp.mpf(10) ** -30, "ODE residual %s" % mp.nstr(worst_ode, 5)
    return max(rel, worst_ode)


# --------------------------------------------------------------------------------------------
# Driver.
# --------------------------------------------------------------------------------------------

def all_cases():
    cases = []
    oms = omegas()
    for model in ("penalty", "clutch"):
        for set_name, over in SETS:
            params = dict(PAPER)
            params.update(over)
            for om in oms:
                cases.append((set_name, model, params, om))
    for lam in (1e3, 1e4, 1e5, 1e6):
        params = dict(PAPER)
        params["lam"] = lam
        for om in (0.5, 1.0, 3.0):
            cases.append(("paper, lambda=%g" % lam, "penalty", params, om))
    return cases


def run_one(args):
    set_name, model, params, om, dps, quad = args
    try:
        res = solve_case(model, params, om, dps=dps, quad_check=quad)
    except Exception as e:  # recorded, never silently dropped
        res = dict(model=model, omega=om, error="%s: %s" % (type(e).__name__, e))
    res = dict(set=set_name, model=model,
               params=dict(mu=params["mu"], h1=params["h1"], h2=params["h2"], n1=params["n1"],
                           a=params["a"], f2=params["f2"], **{"lambda": params["lam"]}),
               omega=om, **{k: v for k, v in res.items() if k not in ("model", "omega")})
    print("%-28s %-7s omega=%-20r %s  %.1fs" % (set_name, model, om,
          res.get("error") or res.get("no_periodic_orbit") or
          "eta=%.12g sw=%d" % (res["eta"], res["switches_per_period"]),
          res.get("seconds", 0)), file=sys.stderr, flush=True)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", help="write JSON here instead of stdout")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--dps", type=int, default=DPS)
    ap.add_argument("--one", nargs="+", metavar=("MODEL", "OMEGA"),
                    help="run one case: MODEL OMEGA ['{json params}'] and print it")
    ap.add_argument("--no-quad-check", action="store_true",
                    help="skip the mpmath.quad cross-check of the integrals on the paper set")
    args = ap.parse_args()
    if args.one:
        params = dict(PAPER)
        if len(args.one) > 2:
            over = json.loads(args.one[2])
            if "lambda" in over:
                over["lam"] = over.pop("lambda")
            params.update(over)
        print(json.dumps(run_one(("custom", args.one[0], params, float(args.one[1]), args.dps,
                                  True)), indent=1))
        return
    t0 = time.time()
    work = []
    for (s, m, p, om) in all_cases():
        quad = (not args.no_quad_check) and s == "paper" and om in (0.1, 1.0, 3.0)
        work.append((s, m, p, om, args.dps, quad))
    # longest first for load balance: high omega / light damping need more warm-up periods
    order = sorted(range(len(work)), key=lambda i: -work[i][3])
    with Pool(args.jobs) as pool:
        done = pool.map(run_one, [work[i] for i in order], chunksize=1)
    results = [None] * len(work)
    for i, r in zip(order, done):
        results[i] = r
    elapsed = time.time() - t0
    doc = {
        "about": ("Exact (closed-form per mode) steady-period characteristics of the vibromotor "
                  "model, penalty and ideal clutch, by crate/tests/reference/exact_mpmath.py "
                  "(mpmath %s, mp.dps = %d; see its docstring).  Command line: python3 "
                  "crate/tests/reference/exact_mpmath.py %s.  Each piece between switches is "
                  "solved in closed form (harmonic particular solution + eigen-decomposition); "
                  "switches are certified zeros of the exponential sums located with "
                  "mpmath.findroot to ~1e-38; the orbit is found by Newton shooting on the "
                  "period map at t = 0 mod T, started after plain periods from eq. (14), and "
                  "confirmed by one more period (orbit_change); integrals are exact.  Numbers "
                  "are floats (repr of the double nearest the mpmath value), 'digits' holds 25 "
                  "significant digits.  Omega values are the doubles 0.05*100**(i/12), i=0..12, "
                  "plus 0.1, 1, 3 (0.5 is on the grid).  For the clutch 'lambda' is not used.  "
                  "quad_check (paper set, omega 0.1, 1, 3) is the largest relative difference "
                  "between the closed-form integrals and mpmath.quad on each piece (with an "
                  "ODE-residual check of the closed form).  closest_approach: the interior local "
                  "extremum of the switching function (v1-v2, or N while locked) nearest zero, "
                  "relative to its largest |value| on that piece (small = near-grazing).  "
                  "max_floquet_multiplier: largest |eigenvalue| of the period map's Jacobian at "
                  "the orbit.  warmup: 'converged' (plain double-precision periods to 1e-9) or "
                  "'newton' (a double-precision Newton shot, accepted once the plain periods "
                  "came within 1e-8 of it); warmup_periods counts those plain periods.  Total "
                  "runtime %.0f s on %d processes."
                  % (mpmath.__version__, args.dps, " ".join(sys.argv[1:]) or "(no arguments)",
                     elapsed, args.jobs)),
        "cases": results,
    }
    text = json.dumps(doc, indent=1)
    if args.out:
        with open(args.out, "w") as fh:
            fh.write(text + "\n")
    else:
        sys.stdout.write(text + "\n")


if __name__ == "__main__":
    main()
