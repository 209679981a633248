"""scripts/sweep.py (robofmu_scripts.study): studies on Dask that lose nothing.

A worker killed in the middle of a study, and the study process itself killed, still end with
every run's row exactly once; a finished study computes nothing new; a diverged run is a row with
its reason; a study file that cannot run says what is wrong in it; a chunk run in one
`robofmu simulate --batch` process gives the rows a process per run gives, bit for bit. The planar
arm's exported System is the system.
"""

import os
import signal
import subprocess
import sys
import threading
import time

import pytest

from conftest import REPO_ROOT
from robofmu_scripts.study import Study, StudyError, done_keys, plot, read_results, run_study

distributed = pytest.importorskip("dask.distributed")

# gamma = 1000 is past the planar arm's co-simulation step limit at 1 ms: those runs diverge.
GRID_STUDY = """
system = "{system}"
stop = 1.0
settle = 0.5

[grid]
"PiDrive.gamma[*]" = [0.0, 10.0, 1000.0]
"Rmrc.K[*]" = [2.0, 5.0, 10.0, 20.0]
"""

RANDOM_STUDY = """
system = "{system}"
stop = 1.0

[random]
samples = {samples}
seed = 7
"Manipulator.payload_mass" = {{uniform = [0.0, 2.0]}}
"Manipulator.payload_com[3]" = {{normal = [0.05, 0.01]}}
"""


# A gain past the step limit diverges, a negative kp is refused at initialization, and the runs after
# either must not notice.
BOTH_WAYS_STUDY = """
system = "{system}"
stop = 0.5

[grid]
"PiDrive.kp[1]" = [-1.0, 600.0, 744.0]
"PiDrive.gamma[*]" = [0.0, 1000.0, 5.0]
"""


@pytest.fixture(scope="module")
def system(exported):
    return exported("cicese_2dof", "planar-xz").systems["System"]


def write_study(tmp_path, text, name="study.toml", **fields):
    path = tmp_path / name
    path.write_text(text.format(**fields))
    return path


def all_rows(out):
    """Every row of the results folder, keys counted."""
    results = read_results(out)
    return results, results["key"].value_counts()


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    with distributed.Client(cluster) as client:
        yield client
    cluster.close()


def test_a_killed_worker_loses_no_run_and_a_finished_study_computes_nothing(robofmu, system, client, tmp_path):
    study = Study(write_study(tmp_path, RANDOM_STUDY, system=system, samples=60), robofmu, tmp_path)
    out = tmp_path / "results"
    killed = []

    def kill_a_worker_once_parts_are_there():
        while len(list(out.glob("part-*.parquet"))) < 3:
            time.sleep(0.05)
        pids = client.run(os.getpid)
        address, pid = sorted(pids.items())[0]
        os.kill(pid, signal.SIGKILL)
        killed.append(address)

    killer = threading.Thread(target=kill_a_worker_once_parts_are_there, daemon=True)
    killer.start()
    computed, total = run_study(study, out, client, robofmu, chunk=2, progress=False)
    killer.join(timeout=60)
    assert killed, "the study finished before a worker could be killed"
    assert (computed, total) == (60, 60)
    results, counts = all_rows(out)
    expected = {key for key, _ in study.runs()}
    assert set(counts.index) == expected and counts.max() == 1, "a run lost or written twice"
    assert not results["diverged"].any(), results[results["diverged"]]["reason"].tolist()

    assert run_study(study, out, client, robofmu, chunk=2, progress=False) == (0, 60)
    assert len(read_results(out)) == 60


def test_a_killed_study_resumes_where_it_stopped(robofmu, system, tmp_path):
    study_file = write_study(tmp_path, RANDOM_STUDY, system=system, samples=40)
    out = tmp_path / "results"
    command = [sys.executable, str(REPO_ROOT / "scripts" / "sweep.py"), str(study_file), "--out", str(out),
               "--workers", "1", "--chunk", "2", "--robofmu", str(robofmu)]
    first = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    while len(list(out.glob("part-*.parquet"))) < 4 and time.monotonic() < deadline and first.poll() is None:
        time.sleep(0.05)
    os.killpg(first.pid, signal.SIGKILL)  # the study and its cluster, as a lost session would
    first.wait()
    before = len(done_keys(out))
    assert 0 < before < 40, f"{before} of 40 runs were in before the kill"

    second = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert second.returncode == 0, second.stderr
    assert "killing" not in second.stderr, f"the cluster's workers were killed at the end:\n{second.stderr}"
    assert f"{40 - before} runs computed, 40 in" in second.stdout, second.stdout
    _, counts = all_rows(out)
    assert len(counts) == 40 and counts.max() == 1


