"""Policies and teachers: the project's SB3 policies and learning from the classical controllers.

- :mod:`~tasks.policies.residual_policy`: ``ResidualPolicy``, an actor that starts at a zero residual on top of
  a teacher (the residual recipe);
- :mod:`~tasks.policies.set_policy`: permutation-equivariant object-set actors and critics (the set recipes);
- :mod:`~tasks.policies.demonstrations`: DAgger from a classical controller (the dagger recipes);
- :mod:`~tasks.policies.optimizers`: the optimiser settings every run gets (torch's fused Adam);
- :mod:`~tasks.policies.constant_critic`: SAC's and DDPG's MLP policies whose critics skip the weight gradients of
  the actor's loss (what make train builds).

The classical controllers themselves (the teachers) are :mod:`magman_env.control`.
"""
