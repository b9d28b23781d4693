#!/usr/bin/env python3
"""Bit-hashes of the project's own seeded computations on fixed inputs, as JSON: diff two machines' outputs to see
which one depends on the CPU (the end-to-end check is scripts/checks/fingerprint.py; this one says where a difference
starts). Beside them, torch's own exp, log and sqrt of float tensors (MKL's VML, which the model avoids) for
contrast: under another CPU (or an emulated one) those may differ where the project's do not.

  .venv/bin/python scripts/checks/op_hashes.py [--out results/op_hashes/NAME.json]
  qemu-x86_64 -cpu Haswell .venv/bin/python scripts/checks/op_hashes.py    (with _ROS_WHEELS_BOOTSTRAP_COMPLETE=1)
"""
from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import torch

from musel_ros import numerics
from musel_ros.model import elementwise
from musel_ros.model.config import ModelConfig
from musel_ros.model.effect_model import EffectModel
from musel_ros.world.synthetic import TASK, smooth_effect

SEED = 0
SAMPLES = 300          # training samples of the model whose rounds are hashed
ROUNDS = 5             # training rounds before the parameters are hashed
CANDIDATES = 500       # inputs its prediction is hashed at (the paper's m_cand)
ELEMENTS = 100_000     # inputs of each elementwise function


def digest(values) -> str:
    array = values.detach().numpy() if isinstance(values, torch.Tensor) else np.asarray(values)
    return hashlib.sha256(np.ascontiguousarray(array).tobytes()).hexdigest()[:16]


def elementwise_hashes() -> dict[str, str]:
    """The model's exp, log and sqrt (musel_ros.model.elementwise) against torch's (VML)."""
    rng = np.random.default_rng(SEED)
    exponent = torch.from_numpy(rng.uniform(-30.0, 0.0, ELEMENTS).astype(np.float32))
    positive = torch.from_numpy(rng.uniform(1e-4, 1e2, ELEMENTS).astype(np.float32))
    out = {}
    for dtype in (torch.float32, torch.float64):
        name = str(dtype).removeprefix("torch.")
        out[f"elementwise.exp_ {name}"] = digest(elementwise.exp_(exponent.to(dtype, copy=True)))
        out[f"elementwise.log {name}"] = digest(elementwise.log(positive.to(dtype)))
        out[f"elementwise.sqrt {name}"] = digest(elementwise.sqrt(positive.to(dtype)))
        out[f"torch.exp (VML) {name}"] = digest(exponent.to(dtype).exp())
        out[f"torch.log (VML) {name}"] = digest(positive.to(dtype).log())
        out[f"torch.sqrt (VML) {name}"] = digest(positive.to(dtype).sqrt())
    return out


def model_hashes() -> dict[str, str]:
    """The SVDKL model on a smooth effect: its initial parameters, after each training round, and its prediction."""
    rng = np.random.default_rng(SEED)
    model = EffectModel(TASK, ModelConfig(seed=SEED))
    out = {"model initial parameters": digest(model.group.objective.flat.values)}
    raw = TASK.sample(SAMPLES, rng)
    model.add(raw, smooth_effect(raw))
    for index in range(ROUNDS):
        model.train_round()
        out[f"model parameters after round {index + 1}"] = digest(model.group.objective.flat.values)
    prediction = model.predict(TASK.sample(CANDIDATES, rng))
    out["model prediction mean"] = digest(prediction.mean)
    out["model prediction sigma"] = digest(prediction.sigma)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="write the JSON there (default: stdout)")
    args = parser.parse_args(argv)
    torch.set_num_threads(1)
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), "?")
    report = {"meta": {"cpu": cpu, "torch": torch.__version__, "numpy": np.__version__,
                       "aten_capability": torch.backends.cpu.get_cpu_capability(), "numerics": numerics.record()},
              "hashes": {**elementwise_hashes(), **model_hashes()}}
    text = json.dumps(report, indent=1) + "\n"
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