def test_a_diverged_run_is_a_row_with_its_reason_and_the_pictures_are_written(robofmu, system, client, tmp_path):
    study = Study(write_study(tmp_path, GRID_STUDY, system=system), robofmu, tmp_path)
    out = tmp_path / "results"
    assert run_study(study, out, client, robofmu, progress=False) == (12, 12)
    results = read_results(out)
    diverged = results[results["diverged"]]
    assert set(diverged["param:PiDrive.gamma[*]"]) == {1000.0} and len(diverged) == 4, results
    for reason in diverged["reason"]:
        assert reason.startswith("Manipulator fmi2DoStep at t = ") and "diverged" in reason, reason
    assert diverged["ultimate_position_error"].isna().all(), "a run that stopped early has no ultimate error"
    tracking = results[~results["diverged"]]
    assert (tracking["ultimate_position_error"] < 1e-3).all(), tracking
    # The error falls with K at every gamma that tracks.
    for _, runs in tracking.groupby("param:PiDrive.gamma[*]"):
        errors = runs.sort_values("param:Rmrc.K[*]")["ultimate_position_error"].to_numpy()
        assert (errors[1:] < errors[:-1]).all(), errors

    written = plot(results, study, tmp_path / "plots")
    assert [p.name for p in written] == ["gain_map.png"]
    assert written[0].stat().st_size > 10_000


@pytest.mark.parametrize("text, message", [
    ('system = "{system}"\nsteps = 3\n', "unknown key(s) steps"),
    ('system = "{system}"\n[grid]\n"Plant.kp[*]" = [1.0]\n', "no component 'Plant'"),
    ('system = "{system}"\n[grid]\n"PiDriv.kp[*]" = [1.0]\n', "no component 'PiDriv' (did you mean 'PiDrive'?)"),
    ('system = "{system}"\n[grid]\n"PiDrive.kpp[*]" = [1.0]\n', "PiDrive has no vector 'kpp' (did you mean 'kp'?)"),
    ('system = "{system}"\n[set]\n"PiDrive.gama[1]" = 1.0\n', "no variable 'gama[1]' (did you mean 'gamma[1]'"),
    ('system = "{system}"\n[grid]\n"PiDrive.kq[*]" = [1.0]\n', "PiDrive has no vector 'kq'"),
    ('system = "{system}"\n[grid]\n"PiDrive.kp[7]" = [1.0]\n', "PiDrive has no variable 'kp[7]' (it has kp[1], kp[2]"),
    ('system = "{system}"\n[random]\nsamples = 3\n"Rmrc.K[1]" = {{beta = [1.0, 2.0]}}\n', "must be one of"),
    ('system = "{system}"\nmaster = "newton"\n', "master 'newton'"),
    ('system = "missing.ssp"\n', "does not exist"),
    ('system = "{system}"\ncertificate = ["--K", "5"]\n[grid]\n"Rmrc.K[*]" = [1.0]\n', "a grid over one gamma"),
])
def test_a_study_that_cannot_run_says_what_is_wrong(robofmu, system, tmp_path, text, message):
    with pytest.raises(StudyError, match=None) as error:
        Study(write_study(tmp_path, text, system=system), robofmu, tmp_path)
    assert message in str(error.value), str(error.value)


def test_a_misspelt_study_file_is_named_with_the_closest_ones(robofmu):
    study = REPO_ROOT / "studies" / "cicese_gain_mapp.toml"
    result = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "sweep.py"), str(study)],
                            capture_output=True, text=True)
    assert result.returncode == 2, result
    assert f"{study} does not exist (did you mean {REPO_ROOT / 'studies' / 'cicese_gain_map.toml'}" in result.stderr, result.stderr


def test_a_batch_process_per_chunk_gives_the_rows_of_a_process_per_run(robofmu, system, client, tmp_path):
    study = Study(write_study(tmp_path, BOTH_WAYS_STUDY, system=system), robofmu, tmp_path)
    rows = {}
    for batch in (True, False):
        out = tmp_path / f"batch-{batch}"
        assert run_study(study, out, client, robofmu, chunk=9, progress=False, batch=batch) == (9, 9)
        rows[batch] = read_results(out).drop(columns="run_seconds").sort_values("key").reset_index(drop=True)
    assert rows[True].equals(rows[False]), rows[True].compare(rows[False])
    reasons = rows[True]["reason"].dropna().tolist()
    assert sum("kp[1] = -1" in r for r in reasons) == 3, reasons
    assert sum(r.startswith("Manipulator fmi2DoStep") for r in reasons) == 2, reasons
