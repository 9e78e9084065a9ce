#!/usr/bin/env python3
"""The polynomial of fast bilateral_filter's exact exp (src/kernels/bilateral_filter/exp_neg_detail.hpp).

e^r on |r| <= 1.0001 ln2 / 2 by the degree-7 interpolant at the 8 Chebyshev nodes of that
interval, in 60-digit decimal arithmetic; its coefficients rounded to double and printed as the
C++ array kExpPoly, then its largest relative error over 8,001 evenly spaced points, evaluated
with those doubles in decimal arithmetic. exp_neg_exact's proof needs that error, plus the C
library's 2^-32, below its rounding margin of 2^-30; the interpolation error bound
e^a a^8 / (2^7 8!) / e^-a (a the half-width) is printed beside it. Usage: scripts/exp_poly.py
"""
import math
from decimal import Decimal, getcontext

getcontext().prec = 60
DEGREE = 7
PI = Decimal("3.14159265358979323846264338327950288419716939937510582097494459")


def cos(x):
    """cos(x) by its Taylor series in the current decimal precision."""
    getcontext().prec += 2
    total, term, i = Decimal(1), Decimal(1), 0
    while True:
        i += 2
        term *= -x * x / (i * (i - 1))
        if total + term == total:
            break
        total += term
    getcontext().prec -= 2
    return +total


def chebyshev_polynomial(j):
    """Monomial coefficients of T_j."""
    prev, cur = [Decimal(1)], [Decimal(0), Decimal(1)]
    if j == 0:
        return prev
    for _ in range(j - 1):
        nxt = [Decimal(0)] + [2 * c for c in cur]
        for i, c in enumerate(prev):
            nxt[i] -= c
        prev, cur = cur, nxt
    return cur


def main():
    n = DEGREE + 1
    half_width = Decimal(2).ln() / 2 * Decimal("1.0001")
    nodes = [cos(PI * (2 * k + 1) / (2 * n)) for k in range(n)]
    values = [(half_width * t).exp() for t in nodes]
    series = []
    for j in range(n):
        tj = chebyshev_polynomial(j)
        s = sum(v * sum(c * t**i for i, c in enumerate(tj)) for v, t in zip(values, nodes))
        series.append(s * 2 / n / (2 if j == 0 else 1))
    monomial = [Decimal(0)] * n
    for j, c in enumerate(series):
        for i, a in enumerate(chebyshev_polynomial(j)):
            monomial[i] += c * a
    coefficients = [float(m / half_width**i) for i, m in enumerate(monomial)]
    worst = Decimal(0)
    for s in range(-4000, 4001):
        r = half_width * s / 4000
        p = Decimal(0)
        for c in reversed(coefficients):
            p = p * r + Decimal(c)
        worst = max(worst, abs(p / r.exp() - 1))
    print("constexpr double kExpPoly[%d] = {%s};" % (n, ", ".join(c.hex() for c in coefficients)))
    a = float(half_width)
    bound = math.exp(a) * a**n / (2 ** (n - 1) * math.factorial(n)) / math.exp(-a)
    print("largest relative error %.3g (2^%.2f) over the points; bound %.3g (2^%.2f)"
          % (worst, math.log2(worst), bound, math.log2(bound)))


if __name__ == "__main__":
    main()
