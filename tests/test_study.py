"""The study layer (musel_ros/study/, musel-study): a tiny real study through the CLI's own code path."""
import dataclasses
import math
import shutil
import subprocess
import threading
from datetime import datetime

import numpy as np
import pytest
import yaml

from conftest import REPO, VENV_BIN
from musel_ros.names import LEARNING_PROGRESS_TOPIC
from musel_ros.run.config import RunConfig
from musel_ros.run.folder import RunFolder
from musel_ros.settings import from_dict
from musel_ros.selection.strategies import PAPER_STRATEGIES, STRATEGIES
from musel_ros.run.group_timing import read_timing
from musel_ros.study import StudyError, aggregate, analysis, estimate, figures, groups, plan, presets, progress, tables
from musel_ros.world.config import WorldConfig
from studyutil import RUN_IDS, TINY, cli, metrics, read_csv, shared_tiny_study

STAMP = "%Y-%m-%dT%H:%M:%S%z"  # study.yaml's times


@pytest.fixture(scope="module")
def tiny_study(tmp_path_factory):
    """A copy of the session's tiny study: tests here rerun it and remove its files."""
    return shared_tiny_study(tmp_path_factory, copy_to=tmp_path_factory.mktemp("copy") / "study")


def test_every_planned_run_completes_with_the_study_settings(tiny_study):
    study_dir, output = tiny_study
    assert "4 runs, 0 completed before, 4 to run in 2 lockstep groups of up to 10 with 2 workers" in output
    assert "4 ran, 0 skipped (completed before), 0 failed" in output
    run_lines = [line for line in output.splitlines() if line.startswith("[")]
    assert [line.split()[0] for line in run_lines] == ["[1/4]", "[2/4]", "[3/4]", "[4/4]"]
    group_lines = [line for line in output.splitlines() if line.startswith("group ")]
    assert len(group_lines) == 2 and all("run-iterations/s" in line and "ETA" in line for line in group_lines)
    assert sorted(p.name for p in (study_dir / "runs").iterdir()) == sorted(RUN_IDS)
    for name in RUN_IDS:
        run_dir = study_dir / "runs" / name
        assert yaml.safe_load((run_dir / "summary.yaml").read_text())["completed"] is True
        run = yaml.safe_load((run_dir / "config.yaml").read_text())["run"]
        assert (run["task"], run["strategy"], run["seed"]) == ("one_sphere", name.split("-")[1], int(name[-1]))
        assert (run["n_iter"], run["eval_every"], run["grid"], run["lp_log_every"]) == (6, 3, [2, 3, 3], 1)
        assert len(yaml.safe_load((run_dir / "config.yaml").read_text())["lockstep_group"]["runs"]) == 2
        assert list(metrics(run_dir)[0]) == [3, 6]
    record = yaml.safe_load((study_dir / "study.yaml").read_text())
    assert record["preset"]["n_iter"] == 6
    (part,) = record["parts"]  # this invocation, timed: its wall clock agrees with its monotonic elapsed time
    assert (part["to_run"], part["ran"], part["failed"], part["interrupted"]) == (4, 4, 0, False)
    wall = datetime.strptime(part["finished"], STAMP) - datetime.strptime(part["started"], STAMP)
    assert part["elapsed_s"] > 0 and abs(wall.total_seconds() - part["elapsed_s"]) <= 2.0
    assert part["estimated_s"] > 0  # what the estimate said of it, beside what it took
    # Each group's timing rows (musel_ros.run.group_timing): at its first round and at its end.
    for timing in sorted((study_dir / "logs").glob("group-*.timing.csv")):
        first, last = read_timing(timing)
        assert (first["rounds"], first["members"], last["rounds"], last["members"]) == (0, 2, 6, 0)
    assert len(list((study_dir / "logs").glob("group-*.timing.csv"))) == 2


