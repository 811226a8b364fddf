"""Residual RL on a classical teacher (issue 29): the wrapper composes the teacher's action with a bounded
residual, a zero residual is the teacher exactly, and ``ResidualPolicy`` starts at a zero residual."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from magman_env.control.registry import make_controller
from magman_env.layout import observation_layout
from magman_env.residual import ResidualAction
from tasks.catalogue.configs import load_hyperparams
from tasks.catalogue.recipes import RECIPES
from tasks.catalogue.tasks import TASKS
from tasks.training.envs import EnvFactory

RESIDUAL = RECIPES["residual"]
#: every (task, algo) the residual recipe has an entry for
RESIDUAL_TASKS = sorted({name for algo in ("sac", "ddpg") for name in TASKS if RESIDUAL.has(name, algo)})
STEPS = 12


def _short(name: str):  # noqa: ANN202
    """The task's env under the residual recipe (its zoo env_wrapper), episodes cut to STEPS where they can be."""
    hyper = load_hyperparams("sac", (TASKS[name].gym_id,), RESIDUAL.conf_file("sac"))
    extra = {} if "hier" in name else {"max_episode_steps": STEPS}
    return EnvFactory(name, hyper).make(**extra)


def test_the_recipe_has_shaping() -> None:
    assert "shaping" in RESIDUAL_TASKS


@pytest.mark.parametrize("name", RESIDUAL_TASKS)
def test_env_checker(name: str) -> None:
    check_env(_short(name), skip_render_check=True)


@pytest.mark.parametrize("name", RESIDUAL_TASKS)
def test_zero_residual_is_the_teacher(name: str) -> None:
    """Stepping the residual env with 0 gives the observations and rewards of the teacher on the plain env."""
    env = _short(name)
    wrapper = env
    while not isinstance(wrapper, ResidualAction):
        wrapper = wrapper.env
    teacher = make_controller(wrapper.teacher_name)
    obs, _ = env.reset(seed=7)
    # The same episode on a fresh copy of the plain env, driven by the teacher itself.
    other = _short(name)
    while not isinstance(other, ResidualAction):
        other = other.env
    other = other.env
    o2, _ = other.reset(seed=7)
    teacher.reset(other)
    layout = observation_layout(env)
    for _ in range(STEPS):
        obs, r, term, trunc, info = env.step(np.zeros(env.action_space.shape, np.float32))
        o2, r2, term2, trunc2, _ = other.step(teacher(o2))
        assert r == r2 and term == term2 and trunc == trunc2
        inner = layout.latest_frame(obs)[:, :observation_layout(other).per_object] if wrapper._per_object \
            else np.asarray(obs)[: o2.size]
        np.testing.assert_array_equal(np.asarray(inner, np.float32).reshape(-1), np.asarray(o2).reshape(-1))
        if term or trunc:
            break


def test_residual_is_bounded_and_observed() -> None:
    env = _short("shaping")
    obs, _ = env.reset(seed=3)
    wrapper = env
    while not isinstance(wrapper, ResidualAction):
        wrapper = wrapper.env
    layout = observation_layout(env)
    t = wrapper.teacher_action
    cols = [layout.column(c) for c in ("teacher_x", "teacher_y")]
    np.testing.assert_allclose(layout.latest_frame(obs)[:, cols].reshape(-1),
                               np.clip(t / env.unwrapped.action_space.high, -1, 1), atol=1e-6)
    composed = wrapper.compose(np.ones(env.action_space.shape))
    half = (wrapper._high - wrapper._low) / 2
    assert np.all(composed - t <= wrapper.scale * half + 1e-12)
    assert np.all(composed <= wrapper._high)


@pytest.mark.parametrize("bad", [np.inf, np.nan])
def test_non_finite_residual_is_refused(bad: float) -> None:
    env = _short("shaping")
    env.reset(seed=0)
    action = np.zeros(env.action_space.shape, np.float32)
    action[3] = bad
    with pytest.raises(ValueError, match="action element 3"):
        env.step(action)


def test_bad_scale_and_teacher() -> None:
    base = TASKS["shaping"].make()
    with pytest.raises(ValueError, match="scale"):
        ResidualAction(base, scale=0.0)
    with pytest.raises(ValueError, match="unknown controller"):
        ResidualAction(base, teacher="nosuch")


#: the algorithms ResidualPolicy is built for (SB3's and sb3-contrib's, issue 31)
RESIDUAL_ALGOS = ["sac", "ddpg", "tqc", "crossq"]
#: the squashed-Gaussian ones (a log-std started at the residual std, the pull on tanh of the mean)
GAUSSIAN_ALGOS = ["sac", "tqc", "crossq"]


def _algo_class(algo: str) -> type:
    from tasks.catalogue.configs import algo_class

    return algo_class(algo)


