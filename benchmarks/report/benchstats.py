# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""Statistics of the benchmark report (no plotting here, so the tests can import it anywhere).

Conventions (those of the planner developer tools of the ESP group, used by PDT):
- a run that has not found an exact solution by time t has infinite cost at t;
- the median of n values is the middle order statistic (n odd) or the mean of the two middle ones
  (n even; infinite when one of them is);
- the 100 c % confidence interval of the median is [x_(k), x_(n+1-k)] for the largest k >= 1 with
  P(k <= B <= n - k) >= c, B ~ Binomial(n, 1/2) (order statistics, 1-based; distribution free). With
  too few runs (n <= 7 for c = 0.99) no k qualifies and the interval is undefined (NaN, NaN).
"""
import math

INF = float("inf")
NAN = float("nan")


def binomial_half_cdf(n, j):
    """P(B <= j) for B ~ Binomial(n, 1/2), exact (integers)."""
    if j < 0:
        return 0.0
    j = min(j, n)
    return sum(math.comb(n, i) for i in range(j + 1)) / 2.0 ** n


def median_ci_indices(n, confidence=0.99):
    """1-based order-statistic indices (lo, hi) of the median's interval, or None when undefined."""
    best = None
    for k in range(1, n // 2 + 1):
        coverage = 1.0 - 2.0 * binomial_half_cdf(n, k - 1)
        if coverage >= confidence:
            best = k
        else:
            break
    if best is None:
        return None
    return best, n + 1 - best


def median(values):
    xs = sorted(values)
    n = len(xs)
    if n == 0:
        return NAN
    if n % 2 == 1:
        return xs[n // 2]
    a, b = xs[n // 2 - 1], xs[n // 2]
    if math.isinf(a) or math.isinf(b):
        return INF
    return 0.5 * (a + b)


def median_ci(values, confidence=0.99):
    """(median, lower, upper); unsolved runs enter as inf; bounds NaN when n is too small."""
    xs = sorted(values)
    idx = median_ci_indices(len(xs), confidence)
    if idx is None:
        return median(xs), NAN, NAN
    return median(xs), xs[idx[0] - 1], xs[idx[1] - 1]


def cost_at(t, progress, first_time, first_cost, run_time, final_cost):
    """Best cost of one run at time t: the lowest of the sampled progress costs up to t, the first solution's cost
    from its time on and the final cost from the end of the run on; inf before any of them."""
    best = INF
    for (ti, ci) in progress:
        if ti <= t and ci is not None and ci < best:
            best = ci
    if first_time is not None and t >= first_time and first_cost is not None:
        best = min(best, first_cost)
    if run_time is not None and t >= run_time and final_cost is not None:
        best = min(best, final_cost)
    return best


def success_rate_at(t, first_times):
    """Fraction of runs with a first solution at or before t (None means never)."""
    if not first_times:
        return NAN
    return sum(1 for x in first_times if x is not None and x <= t) / float(len(first_times))


def ratio(a, b):
    """a / b for medians that may be infinite: inf/inf and nan are undefined (NaN), x/inf = 0, inf/x = inf."""
    if math.isnan(a) or math.isnan(b):
        return NAN
    if math.isinf(a) and math.isinf(b):
        return NAN
    if math.isinf(b):
        return 0.0
    if b == 0.0:
        return INF if a > 0.0 else 1.0
    return a / b