def test_aggregate_equals_the_numbers_computed_from_metrics_csv(tiny_study):
    study_dir, _ = tiny_study
    status, _ = cli("aggregate", "--study-dir", study_dir)
    assert status == 0
    summary = read_csv(study_dir / "summary.csv")
    assert list(summary[0]) == list(aggregate.SUMMARY_COLUMNS)
    assert [(r["strategy"], r["iteration"]) for r in summary] == [
        ("musel", "3"), ("musel", "6"), ("random", "3"), ("random", "6")]
    for row in summary:
        values = [metrics(study_dir / "runs" / f"one_sphere-{row['strategy']}-s{s}")[1][[3, 6].index(
            int(row["iteration"]))] for s in (0, 1)]
        assert row["task"] == "one_sphere" and int(row["n_seeds"]) == 2
        assert float(row["rmse_mean"]) == pytest.approx((values[0] + values[1]) / 2, rel=1e-12)
        assert float(row["rmse_sem"]) == pytest.approx(abs(values[0] - values[1]) / 2, rel=1e-9)
    auc = read_csv(study_dir / "auc.csv")
    assert list(auc[0]) == list(aggregate.AUC_COLUMNS)
    assert [r["strategy"] for r in auc] == ["musel", "random"]
    for row in auc:
        areas = []
        for seed in (0, 1):
            _, rmse = metrics(study_dir / "runs" / f"one_sphere-{row['strategy']}-s{seed}")
            areas.append(3 * (rmse[0] + rmse[1]) / 2)  # trapezoid over iterations 3 and 6
        assert (int(row["n_seeds"]), int(row["iteration_first"]), int(row["iteration_last"])) == (2, 3, 6)
        assert float(row["auc_mean"]) == pytest.approx(np.mean(areas), rel=1e-12)
        assert float(row["auc_sem"]) == pytest.approx(np.std(areas, ddof=1) / math.sqrt(2), rel=1e-9)


def test_figures_and_their_csvs(tiny_study):
    study_dir, _ = tiny_study
    status, output = cli("figures", "--study-dir", study_dir)
    assert status == 0
    figures = study_dir / "figures"
    for stem in ("rmse_one_sphere_single", "rmse_one_sphere_ablations", "sampling_histogram_one_sphere",
                 "boundary_counts", "uncertainty_quality"):
        assert (figures / f"{stem}.png").stat().st_size > 1000 and (figures / f"{stem}.csv").exists()
    # The calibration figure's numbers are the seeds' mean of what each run's metrics.csv recorded.
    calibration = read_csv(figures / "uncertainty_quality.csv")
    row = next(r for r in calibration if r["strategy"] == "musel")
    recorded = [next(e for e in RunFolder(run.path).evaluations() if e.iteration == int(row["iteration"]))
                for run in tables.discover_runs(study_dir)[0] if run.strategy == "musel"]
    assert float(row["within_2_sigma_mean"]) == pytest.approx(np.mean([e.within_2_sigma for e in recorded]))
    assert "rmse_two_sphere skipped" in output and "lp_profiles_one_sphere skipped" in output
    assert "sigma, lp, md missing on one_sphere" in output

    single = read_csv(figures / "rmse_one_sphere_single.csv")
    assert {r["strategy"] for r in single} == {"random", "musel"}
    summary = {(r["strategy"], r["iteration"]): float(r["rmse_mean"]) for r in read_csv(study_dir / "summary.csv")}
    for row in single:
        assert float(row["rmse_mean_mm"]) == pytest.approx(1e3 * summary[row["strategy"], row["iteration"]])

    histogram = read_csv(figures / "sampling_histogram_one_sphere.csv")
    assert len(histogram) == 2 * 50 * 50
    for strategy in ("random", "musel"):
        assert sum(float(r["fraction"]) for r in histogram if r["strategy"] == strategy) == pytest.approx(1.0)
    runs = [r for r in tables.discover_runs(study_dir)[0] if r.strategy == "musel"]
    xy = np.concatenate([analysis.selected_positions(r)[1] for r in runs])
    assert len(xy) == 2 * 6  # iterations >= 1 only: the m_init random experience is left out
    bounds = WorldConfig().task_space().region.bounds
    cell = [r for r in histogram if r["strategy"] == "musel" and float(r["x_low"]) <= xy[0, 0] < float(r["x_high"])
            and float(r["y_low"]) <= xy[0, 1] < float(r["y_high"])]
    assert len(cell) == 1 and float(cell[0]["fraction"]) >= 1 / 12
    assert float(histogram[0]["x_low"]) == pytest.approx(bounds[0])

    boundary = read_csv(figures / "boundary_counts.csv")
    assert [(r["strategy"], r["iteration"]) for r in boundary] == [("musel", "6"), ("random", "6")]
    space = WorldConfig().task_space()
    for row in boundary:
        counts = [int(np.sum(analysis.boundary_distance(space, analysis.selected_positions(r)[1]) <= analysis.BOUNDARY_BAND_M))
                  for r in tables.discover_runs(study_dir)[0] if r.strategy == row["strategy"]]
        assert float(row["count_mean"]) == pytest.approx(np.mean(counts))
        assert 0 < float(row["uniform_expected"]) < 6


