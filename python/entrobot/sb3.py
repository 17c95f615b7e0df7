"""The entropy protocol (:mod:`entrobot.protocol`) as a Stable-Baselines3 callback.

``from entrobot.sb3 import EntropyCheckpoints`` works without SB3 installed; SB3 is imported
when the callback is made::

    from stable_baselines3 import DQN
    from entrobot.sb3 import EntropyCheckpoints

    model = DQN("MlpPolicy", "entrobot/Robot-v0")
    cb = EntropyCheckpoints("entrobot/Robot-v0", every=5000, runs=20, out="dqn-checkpoints")
    model.learn(50_000, callback=cb)
    cb.result.effect("rebound_H_action")

It snapshots the policy (a deep copy, frozen) at step 0 and every ``every`` steps of
``model.learn``, and at the end; after training it runs the protocol over the snapshots and
writes the tidy files of a one-trial study into ``out`` (checkpoints.csv, runs.csv,
summary.csv, effects.csv, findings.json, manifest.json with kind "checkpoints").

Agents that are not SB3's use :class:`entrobot.protocol.Checkpointer` with their own
``snapshot()`` (a method returning a frozen callable ``obs -> action``).
"""

from __future__ import annotations

from typing import Any

from .protocol import Checkpointer, Result

__all__ = ["EntropyCheckpoints"]


def _callback_class() -> type:
    try:
        from stable_baselines3.common.callbacks import BaseCallback
    except ImportError as e:
        raise ImportError(
            "entrobot.sb3.EntropyCheckpoints needs Stable-Baselines3: pip install stable-baselines3"
        ) from e

    class _EntropyCheckpoints(BaseCallback):  # type: ignore[misc]
        __doc__ = EntropyCheckpoints.__doc__

        def __init__(self, env: Any, *, every: int, out: Any = None, verbose: int = 0, **protocol: Any) -> None:
            super().__init__(verbose)
            if not protocol.get("deterministic", True) and "seed_policy" not in protocol:
                import torch

                # Sampled actions come from torch's generator: seed it from the run's streams.
                protocol["seed_policy"] = torch.manual_seed
            self.checkpointer = Checkpointer(env, every=every, **protocol)
            self.out = out
            self.result: Result | None = None

        def snapshot(self) -> Any:
            # A new policy of the same class and arguments holding a copy of the weights as
            # they are now (as SB3's own BasePolicy.load builds one); predict() is SB3's.
            # A deepcopy of the live policy can fail: tensors of the last update's graph.
            policy = self.model.policy
            clone = type(policy)(**policy._get_constructor_parameters()).to(policy.device)
            clone.load_state_dict({k: v.detach().clone() for k, v in policy.state_dict().items()})
            clone.set_training_mode(False)
            return clone

        def _on_training_start(self) -> None:
            self.checkpointer.maybe(self.num_timesteps, self)

        def _on_step(self) -> bool:
            self.checkpointer.maybe(self.num_timesteps, self)
            return True

        def _on_training_end(self) -> None:
            if self.checkpointer.steps[-1] != self.num_timesteps:
                self.checkpointer.record(self.num_timesteps, self.snapshot())
            self.result = self.checkpointer.finish(self.out)
            if self.verbose:
                for f in self.result.findings:
                    print(f"entrobot: {f['id']} {'holds' if f['holds'] else 'does not hold'}: {f['evidence']}")

    return _EntropyCheckpoints


class EntropyCheckpoints:
    """An SB3 callback: ``EntropyCheckpoints(env, every=N, runs=…, moves=…, seed=…, out=DIR,
    state_of=…, reward_binnings=…, deterministic=True)``; ``env`` is the evaluation
    environment's id or factory. ``deterministic=False`` samples each action from the
    policy's distribution (torch's generator, seeded per checkpoint from the protocol's
    streams), so an untrained policy behaves at random like the paper's policy 1 rather than
    as one constant action.
    After ``model.learn`` its ``result`` is the :class:`entrobot.protocol.Result`."""

    def __new__(cls, *args: Any, **kwargs: Any) -> Any:
        return _callback_class()(*args, **kwargs)