@pytest.mark.parametrize("algo", RESIDUAL_ALGOS)
def test_residual_policy_starts_at_zero(algo: str, tmp_path) -> None:  # noqa: ANN001
    """The deterministic action of a fresh ResidualPolicy is exactly 0 on any observation, SAC's, TQC's and
    CrossQ's first std is the residual std, and the model saves and loads."""
    import torch as th

    from tasks.policies.residual_policy import RESIDUAL_STD

    env = _short("shaping")
    cls = _algo_class(algo)
    model = cls("ResidualPolicy", env, learning_starts=10, buffer_size=100, seed=0,
                policy_kwargs={"net_arch": [16, 16]})
    obs = np.stack([env.observation_space.sample() for _ in range(5)])
    action, _ = model.predict(obs, deterministic=True)
    assert np.array_equal(action, np.zeros_like(action))
    if algo in GAUSSIAN_ALGOS:
        model.policy.set_training_mode(False)
        with th.no_grad():
            _, log_std, _ = model.actor.get_action_dist_params(th.as_tensor(obs))
        th.testing.assert_close(log_std, th.full_like(log_std, float(np.log(RESIDUAL_STD))))
    model.learn(30)
    model.save(tmp_path / "m.zip")
    loaded = cls.load(tmp_path / "m.zip")
    np.testing.assert_array_equal(loaded.predict(obs, deterministic=True)[0], model.predict(obs, deterministic=True)[0])


@pytest.mark.parametrize("algo", RESIDUAL_ALGOS)
def test_teacher_pull_is_the_gradient_of_its_term(algo: str) -> None:
    """The actor update's extra gradient is exactly that of teacher_pull x mean(r^2) (r = tanh(mean) for SAC,
    TQC and CrossQ, the output for DDPG), and nothing is added outside a gradient pass."""
    import torch as th

    env = _short("shaping")
    weight = 0.7
    model = _algo_class(algo)("ResidualPolicy", env, buffer_size=100, seed=0,
                              policy_kwargs={"net_arch": [8], "teacher_pull": weight})
    actor = model.policy.actor
    actor.set_training_mode(False)  # CrossQ's batch renormalisation: the same statistics in every pass
    with th.no_grad():  # move off the zero start so the pull is not zero
        for p in actor.parameters():
            p.add_(0.3 * th.randn_like(p))
    obs = th.as_tensor(np.stack([env.observation_space.sample() for _ in range(4)]))

    def grads(pull: float, loss_of) -> list[th.Tensor]:  # noqa: ANN001
        actor.teacher_pull = pull
        actor.zero_grad()
        th.manual_seed(0)  # SAC's log-probability samples an action: the same one both times
        loss_of().backward()
        return [p.grad.clone() for p in actor.parameters() if p.grad is not None]

    if algo in GAUSSIAN_ALGOS:
        def residual() -> th.Tensor:
            return th.tanh(actor.get_action_dist_params(obs)[0])
        base = lambda: actor.action_log_prob(obs)[1].sum()  # noqa: E731
    else:
        def residual() -> th.Tensor:
            return actor(obs)
        base = lambda: actor(obs).sum()  # noqa: E731
    with_pull = grads(weight, base)
    manual = grads(0.0, lambda: base() + weight * (residual() ** 2).mean())
    for a, b in zip(with_pull, manual, strict=True):
        th.testing.assert_close(a, b)
    with th.no_grad():
        actor.teacher_pull = weight
        assert not actor(obs).requires_grad


def _filled_buffer(n_steps: int, buffer_size: int = 2000, **kwargs):  # noqa: ANN003, ANN202
    """A TeacherMixReplayBuffer of one env whose transition ``i`` has reward ``i``."""
    from gymnasium import spaces

    from tasks.policies.teacher_buffer import TeacherMixReplayBuffer

    box = spaces.Box(-1.0, 1.0, (2,), np.float32)
    buf = TeacherMixReplayBuffer(buffer_size, box, box, device="cpu", **kwargs)
    for i in range(n_steps):
        buf.add(np.zeros((1, 2)), np.zeros((1, 2)), np.zeros((1, 2)), np.array([float(i)]), np.array([False]),
                [{}])
    return buf


def test_teacher_buffer_draws_its_share_from_the_first_transitions() -> None:
    np.random.seed(0)  # noqa: NPY002  (the buffer draws from numpy's global generator, as SB3's do)
    buf = _filled_buffer(1000, demo_transitions=100, demo_fraction=0.25)
    rewards = np.concatenate([buf.sample(400).rewards.numpy().ravel() for _ in range(50)])
    batches = rewards.reshape(50, 400)
    assert (batches[:, :100] < 100).all()  # the share: round(0.25 x 400) from the teacher's slots
    assert set(np.unique(batches[:, :100])) == set(range(100))
    # the rest uniform over all 1,000: a tenth of it falls on the teacher's slots too
    assert abs((batches[:, 100:] < 100).mean() - 0.1) < 0.02
    assert batches.max() == 999