def test_a_study_with_a_peer_draws_the_boundary_counts_of_the_field(tiny_study, tmp_path):
    """With a peer's logged runs (here the tiny study's random runs, told they are iGS's), boundary_counts_field
    counts every strategy's selected positions in the band, and boundary_field_paired.csv compares each with MUSEL."""
    study_dir, _ = tiny_study
    shutil.copytree(study_dir / "runs", tmp_path / "runs")
    for config_file in (tmp_path / "runs").glob("one_sphere-random-s*/config.yaml"):
        config = yaml.safe_load(config_file.read_text())
        config["run"]["strategy"] = "igs"
        config_file.write_text(yaml.safe_dump(config))
    status, _ = cli("figures", "--study-dir", tmp_path)
    assert status == 0 and (tmp_path / "figures" / "boundary_counts_field.png").stat().st_size > 1000
    field = read_csv(tmp_path / "figures" / "boundary_counts_field.csv")
    assert sorted(r["strategy"] for r in field) == ["igs", "musel"]
    space = WorldConfig().task_space()
    for row in field:
        counts = [int(np.sum(analysis.boundary_distance(space, analysis.selected_positions(r)[1])
                             <= analysis.BOUNDARY_BAND_M))
                  for r in tables.discover_runs(tmp_path)[0] if r.strategy == row["strategy"]]
        assert float(row["count_mean"]) == pytest.approx(np.mean(counts))
    table_1 = read_csv(tmp_path / "figures" / "boundary_counts.csv")  # the same musel runs, through Table 1's figure
    assert [r for r in field if r["strategy"] == "musel"] == [r for r in table_1 if r["strategy"] == "musel"]
    paired = read_csv(tmp_path / "figures" / "boundary_field_paired.csv")
    assert [(r["a"], r["b"], r["n_seeds"]) for r in paired] == [("igs", "musel", "2")]


def test_every_strategy_is_drawn_in_a_colour_of_its_own():
    """The field's panels draw up to every strategy at once: a strategy without a colour would take one of
    matplotlib's cycle, which another already has."""
    colours = [figures.COLORS.get(s) for s in STRATEGIES]
    assert None not in colours and len(set(colours)) == len(STRATEGIES)


def test_boundary_distance_of_known_points():
    space = WorldConfig().task_space()
    x0, x1, y0, y1 = space.region.bounds
    diagonal = space.region.polygon[2:4].mean(axis=0)  # middle of the edge along the diagonal wall
    inward = np.array([-1.0, -1.0]) / math.sqrt(2)
    points = np.array([[x0, 0.0], [x0 + 0.05, 0.0], [0.5 * (x0 + x1), y0 + 0.01], [x0 + 0.03, y0 + 0.05],
                       diagonal, diagonal + 0.04 * inward, [x0 - 0.02, 0.0]])
    distance = analysis.boundary_distance(space, points)
    assert distance == pytest.approx([0.0, 0.05, 0.01, 0.03, 0.0, 0.04, 0.02])
    two = WorldConfig(task="two_sphere").task_space()
    cx, cy, radius = two.region.excluded_disks[0]
    assert analysis.boundary_distance(two, [[cx + radius + 0.02, cy]])[0] == pytest.approx(0.02)
    assert 0.5 < analysis.band_fraction(space, 0.06, samples=20_000) < 0.8
    assert analysis.boundary_checkpoints(3000) == [500, 1000, 1500, 2000, 2500, 3000]
    assert analysis.boundary_checkpoints(1200) == [500, 1000, 1200] and analysis.boundary_checkpoints(6) == [6]


