"""The eight selection strategies by name, each the product of a subset of MUSEL's three factors (paper Sec. 3.5,
Eq. 8), so that an ablation is one composition, not a copy:

    musel: sigma*l*LP   sigma: sigma   lp: LP   md: l   random: 1 (ties broken at random = uniform choice)
    musel-no-sigma: l*LP   musel-no-lp: sigma*l   musel-no-md: sigma*LP

Names only (no numpy): the run configuration and the CLIs validate strategies without loading the selection math
(musel_ros.selection).
"""
from __future__ import annotations

SIGMA, MIN_DISTANCE, LEARNING_PROGRESS = "sigma", "md", "lp"
STRATEGY_FACTORS: dict[str, tuple[str, ...]] = {
    "musel": (SIGMA, MIN_DISTANCE, LEARNING_PROGRESS),
    "random": (),
    "sigma": (SIGMA,),
    "lp": (LEARNING_PROGRESS,),
    "md": (MIN_DISTANCE,),
    "musel-no-sigma": (MIN_DISTANCE, LEARNING_PROGRESS),
    "musel-no-lp": (SIGMA, MIN_DISTANCE),
    "musel-no-md": (SIGMA, LEARNING_PROGRESS),
}
STRATEGIES = tuple(STRATEGY_FACTORS)


def check_strategy(name: str) -> tuple[str, ...]:
    """The factors of a strategy, or ValueError naming the valid strategies."""
    try:
        return STRATEGY_FACTORS[name]
    except KeyError:
        raise ValueError(f"unknown strategy {name!r}; valid: {', '.join(STRATEGIES)}") from None


def check_request(strategy: str, m_cand: int, k: int, seed: int = 0):
    """Raise ValueError saying what is wrong with a selection request (strategy, candidates, picks, seed)."""
    check_strategy(strategy)
    if seed < 0:
        raise ValueError(f"seed must be >= 0, got {seed}")
    if m_cand < 1:
        raise ValueError(f"m_cand must be at least 1, got {m_cand}")
    if not 1 <= k <= m_cand:
        raise ValueError(f"k must be in [1, m_cand={m_cand}], got {k}")