def test_teacher_buffer_share_starts_after_the_warm_up_and_stops_when_it_wraps() -> None:
    assert _filled_buffer(50, demo_transitions=100).demo_count(256) == 0  # the warm-up is not over
    assert _filled_buffer(100, demo_transitions=100).demo_count(256) == 64
    wrapped = _filled_buffer(130, buffer_size=120, demo_transitions=100)
    with pytest.warns(UserWarning, match="wrapped"):
        assert wrapped.demo_count(256) == 0


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"demo_transitions": 0}, "demo_transitions must be an integer >= 1"),
    ({"demo_fraction": 1.5}, r"demo_fraction must be a number in \[0, 1\]"),
])
def test_teacher_buffer_bad_settings_are_one_line(kwargs: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        _filled_buffer(0, **kwargs)


@pytest.mark.parametrize("algo", ["sac", "ddpg", "tqc"])
def test_layer_norm_critics_and_their_targets_save_and_load(algo: str, tmp_path) -> None:  # noqa: ANN001
    import torch as th

    env = _short("shaping")
    cls = _algo_class(algo)
    model = cls("ResidualPolicy", env, learning_starts=10, buffer_size=100, seed=0,
                policy_kwargs={"net_arch": [16, 16], "critic_layer_norm": True})
    for critic in (model.policy.critic, model.policy.critic_target):
        for q_net in critic.q_networks:
            kinds = [type(m).__name__ for m in q_net]
            assert kinds == ["Linear", "LayerNorm", "ReLU", "Linear", "LayerNorm", "ReLU", "Linear"]
    names = {n for n, _ in model.policy.critic.named_parameters()}
    assert {"qf0.1.weight", "qf0.4.bias", "qf0.6.bias"} <= names  # LayerNorms at 1 and 4, the output at 6
    model.learn(30)
    model.save(tmp_path / "m.zip")
    loaded = cls.load(tmp_path / "m.zip")
    obs = th.as_tensor(np.stack([env.observation_space.sample() for _ in range(4)]))
    act = th.zeros((4, *env.action_space.shape))
    with th.no_grad():
        for a, b in zip(model.policy.critic(obs, act), loaded.policy.critic(obs, act), strict=True):
            th.testing.assert_close(a, b)
    plain = cls("ResidualPolicy", env, buffer_size=100, seed=0, policy_kwargs={"net_arch": [16, 16]})
    assert not any(isinstance(m, th.nn.LayerNorm) for m in plain.policy.critic.modules())
    with pytest.raises(ValueError, match="critic_layer_norm must be True or False"):
        cls("ResidualPolicy", env, buffer_size=100, policy_kwargs={"critic_layer_norm": "yes"})


def test_crossq_residual_policy_refuses_layer_norm_critics() -> None:
    """CrossQ's critics normalise with batch renormalisation: a LayerNorm on top is refused in one line."""
    with pytest.raises(ValueError, match="critic_layer_norm is not for ResidualCrossQPolicy"):
        _algo_class("crossq")("ResidualPolicy", _short("shaping"), buffer_size=100,
                              policy_kwargs={"critic_layer_norm": True})


def test_teacher_pull_decays_to_zero_on_the_run_steps() -> None:
    from tasks.training.callbacks import TeacherPullDecay

    decay = TeacherPullDecay(start=100, steps=50)
    decay.initial = 2.0
    assert [decay.weight(t) for t in (0, 100, 125, 150, 1000)] == [2.0, 2.0, 1.0, 0.0, 0.0]
    for bad in ({"start": -1, "steps": 5}, {"start": 0, "steps": 0}):
        with pytest.raises(ValueError, match="TeacherPullDecay"):
            TeacherPullDecay(**bad)


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_actor_ramp_scales_the_actor_step_and_restores_the_rate(algo: str) -> None:
    """``ActorWarmup(ramp=...)``: after the warm-up, one step of the actor's optimiser moves its weights by the
    ramp's share of a full step (Adam's first step moves each weight by about lr), the critics' by a full one,
    and the rate SB3 set is back after the step."""
    import torch as th
    from stable_baselines3 import DDPG, SAC

    from tasks.training.callbacks import ActorWarmup

    env = _short("shaping")
    model = (SAC if algo == "sac" else DDPG)("MlpPolicy", env, learning_rate=1e-3, buffer_size=100, seed=0,
                                            policy_kwargs={"net_arch": [8]})
    warm = ActorWarmup(steps=100, ramp=400)
    assert [warm.lr_factor(t) for t in (0, 99, 100, 200, 500, 10**6)] == [0.0, 0.0, 0.0, 0.25, 1.0, 1.0]
    assert ActorWarmup(steps=100).lr_factor(100) == 1.0
    warm.init_callback(model)
    warm.on_training_start(locals(), globals())

    def step_size(optimizer: th.optim.Optimizer, params: list[th.nn.Parameter]) -> float:
        optimizer.state.clear()
        before = [p.detach().clone() for p in params]
        for p in params:
            p.grad = th.ones_like(p)
        optimizer.step()
        return float(max((p.detach() - b).abs().max() for p, b in zip(params, before, strict=True)))

    actor, critic = model.policy.actor, model.policy.critic
    for done, share in ((200, 0.25), (300, 0.5), (50, 0.0), (1000, 1.0)):
        model.num_timesteps = done
        assert step_size(actor.optimizer, list(actor.parameters())) == pytest.approx(1e-3 * share, rel=1e-3)
        assert actor.optimizer.param_groups[0]["lr"] == 1e-3
    assert step_size(critic.optimizer, list(critic.parameters())) == pytest.approx(1e-3, rel=1e-3)
    warm.on_training_end()
    model.num_timesteps = 200
    assert step_size(actor.optimizer, list(actor.parameters())) == pytest.approx(1e-3, rel=1e-3)
    for bad in ({"steps": -1}, {"steps": 10, "ramp": -5}, {"steps": 10, "ramp": 2.5}):
        with pytest.raises(ValueError, match="ActorWarmup"):
            ActorWarmup(**bad)


def test_make_train_takes_the_demo_share_layer_norm_and_decay(tmp_path) -> None:  # noqa: ANN001
    """The three parts as zoo keys of the residual recipe, through make train's path (smoke budget)."""
    from stable_baselines3 import SAC

    from tasks.policies.teacher_buffer import TeacherMixReplayBuffer
    from tasks.training.run_folder import RunFolder
    from tasks.training.train import train

    hyper = {"n_timesteps": 60, "learning_starts": 20, "batch_size": 16, "buffer_size": 1000,
             "replay_buffer_class": "tasks.policies.teacher_buffer.TeacherMixReplayBuffer",
             "replay_buffer_kwargs": "dict(demo_transitions=30, demo_fraction=0.5)",
             "policy_kwargs": "dict(net_arch=[16, 16], teacher_pull=1.0, critic_layer_norm=True)",
             "callback": [{"tasks.training.callbacks.ActorWarmup": {"steps": 30}},
                          {"tasks.training.callbacks.TeacherPullDecay": {"start": 30, "steps": 20}}]}
    path = train("mixing-nodyn", "sac", seed=0, log_dir=tmp_path, eval_freq=60, eval_episodes=1,
                 progress_bar=False, rerun=False, checkpoint_freq=0, threads=1, hyper_overrides=hyper,
                 recipe="residual", env_overrides={"max_episode_steps": 20})
    model = SAC.load(RunFolder.open(path).model, device="cpu")
    assert model.policy.critic_layer_norm and model.policy.teacher_pull == 1.0
    assert model.replay_buffer_class is TeacherMixReplayBuffer
    assert model.replay_buffer_kwargs == {"demo_transitions": 30, "demo_fraction": 0.5}


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_periodic_evaluations_leave_the_training_as_it_is(algo: str, tmp_path) -> None:  # noqa: ANN001
    """A run trained with 1 or 3 episodes per periodic evaluation (and none) ends at the same weights, bit for bit
    (the same code twice): the evaluations draw from their own env and a deterministic policy, nothing of the
    training's random state (benchmarks/residual.py --callback-episodes relies on it)."""
    import torch as th
    from stable_baselines3 import DDPG, SAC

    from tasks.training.run_folder import RunFolder
    from tasks.training.train import train

    hyper = {"n_timesteps": 80, "learning_starts": 20, "batch_size": 16, "buffer_size": 1000,
             "policy_kwargs": "dict(net_arch=[16, 16])"}
    weights = []
    for episodes, freq in ((1, 20), (3, 20), (1, 1000)):
        path = train("mixing-nodyn", algo, seed=3, log_dir=tmp_path / f"{episodes}-{freq}", eval_freq=freq,
                     eval_episodes=episodes, progress_bar=False, rerun=False, checkpoint_freq=0, threads=1,
                     hyper_overrides=hyper, recipe="residual", env_overrides={"max_episode_steps": 10})
        model = (SAC if algo == "sac" else DDPG).load(RunFolder.open(path).model, device="cpu")
        weights.append(th.cat([p.detach().reshape(-1) for p in model.policy.parameters()]))
    assert weights[0].abs().sum() > 0
    for other in weights[1:]:
        assert th.equal(weights[0], other)
