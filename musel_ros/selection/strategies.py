"""The selection strategies by name.

The paper's eight are each the product of a subset of MUSEL's three factors (paper Sec. 3.5, Eq. 8), so that an
ablation is one composition, not a copy:

    musel: sigma*l*LP   sigma: sigma   lp: LP   md: l   random: 1 (ties broken at random = uniform choice)
    musel-no-sigma: l*LP   musel-no-lp: sigma*l   musel-no-md: sigma*LP

The peers are the field's selectors for regression (docs/FIELD.md), not products of those factors:

    gsy: greedy sampling in the output space   igs: improved greedy sampling, input x output distances
         (Wu, Lin & Huang 2019; musel_ros.selection.greedy_sampling)
    lcmd: largest cluster maximum distance   bait: BAIT   maxdet: greedy determinant maximisation
    kmeanspp: k-means++ seeding, all on the learner's deep-kernel features
         (Holzmüller, Zaverkin, Kästner & Steinwart 2023, through bmdal_reg; musel_ros.selection.kernel_batch)
    ivr: integrated posterior variance reduction   epig: expected predictive information gain, both from the
         learner's joint posterior over candidates and reference inputs (musel_ros.selection.prediction_oriented)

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
PAPER_STRATEGIES = tuple(STRATEGY_FACTORS)
GREEDY_SAMPLING: dict[str, str] = {"gsy": "y", "igs": "xy"}  # the distances each one multiplies
KERNEL_BATCH = ("lcmd", "bait", "maxdet", "kmeanspp")  # in the learner's feature space, through bmdal_reg
PREDICTION_ORIENTED = ("ivr", "epig")  # from the learner's joint posterior over candidates and reference inputs
PEER_STRATEGIES = (*GREEDY_SAMPLING, *KERNEL_BATCH, *PREDICTION_ORIENTED)
STRATEGIES = PAPER_STRATEGIES + PEER_STRATEGIES


def check_strategy(name: str) -> str:
    """The strategy's name, or ValueError naming the valid strategies."""
    if name not in STRATEGIES:
        raise ValueError(f"unknown strategy {name!r}; valid: {', '.join(STRATEGIES)}")
    return name


def factors(name: str) -> tuple[str, ...]:
    """The MUSEL factors whose product a paper strategy ranks by; ValueError for a peer or an unknown name."""
    if check_strategy(name) not in STRATEGY_FACTORS:
        raise ValueError(f"{name} is not a product of MUSEL's factors")
    return STRATEGY_FACTORS[name]


def check_request(strategy: str, m_cand: int, k: int, seed: int = 0):
    """Raise ValueError saying what is wrong with a selection request (strategy, candidates, picks, seed)."""
    check_strategy(strategy)
    if seed < 0:
        raise ValueError(f"seed must be >= 0, got {seed}")
    if m_cand < 1:
        raise ValueError(f"m_cand must be at least 1, got {m_cand}")
    if not 1 <= k <= m_cand:
        raise ValueError(f"k must be in [1, m_cand={m_cand}], got {k}")