def test_the_study_reports_the_running_groups_from_their_own_progress_lines(tmp_path):
    log = tmp_path / "group-0.log"
    log.write_text("musel-run: lockstep group of 2: iteration 100/300, 5.0 it/s (10.0 run-it/s), ETA 40 s\n"
                   "musel-run: lockstep group of 2: iteration 200/300, 5.0 it/s (10.0 run-it/s), ETA 20 s\n")
    assert groups.last_progress(log) == (200, 300) and groups.last_progress(tmp_path / "none.log") is None
    lines, finished = [], threading.Event()
    tracker = progress.Progress(planned=4, done=1, iterations=900, out=lines.append)
    threading.Timer(0.35, finished.set).start()
    tracker.report_every(0.1, finished, lambda: {0: (200, 300, 2), 1: (50, 300, 1)})
    assert lines and all(line.startswith("study: 1/4 runs done; group 0 at 200/300, group 1 at 50/300; ")
                         for line in lines)
    # The rate counts each running group's iterations times its runs: 2 x 200 + 1 x 50 = 450 run-iterations.
    rate = float(lines[-1].split("; ")[2].split()[0])
    assert 450 / rate == pytest.approx(tracker.elapsed(), abs=0.2)


def test_boundary_counts_are_compared_paired_by_seed():
    """Table 1's comparison: musel - md per seed at each checkpoint, against scipy's paired t-test directly."""
    from scipy import stats
    musel = {0: [10, 20], 1: [12, 25], 2: [9, 18], 3: [11, 21]}
    md = {0: [12, 22], 1: [15, 26], 2: [11, 22], 4: [30, 60]}  # seed 4 has no partner: left out
    rows = analysis.boundary_paired({("t", "musel"): ([500, 1000], musel), ("t", "md"): ([500, 1000], md)},
                                    pairs=[("musel", "md")])
    assert [(r["iteration"], r["n_seeds"]) for r in rows] == [(500, 3), (1000, 3)]
    assert rows[0]["mean_diff"] == pytest.approx(-7 / 3)
    assert rows[0]["ttest_p"] == pytest.approx(stats.ttest_rel([10, 12, 9], [12, 15, 11]).pvalue)
    assert rows[1]["ttest_p"] == pytest.approx(stats.ttest_rel([20, 25, 18], [22, 26, 22]).pvalue)


def test_rerun_skips_completed_runs_and_reruns_an_interrupted_one(tiny_study):
    study_dir, _ = tiny_study
    runs = study_dir / "runs"
    stamps = {name: (runs / name / "metrics.csv").stat().st_mtime_ns for name in RUN_IDS}
    status, output = cli("run", *TINY, "--study-dir", study_dir)
    assert status == 0
    assert "4 runs, 4 completed before, 0 to run" in output and "[" not in output
    assert stamps == {name: (runs / name / "metrics.csv").stat().st_mtime_ns for name in RUN_IDS}

    interrupted = "one_sphere-musel-s1"
    before = metrics(runs / interrupted)
    (runs / interrupted / "summary.yaml").unlink()
    status, output = cli("run", *TINY, "--study-dir", study_dir)
    assert status == 0
    assert "4 runs, 3 completed before, 1 to run" in output
    assert "1 ran, 3 skipped (completed before), 0 failed" in output
    assert [line.split()[1] for line in output.splitlines() if line.startswith("[")] == [interrupted]
    assert RunFolder(runs / interrupted).status() == "completed"
    assert sorted(p.name for p in runs.iterdir()) == sorted(RUN_IDS)  # the old folder was replaced, not renamed
    np.testing.assert_array_equal(metrics(runs / interrupted)[0], before[0])
    np.testing.assert_allclose(metrics(runs / interrupted)[1], before[1], rtol=1e-6)  # same seed, same run
    for name in set(RUN_IDS) - {interrupted}:
        assert (runs / name / "metrics.csv").stat().st_mtime_ns == stamps[name]


