"""Algorithm 1 of the paper (active learning with MUSEL), independent of where its parts run.

`run_loop` drives a Backend (musel_ros.run.backend): m_init random experiences, then n_iter iterations of
train -> select -> execute -> add, evaluating the run's measure (musel_ros.run.measures: the test grid, a held-out
set or the prequential error) every eval_every iterations and ending early when the run's budget is spent or its
stopping rule says so (musel_ros.run.budget, musel_ros.run.stopping). Every record goes to a sink
(the run writer: MCAP log, metrics, live topics) as soon as it exists: per iteration the training round, the k
experiences, an IterationRecord for viewers (config.marker_candidates candidates, the outcomes) and, when due, the
evaluation.
"""
from __future__ import annotations

import time

import numpy as np
from tqdm import tqdm

from musel_ros.records import ExecutionRecord, ExperienceRecord, IterationRecord
from musel_ros.run.backend import INIT_STREAM, SELECT_STREAM, Backend, Sink, stream_seed
from musel_ros.run.budget import Budget
from musel_ros.run.config import RunConfig
from musel_ros.run.failures import FailureCount, execute_with_retries, learned
from musel_ros.run.measures import GRID, Measures
from musel_ros.run.stopping import StopRule
from musel_ros.task.units import rmse_text

INIT_STRATEGY = "init"      # strategy name of the m_init random experiences


def run_loop(backend: Backend, config: RunConfig, measures: Measures, sink: Sink, progress: bool = True,
             resume=None, budget: Budget | None = None, rule: StopRule | None = None) -> int:
    """Algorithm 1. Every record goes to sink as soon as it exists; returns the number of experiences.

    With resume (a musel_ros.run.resume.Resumption, after `replay`), the loop continues after resume.iteration
    instead of starting over (evaluating that iteration first if its evaluation was lost).
    A KeyboardInterrupt propagates after the records so far were handed to the sink; so does TooManyFailures
    (musel_ros.run.failures), after the iteration whose attempts made the share too high. With a budget (default:
    the config's, nothing spent; musel_ros.run.budget) the loop ends after the iteration that spends it, that
    iteration evaluated; with a stopping rule (default: the config's) after the evaluation at which it says so.
    measures.history holds the evaluations so far (a resumed run's too)."""
    space = backend.task_space
    budget = Budget.of(config) if budget is None else budget
    rule = config.stopping(measures.measure == GRID) if rule is None else rule

    def evaluated(iteration: int, n: int):
        evaluation = measures.evaluate(backend, iteration, n)
        sink(evaluation)
        return evaluation

    if resume is None:
        failures = FailureCount(config.max_failure_share)
        n_experiences, first = initial_experiences(backend, config, sink, failures, budget, measures.saw), 1
    else:
        failures = resume.failures
        n_experiences, first = resume.experiences, resume.iteration + 1
        if resume.evaluate_first:  # the interruption came between that iteration's push and its evaluation
            evaluated(resume.iteration, n_experiences)
    if budget.spent() or rule.reason(measures.history):  # resumed with nothing left to spend, or stopped by its rule
        return n_experiences
    latest = "not yet measured"
    serving = None  # the model family auto last said it serves
    bar = tqdm(total=config.n_iter, initial=first - 1, desc=f"{config.task} {config.strategy} seed {config.seed}",
               unit="it", disable=not progress, smoothing=0.05)
    for iteration in range(first, config.n_iter + 1):
        t0 = time.perf_counter()
        status = backend.train()
        t1 = time.perf_counter()
        chosen = backend.select(config.strategy, config.m_cand, config.k,
                                stream_seed(config.seed, SELECT_STREAM, iteration), shown=config.marker_candidates)
        t2 = time.perf_counter()
        attempts, outcomes, n_learned = execute_and_learn(backend, chosen.inputs, config)
        sink(status)
        for a in attempts:
            j = a.pick
            experience = ExperienceRecord(iteration, config.strategy, chosen.inputs[j],
                                          space.encode(chosen.inputs[j])[0], a.effect, float(chosen.sigma[j]),
                                          float(chosen.min_distance[j]), float(chosen.learning_progress[j]),
                                          float(chosen.utility[j]), a.settled, t1 - t0, t2 - t1, a.push_time,
                                          bool(a.failure), a.failure, a.attempt, chosen.mean[j])
            sink(experience)
            measures.saw(experience)
        n_experiences += n_learned
        failures.count(attempts)
        budget.spend(attempts)
        sink(IterationRecord(iteration, config.strategy, chosen.candidates, chosen.candidate_utility,
                             chosen.inputs, outcomes))
        if status.incident:
            bar.write(f"iteration {iteration}: {status.incident}")
        if status.choice and status.family != serving:  # auto's decisions, said when the family changes
            bar.write(f"iteration {iteration}: {status.choice}")
            serving = status.family
        spent = budget.spent()
        if config.evaluates_at(iteration) or spent:
            evaluation = evaluated(iteration, n_experiences)
            latest = measured_text(space, evaluation)
            spent = spent or rule.reason(measures.history)
        bar.set_postfix_str(f"n={n_experiences}, {latest}" + (f", {failures.failures} failed" if failures.failures
                                                              else ""), refresh=False)
        bar.update()
        failures.check()
        if spent:
            bar.write(f"iteration {iteration}: the run ends: {spent}")
            break
    bar.close()
    if config.n_iter == 0:
        evaluated(0, n_experiences)
    return n_experiences


