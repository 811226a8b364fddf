"""pymunk's collision callbacks compiled to C (numba ``cfunc``), so pymunk calls no Python during a step.

In a module of its own, imported only by engines whose world holds a polygon (the only contacts with a
pre-solve handler): creating a ``cfunc`` readies numba's code generator, about a second at import even when
loaded from the cache.
"""

from __future__ import annotations

import numpy as np
from numba import carray, cfunc, types


@cfunc(types.void(types.voidptr, types.voidptr, types.voidptr), cache=True)
def restitution_pre_solve(arbiter, space, data):  # type: ignore[no-untyped-def]
    """A pymunk (Munk2D) pre-solve callback, ``void f(cpArbiter *, cpSpace *, void *data)``: the contact's
    restitution (``cpArbiter.e``, the struct's first field, a double) set to the double at ``data``. What the
    rigid engine's Python callbacks do, without pymunk calling back into Python at every touching pair of
    every sub-step (:func:`magman_env.engines.rigid.install_c_pre_solve` checks the field first)."""
    carray(arbiter, 1, np.float64)[0] = carray(data, 1, np.float64)[0]