def test_a_completed_run_with_other_settings_is_refused(tiny_study):
    study_dir, _ = tiny_study
    status, _ = cli("run", *TINY[:TINY.index("--n-iter")], "--n-iter", "7", *TINY[TINY.index("--n-iter") + 2:],
                    "--study-dir", study_dir, "--dry-run")
    assert status == 2


def test_a_record_made_before_the_failure_settings_existed_counts_as_made_with_their_defaults(tiny_study, tmp_path):
    """field-one-sphere's records were made before settings, execution_retries, max_failure_share, unsettled and
    the stopping settings (holdout, stop_set, stop_rule, stop_window, stop_threshold) existed, when a run did what
    their defaults do: such a record is reused by a study that asks for the defaults and refused by one that asks
    for another value."""
    study_dir, _ = tiny_study
    old = tmp_path / RUN_IDS[0]
    shutil.copytree(study_dir / "runs" / RUN_IDS[0], old, ignore=shutil.ignore_patterns("*.mcap"))
    config = yaml.safe_load((old / "config.yaml").read_text())
    planned = from_dict(RunConfig, config["run"])
    for name in ("settings", "execution_retries", "max_failure_share", "unsettled", "holdout", "stop_set", "stop_rule",
                 "stop_window", "stop_threshold"):
        del config["run"][name]  # as a record made before they existed
    (old / "config.yaml").write_text(yaml.safe_dump(config))
    plan.check_finished(old, planned)
    with pytest.raises(StudyError, match=r"execution_retries=0 \(study: 1\)"):
        plan.check_finished(old, dataclasses.replace(planned, execution_retries=1))


def test_lp_profiles_from_the_lp_snapshots(tiny_study, monkeypatch):
    """Every strategy logs the selector's LP snapshots; the figure uses the lp runs, here the musel ones."""
    study_dir, _ = tiny_study
    monkeypatch.setattr(figures, "LP_PROFILE_STRATEGY", "musel")
    made = figures.make_figures(study_dir, out=lambda line: None)
    assert study_dir / "figures" / "lp_profiles_one_sphere.png" in made
    rows = read_csv(study_dir / "figures" / "lp_profiles_one_sphere.csv")
    assert {r["seed"] for r in rows} == {"0", "1"}
    for seed in (0, 1):
        snapshots = RunFolder(study_dir / "runs" / f"one_sphere-musel-s{seed}").messages(LEARNING_PROGRESS_TOPIC)
        assert [m.iteration for m in snapshots] == [1, 2, 3, 4, 5, 6]  # lp_log_every 1
        mine = [r for r in rows if r["seed"] == str(seed)]
        assert len(mine) == 2 * len(snapshots)
        for row in mine:
            msg = snapshots[int(row["iteration"]) - 1]
            region = analysis.LP_PROFILE_REGIONS[row["region"]]
            assert (int(row["alpha_bin"]), int(row["x_bin"]), int(row["y_bin"])) == region
            index = np.ravel_multi_index(region, tuple(msg.bins))
            assert float(row["learning_progress"]) == msg.learning_progress[index]


def test_presets_and_overrides():
    quick, paper = presets.get_preset("quick"), presets.get_preset("paper")
    assert len(paper.runs()) == 8 * 10 + 3 * 10 and paper.n_iter == 3000 and paper.grid == ()
    assert len(presets.get_preset("paper-full").runs()) == 2 * 8 * 10
    for task in ("one_sphere", "two_sphere"):
        for strategy in ("random", "md", "musel"):
            assert quick.plan[task][strategy] >= 5
    assert set(quick.plan["one_sphere"]) == set(PAPER_STRATEGIES)
    runs = quick.runs()
    grid_pushes = {"one_sphere": 9000, "two_sphere": 6900}
    assert estimate.estimate_study_s(groups.form_groups(runs, 10, 2), 2, grid_pushes) < 3600
    # Groups cost less per run than runs alone (the cost model measured by musel-study calibrate).
    assert estimate.estimate_study_s(groups.form_groups(paper.runs(), 10, 2), 2) < \
        estimate.estimate_study_s(groups.form_groups(paper.runs(), 1, 2), 2)
    small = presets.customize(quick, tasks=["two_sphere"], strategies=["md"], seeds=3, n_iter=10, grid=(2, 3, 3))
    assert [presets.run_id(c) for c in small.runs()] == ["two_sphere-md-s0", "two_sphere-md-s1", "two_sphere-md-s2"]
    assert small.runs()[0].grid == (2, 3, 3) and small.runs()[0].n_iter == 10
    spec = yaml.safe_load(groups.group_spec(small.runs()))
    assert [r["run_id"] for r in spec["runs"]] == ["two_sphere-md-s0", "two_sphere-md-s1", "two_sphere-md-s2"]
    assert spec["runs"][0]["run"]["grid"] == [2, 3, 3] and spec["runs"][0]["run"]["n_iter"] == 10
    assert [len(g) for g in groups.form_groups(paper.runs(), 10, workers=2)] == [10] * 8 + [8, 8, 7, 7]
    assert [len(g) for g in groups.form_groups(small.runs(), 10, workers=1)] == [3]
    with pytest.raises(StudyError, match="unknown preset"):
        presets.get_preset("slow")
    with pytest.raises(StudyError, match="unknown strategy"):
        presets.customize(quick, strategies=["best"])
    with pytest.raises(StudyError, match="eval_every"):
        presets.customize(quick, eval_every=0)


