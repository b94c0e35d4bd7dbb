"""A moving average of the weights while training (`cosim train --ema-decay D`).

A fine-tune's closed-loop behaviour can change from one checkpoint to the next while its
losses barely move (docs/training_stages.md, "One recipe, one data folder, two runs"): the
weights of one step are one draw of the optimizer's noise. The exponential moving average
W_ema <- D W_ema + (1 - D) W after every step (BatchNorm's running statistics included)
averages over about 1 / (1 - D) steps. torch's AveragedModel does the arithmetic.
"""

from __future__ import annotations

from typing import Any

from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn

from agent.model import ChauffeurNet

EMA_DIR = "ema"  # under OUT/checkpoints: the moving average kept at each checkpoint
EMA_STATE_KEY = "ema"  # in OUT/last.pt: the average's state, so --resume continues it


class WeightEMA:
    """The moving average of a model's weights, updated after each optimizer step."""

    def __init__(self, model: ChauffeurNet, decay: float) -> None:
        self.decay = decay
        self._average = AveragedModel(
            model, multi_avg_fn=get_ema_multi_avg_fn(decay), use_buffers=True
        )

    def update(self, model: ChauffeurNet) -> None:
        self._average.update_parameters(model)

    @property
    def model(self) -> ChauffeurNet:
        """The averaged weights as a ChauffeurNet, to save or drive."""
        return self._average.module

    def state_dict(self) -> dict[str, Any]:
        return self._average.state_dict()

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self._average.load_state_dict(state)
