"""pymunk's collision callbacks compiled to C (numba ``cfunc``), so pymunk calls no Python during a step.

In a module of its own, imported only by engines whose world holds a polygon (the only contacts with a
pre-solve handler): creating a ``cfunc`` readies numba's code generator, about a second once per process.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np
from numba import carray, cfunc, types

#: pymunk 7's (Munk2D's) cpCollisionPreSolveFunc: void f(cpArbiter *arb, cpSpace *space, cpDataPointer data)
PRE_SOLVE_SIGNATURE = types.void(types.voidptr, types.voidptr, types.voidptr)


@cache
def restitution_pre_solve(restitution: float) -> Any:
    """A pymunk pre-solve callback in C setting every contact's restitution (``cpArbiter.e``, the struct's first
    field, a double) to ``restitution``, a constant compiled into it: what the rigid engine's Python callbacks
    do, without pymunk calling back into Python at every touching pair of every sub-step. It reads neither the
    space nor the handler's data (pymunk's own handle stays there). One per value and process, compiled when
    first asked for (not cached on disk, so an edited constant is never served stale);
    :func:`magman_env.engines.rigid.install_c_pre_solve` checks the field first. ``.address`` is its C address."""
    value = float(restitution)

    def pre_solve(arbiter, space, data):  # type: ignore[no-untyped-def]
        carray(arbiter, 1, np.float64)[0] = value

    return cfunc(PRE_SOLVE_SIGNATURE)(pre_solve)