def test_bad_input_is_one_line_and_nonzero(tmp_path):
    for argv in (["run", "--preset", "fast"], ["aggregate", "--study-dir", tmp_path / "none"],
                 ["figures", "--study-dir", tmp_path], ["run", "--preset", "quick", "--strategies", "best"]):
        status, _ = cli(*argv)
        assert status == 2
    result = subprocess.run([str(VENV_BIN / "musel-study"), "run", "--preset", "fast"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.splitlines() == ["musel-study: error: unknown preset 'fast'; valid: quick, paper, paper-full, box, "
                                          "field-one-sphere, field-two-sphere, field-lp, field-box, field-batch"]


def test_the_field_presets_run_the_issues_legs_and_price_the_peers_selection():
    legs = {name: presets.get_preset(name) for name in
            ("field-one-sphere", "field-two-sphere", "field-lp", "field-box", "field-batch")}
    assert [len(p.runs()) for p in legs.values()] == [130, 130, 20, 90, 50]
    assert legs["field-one-sphere"].plan["one_sphere"] == {
        "random": 10, "md": 10, "musel": 20, "gsy": 10, "igs": 20, "lcmd": 10, "bait": 10, "maxdet": 10,
        "kmeanspp": 10, "ivr": 10, "epig": 10}  # MUSEL vs iGS on 20 seeds
    assert all(c.n_iter == 3000 and c.eval_every == 100 and c.k == 1 for c in legs["field-two-sphere"].runs())
    assert {(c.task, c.settings) for c in legs["field-lp"].runs()} == \
        {(t, ("lp_history=acquisition",)) for t in ("one_sphere", "two_sphere")}
    assert all(c.k == 10 and c.n_iter * c.k == 3000 for c in legs["field-batch"].runs())
    # LCMD's selection (0.35 s at n = 3000 on this machine) makes its runs the dearest of a leg.
    by_strategy = {c.strategy: c for c in legs["field-one-sphere"].runs() if c.seed == 0}
    lcmd, musel = (estimate.group_cost([by_strategy[s]]).alone_s for s in ("lcmd", "musel"))
    assert lcmd > musel + 300


def test_exported_records_aggregate_as_the_study_and_go_on_as_completed_runs(tiny_study, tmp_path):
    """A study of several sessions: the records (no logs) of one session's runs give the same aggregate as the
    runs, and copied into a new study folder they are runs that `run` does not run again."""
    study_dir, _ = tiny_study
    records = tmp_path / "records"
    status, output = cli("export", "--study-dir", study_dir, "--to", records)
    assert status == 0 and "the records of 4 completed runs" in output
    assert sorted(p.name for p in (records / "runs").iterdir()) == sorted(RUN_IDS)
    assert not any(p.suffix == ".mcap" for p in (records / "runs").rglob("*"))
    assert sum(p.stat().st_size for p in (records / "runs").rglob("*")) < 40_000 * len(RUN_IDS)
    assert yaml.safe_load((records / "study.yaml").read_text()) == yaml.safe_load((study_dir / "study.yaml").read_text())
    for name in ("summary.csv", "auc.csv", "paired.csv"):
        (study_dir / name).unlink(missing_ok=True)
    assert cli("aggregate", "--study-dir", study_dir)[0] == 0
    assert cli("aggregate", "--study-dir", records)[0] == 0
    for name in ("summary.csv", "auc.csv", "paired.csv"):
        assert (records / name).read_text() == (study_dir / name).read_text()
    status, output = cli("figures", "--study-dir", records)
    assert status == 0 and "4 runs are records without a log" in output
    assert (records / "figures" / "rmse_one_sphere_single.png").exists()
    assert "sampling_histogram_one_sphere skipped" in output

    going_on = tmp_path / "next-session"
    shutil.copytree(records / "runs", going_on / "runs")
    status, output = cli("run", *TINY, "--study-dir", going_on, "--dry-run")
    assert status == 0 and "4 runs, 4 completed before, 0 to run" in output


def test_a_study_of_your_own_task_runs_aggregates_and_draws_it_in_its_units(tmp_path):
    """examples/throw.py (metres and seconds): run folders named after the task, its RMSE normalised in the
    tables (the unit column says so), each effect's RMSE in its unit in effects.csv and its figure."""
    study_dir = tmp_path / "throw"
    status, output = cli("run", "--preset", "quick", "--tasks", f"{REPO / 'examples' / 'throw.py'}:TASK",
                         "--strategies", "random", "musel", "--seeds", "2", "--n-iter", "4", "--eval-every", "2",
                         "--workers", "1", "--no-progress", "--study-dir", study_dir)
    assert status == 0, output
    assert sorted(p.name for p in (study_dir / "runs").iterdir()) == [
        f"throw-{s}-s{seed}" for s in ("musel", "random") for seed in (0, 1)]
    assert cli("aggregate", "--study-dir", study_dir)[0] == 0
    summary = read_csv(study_dir / "summary.csv")
    assert {r["task"] for r in summary} == {"throw"} and {r["unit"] for r in summary} == {"normalised"}
    nrmse = [float(r["nrmse"]) for r in read_csv(study_dir / "runs" / "throw-musel-s0" / "metrics.csv")]
    musel = [float(r["rmse_mean"]) for r in summary if r["strategy"] == "musel"]
    other = [float(r["nrmse"]) for r in read_csv(study_dir / "runs" / "throw-musel-s1" / "metrics.csv")]
    assert musel == pytest.approx([(a + b) / 2 for a, b in zip(nrmse, other)], rel=1e-12)
    effects = read_csv(study_dir / "effects.csv")
    assert {(r["effect"], r["unit"]) for r in effects} == {("range", "m"), ("flight_time", "s"), ("drift", "m")}
    drift = [float(read_csv(study_dir / "runs" / f"throw-random-s{seed}" / "metrics.csv")[-1]["rmse_drift"])
             for seed in (0, 1)]
    assert float(next(r["rmse_mean"] for r in effects if (r["strategy"], r["effect"], r["iteration"]) == (
        "random", "drift", "4"))) == pytest.approx(sum(drift) / 2, rel=1e-12)
    assert "normalised RMSE-AUC [x iterations]" in (study_dir / "leaderboard.md").read_text()
    assert cli("figures", "--study-dir", study_dir)[0] == 0
    assert {"rmse_throw.png", "rmse_throw_effects.png"} <= {p.name for p in (study_dir / "figures").iterdir()}


@pytest.mark.parametrize("leg", ["field-one-sphere", "field-two-sphere", "field-box", "paper"])
def test_the_committed_records_count_as_runs_of_their_presets(leg):
    """A study extends a committed leg (more strategies, more seeds) only if its records count as the preset's
    runs: every record in results/studies/<leg>, whatever settings existed when it was made."""
    configs = {presets.run_id(c): c for c in presets.get_preset(leg).runs()}
    records = sorted((REPO / "results" / "studies" / leg / "runs").iterdir())
    assert records and {r.name for r in records} <= set(configs)
    for run_dir in records:
        plan.check_finished(run_dir, configs[run_dir.name])