def measured_text(space, evaluation) -> str:
    """The evaluation's measure in words: 'test RMSE 38.5 mm', 'holdout RMSE ...', 'prequential RMSE ...'."""
    words = rmse_text(space, evaluation.rmse, evaluation.rmse_per_output, evaluation.nrmse)
    return words if evaluation.measure == GRID else f"{evaluation.measure} {words}"


def initial_experiences(backend: Backend, config: RunConfig, sink: Sink, failures: FailureCount,
                        budget: Budget, saw: Sink) -> int:
    """Algorithm 1, lines 1-3: a fresh model and m_init random experiences, an input that fails (after its
    retries) replaced by the next random draw (musel_ros.run.failures); returns how many (m_init)."""
    space = backend.task_space
    backend.reset(config.seed)
    rng = np.random.default_rng(stream_seed(config.seed, INIT_STREAM))
    n_learned = 0
    while n_learned < config.m_init:
        init_inputs = space.sample(config.m_init - n_learned, rng)
        attempts, outcomes, n_new = execute_and_learn(backend, init_inputs, config)
        for a in attempts:
            raw = init_inputs[a.pick]
            experience = ExperienceRecord(0, INIT_STRATEGY, raw, space.encode(raw)[0], a.effect, np.nan, np.nan,
                                          np.nan, np.nan, a.settled, 0.0, 0.0, a.push_time, bool(a.failure),
                                          a.failure, a.attempt)
            sink(experience)
            saw(experience)
        sink(IterationRecord(0, INIT_STRATEGY, np.zeros((0, init_inputs.shape[1])), np.zeros(0), init_inputs,
                             outcomes))
        n_learned += n_new
        failures.count(attempts)
        budget.spend(attempts)
        failures.check()
    return n_learned


def execute_and_learn(backend: Backend, inputs: np.ndarray, config: RunConfig) -> tuple[list, ExecutionRecord, int]:
    """Execute the inputs under the run's failure policy and add what did not fail to the model: (every attempt,
    the first attempt's ExecutionRecord, how many rows were learned)."""
    attempts, outcomes = execute_with_retries(backend.execute, inputs, config.execution_retries, config.unsettled,
                                              time.perf_counter)
    raw, effects = learned(inputs, attempts)
    if len(raw):
        backend.add(raw, effects)
    return attempts, outcomes, len(raw)
