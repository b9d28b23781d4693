"""A run records the code that made it (musel_ros.provenance): the commit of the git checkout the package runs
from and whether its tracked files differ from that commit; nothing of a checkout it is merely inside of."""
import subprocess

from musel_ros.provenance import code_record


def git(root, *args) -> str:
    identity = ["-c", "user.name=t", "-c", "user.email=t@t", "-c", "commit.gpgsign=false"]
    return subprocess.run(["git", "-C", str(root), *identity, *args], check=True, capture_output=True,
                          text=True).stdout.strip()


def test_a_checkout_gives_its_commit_and_whether_tracked_files_differ(tmp_path):
    git(tmp_path, "init", "-q")
    (tmp_path / "a.py").write_text("x = 1\n")
    git(tmp_path, "add", "a.py")
    git(tmp_path, "commit", "-q", "-m", "first")
    commit = git(tmp_path, "log", "-1", "--format=%H")
    (tmp_path / "untracked.txt").write_text("a run's output\n")
    assert code_record(tmp_path) | {"version": None} == {"version": None, "commit": commit, "modified": False}
    (tmp_path / "a.py").write_text("x = 2\n")
    assert code_record(tmp_path)["modified"] is True


def test_a_folder_inside_a_checkout_or_outside_any_has_no_commit(tmp_path):
    git(tmp_path, "init", "-q")
    (tmp_path / "venv" / "site-packages").mkdir(parents=True)
    assert code_record(tmp_path / "venv" / "site-packages")["commit"] is None
    assert code_record(tmp_path.parent)["commit"] is None
