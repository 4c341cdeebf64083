#!/usr/bin/env python3
"""Error bounds for the GLSL prelude's sin, cos, exp and log polynomials
(compiler/backend/glsl/prelude/ia_transcendental.glsl; docs/glsl-backend.md).

Model (GLSL 4.50 section 4.7.1): + - * are correctly rounded in an unknown
direction, so each result is the exact result of its computed operands times
(1 + d), |d| <= u = 2^-23; / has 2.5 ulp, so |d| <= 2.5u. Each evaluation
below is a straight-line program on an exact float input. Over small
subintervals of the input it bounds, with mpmath interval arithmetic, the
range of every exact intermediate and the distance of the computed one from
it (errors propagate; each operation adds u times its computed magnitude).
The coefficients are the float constants in the shader; their distance from
the exact Taylor coefficients counts as input error. The truncation of the
series is bounded by its next term (Lagrange). Prints, per polynomial, the
largest relative error against the function, and the constants derived from
it that the shader uses. Run: python3 scripts/transcendental_bounds.py
"""
import math
import struct

from mpmath import iv, mp, mpf

mp.prec = 120
iv.prec = 120
U = mpf(2) ** -23


def f32(x):
    """The float nearest x (a Python float/int/str/mpf), as an exact mpf."""
    return mpf(struct.unpack("<f", struct.pack("<f", float(mpf(x))))[0])


def mag(v):
    return max(abs(mpf(v.a)), abs(mpf(v.b)))


class Val:
    """An exact intermediate's range (interval) and a bound on the distance of its computed value."""

    def __init__(self, v, e):
        self.v, self.e = v, mpf(e)

    def __add__(self, o):
        v = self.v + o.v
        e = self.e + o.e
        return Val(v, e + U * (mag(v) + e))

    def __sub__(self, o):
        return self + Val(-o.v, o.e)

    def __mul__(self, o):
        v = self.v * o.v
        e = mag(self.v) * o.e + mag(o.v) * self.e + self.e * o.e
        return Val(v, e + U * (mag(v) + e))

    def __truediv__(self, o):
        v = self.v / o.v
        lo = min(abs(mpf(o.v.a)), abs(mpf(o.v.b))) - o.e
        assert lo > 0
        e = (self.e + mag(v) * o.e) / lo
        return Val(v, e + 2.5 * U * (mag(v) + e))


def coef(exact):
    """A shader constant: the float nearest `exact` stands for `exact`."""
    c = f32(exact)
    return Val(iv.mpf(exact), abs(c - exact)), c


def exact_input(a, b):
    return Val(iv.mpf([a, b]), 0)


def horner(z, coefs):
    """coefs highest first: c0 + z (c1 + z (...)) evaluated innermost first."""
    q = coefs[0]
    for c in coefs[1:]:
        q = c + z * q
    return q


def fac(n):
    return mpf(math.factorial(n))


# Coefficients highest power first, as the shader's Horner nests them.
SIN = [coef(mpf(1) / fac(9)), coef(-mpf(1) / fac(7)), coef(mpf(1) / fac(5)), coef(-mpf(1) / fac(3))]
COS = [coef(-mpf(1) / fac(10)), coef(mpf(1) / fac(8)), coef(-mpf(1) / fac(6)), coef(mpf(1) / fac(4)), coef(mpf(-1) / 2)]
EXP = [coef(mpf(1) / fac(n)) for n in range(7, 1, -1)]
LOG = [coef(mpf(1) / n) for n in (9, 7, 5, 3)]
ONE = Val(iv.mpf(1), 0)
TWO = Val(iv.mpf(2), 0)


def sin_poly(r):  # p = r + (r s) q(s), s = r^2
    s = r * r
    q = horner(s, [c for c, _ in SIN])
    return r + (r * s) * q


def cos_poly(r):  # p = 1 + s q(s)
    s = r * r
    return ONE + s * horner(s, [c for c, _ in COS])


def exp_poly(r):  # p = 1 + r (1 + r (1/2 + ... + r / 7!))
    q = horner(r, [c for c, _ in EXP])
    return ONE + r * (ONE + r * q)


def log_poly(f):  # log(1 + f) = 2 (s + s z q(z)), s = f / (2 + f), z = s^2
    s = f / (TWO + f)
    z = s * s
    p = s + (s * z) * horner(z, [c for c, _ in LOG])
    return Val(p.v * 2, p.e * 2)  # the doubling is exact


def worst(pieces, poly, fn, trunc):
    w = mpf(0)
    for a, b in pieces:
        x = iv.mpf([a, b])
        p = poly(exact_input(a, b))
        fmin = min(abs(mpf(fn(x).a)), abs(mpf(fn(x).b)))
        if mpf(fn(x).a) <= 0 <= mpf(fn(x).b):
            raise SystemExit("piece straddles a zero")
        # p.v encloses the exact Taylor polynomial; the truncation is apart.
        w = max(w, (p.e + trunc(max(abs(a), abs(b)), a, b)) / fmin)
    return w


def geometric(lo, hi, n):
    r = (mpf(hi) / lo) ** (mpf(1) / n)
    return [(lo * r**i, lo * r ** (i + 1)) for i in range(n)]


def symmetric(lo, hi, n):
    g = geometric(lo, hi, n)
    return g + [(-b, -a) for a, b in g]


R_SC = mpf("0.7880")  # |reduced argument| bound for sin and cos
R_EXP = mpf("0.3470")  # for exp
F_LO, F_HI = mpf("-0.2930"), mpf("0.4143")  # f = m - 1 for log


def main():
    n = 600
    sin_w = worst(geometric(mpf(2) ** -40, R_SC, n), sin_poly, iv.sin, lambda r, a, b: r**11 / fac(11))
    cos_w = worst([(R_SC * i / n, R_SC * (i + 1) / n) for i in range(n)], cos_poly, iv.cos,
                  lambda r, a, b: r**12 / fac(12))
    exp_w = worst([(-R_EXP + 2 * R_EXP * i / n, -R_EXP + 2 * R_EXP * (i + 1) / n) for i in range(n)], exp_poly,
                  iv.exp, lambda r, a, b: mp.exp(r) * r**8 / fac(8))
    def atanh_tail(_, a, b):  # 2 atanh s - 2 (s + ... + s^9 / 9) <= 2 |s|^11 / 11 / (1 - s^2)
        s = max(abs(a / (2 + a)), abs(b / (2 + b)))
        return 2 * s**11 / 11 / (1 - s**2)
    log_w = worst(geometric(mpf(2) ** -40, F_HI, n) + [(-b, -a) for a, b in geometric(mpf(2) ** -40, -F_LO, n)],
                  log_poly, lambda x: iv.log(1 + x), atanh_tail)
    for name, w in (("sin", sin_w), ("cos", cos_w), ("exp", exp_w), ("log", log_w)):
        rel_p = w / (1 - w)  # against the computed value: |p - f| <= w |f| <= w / (1 - w) |p|
        print(f"{name}: |p - f| <= {mp.nstr(w / U, 6)} u |f| <= {mp.nstr(rel_p / U, 6)} u |p|  ({mp.nstr(rel_p, 8)})")
    # Coefficients as the shader writes them (shortest round-trip decimal).
    for name, cs in (("sin", SIN), ("cos", COS), ("exp", EXP), ("log", LOG)):
        print(name, [repr(float(c)) for _, c in cs])


if __name__ == "__main__":
    main()
