"""How the tests compare floats that two code paths computed (issue 27: tests that pass on any machine).

A test may compare two float results exactly only where the same operations run in the same order on both sides:
the same code twice (determinism, a resume, a copy), data moved (copies, clipping, a stored array) or exact
arithmetic. Where two paths compute the same physics (a batched engine and a single env, compiled code called in
one call and in a loop, a compiled callback and a Python one, a recording and today's code), another CPU or
compiler may round them differently in the last bits: numba compiles for the host CPU and its coil sums may
reorder their additions (``compiled.SUM_FASTMATH``) to the host's vector width; numpy picks SIMD kernels for
``exp``, ``arctan2`` and the like at run time. Such a difference grows over a trajectory (contacts amplify it),
so those comparisons use :func:`assert_same`: each float entry must satisfy
``max |got - want| <= rtol * max |want| + ATOL`` (the error scaled by the entry's own magnitude, so an entry that
passes through zero does not demand an impossible relative accuracy).

- float64 (SI units: metres, m/s, newtons, rewards): :data:`RTOL_64` = 1e-8 of scale. Measured (2026-12-23,
  ``tests/test_regression.py``'s 31 recorded cases): numba compiled for a generic x86-64 CPU in place of this
  one's (``NUMBA_CPU_NAME=generic``: no AVX, no FMA, other vector widths) at most 4e-4 of it; numpy without its
  AVX2 kernels (``NPY_DISABLE_CPU_FEATURES=X86_V3``) 1.2e-4, as with them; the pure-numpy kernels
  (``MAGMAN_KERNELS=numpy``) 0.18 (of a float32 observation: under one ulp). On an AVX-512 CPU (2026-12-24)
  numpy's X86_V4 ``exp`` kernels round unlike numba's libm: one call of the advance kernel differs by 4e-12 of
  scale (``tests/test_kernels.py``, whose own 1e-12 then failed; ``NPY_DISABLE_CPU_FEATURES="X86_V4"``: 1.4e-13).
  A 1e-6 relative change of the model's constants is 230x over it
  (``test_regression.test_tolerance_catches_a_real_change``).
- float32 (observations): :data:`RTOL_32`, four float32 ulps of scale, the resolution they are stored at.

Flags, counts and other integers must be equal.

To run the suite as a machine that rounds differently would (numba for a generic x86-64 CPU, numpy without its
AVX2 kernels; about twice the time, the kernels compiled again into their own cache)::

    NUMBA_CPU_NAME=generic NUMBA_CACHE_DIR=/tmp/numba-generic NPY_DISABLE_CPU_FEATURES=X86_V3 make test

2026-12-23: 1,265 passed, 2 skipped (24 min beside two training runs).
2026-12-24, on an AVX-512 CPU: 1,358 passed, 3 skipped (7.3 min, nothing else running).
"""

from __future__ import annotations

from typing import Any

import numpy as np

RTOL_64 = 1e-8
RTOL_32 = 4.0 * 2.0**-23
ATOL = 1e-15  # absolute floor, in the entry's SI unit, for entries that are zero throughout


def difference(got: Any, want: Any) -> float:
    """The worst error of ``got`` against ``want`` as a share of the tolerance (<= 1 passes); exact entries
    (booleans, integers, shapes, NaN places) that differ give ``inf``."""
    new, old = np.asarray(got), np.asarray(want)
    if new.shape != old.shape:
        return float("inf")
    if old.dtype.kind != "f" and new.dtype.kind != "f":
        return 0.0 if np.array_equal(new, old) else float("inf")
    rtol = RTOL_32 if np.float32 in (old.dtype, new.dtype) else RTOL_64
    new, old = new.astype(np.float64), old.astype(np.float64)
    nan = np.isnan(old)
    if not np.array_equal(np.isnan(new), nan):
        return float("inf")
    if nan.all():
        return 0.0
    scale = float(np.abs(old[~nan]).max())
    return float(np.abs(new[~nan] - old[~nan]).max()) / (rtol * scale + ATOL)


def assert_same(got: Any, want: Any, what: str = "") -> None:
    """``got`` equals ``want`` to the rounding of another CPU (see the module): floats within the scaled
    tolerance, everything else exactly."""
    share = difference(got, want)
    assert share <= 1.0, (f"{what + ': ' if what else ''}off by {share:.3g} of the tolerance "
                          f"(float64 {RTOL_64:g} of scale, float32 4 ulps)")
