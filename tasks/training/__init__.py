"""Training and run folders.

- :mod:`~tasks.training.train`: ``make train``: build the env and the model, learn with checkpoints, resume;
- :mod:`~tasks.training.run_folder`: the run folder, the RL Zoo's layout, owning every file of a run;
- :mod:`~tasks.training.callbacks`: the SB3 callbacks (periodic evaluation with scores, checkpoints, ...);
- :mod:`~tasks.training.envs`: the one env factory (training, evaluation, recordings, the harness);
- :mod:`~tasks.training.threads`: torch threads per process;
- :mod:`~tasks.training.agent`: trained agents as folders (``make evaluate``, ``make view AGENT=``, shipping).
"""
