"""`robofmu simulate --batch`: one process runs many lines of one system and gives, line by line, the
summaries separate `robofmu simulate --json` processes give (all but the wall-clock figures), with
each line's key; a line that cannot run is a line with its key and the error, and the runs after it
do not notice; and the process's memory stays flat over 10^5 runs.
"""

import json
import os
import subprocess
import sys

import pytest
from robofmu_scripts.study import batch_process, run_batch

# The wall-clock figures, which differ from run to run.
TIMING = {"wall_seconds", "steps_per_second", "inside_fmus_share"}

LINES = [
    {"key": "default", "stop": 0.5},
    {"key": "gamma", "set": {"PiDrive.gamma[1]": 40, "PiDrive.limit_torque": True}, "stop": 0.5},
    {"key": "refused", "set": {"PiDrive.kp[1]": -1.0}, "stop": 0.5},
    {"key": "wildcard", "set": {"PiDrive.gamma[*]": 1000}, "stop": 0.5},
    {"key": 7, "set": ["Rmrc.K[1]=5"], "stop": 0.5, "master": "jacobi", "settle": 0.25},
    {"key": "again", "stop": 0.5},
]


@pytest.fixture(scope="module")
def system(exported):
    return exported("cicese_2dof", "planar-xz").systems["System"]


def separately(robofmu, system, line):
    """What one `robofmu simulate --json` process gives for `line`: its summary, or its error."""
    command = [str(robofmu), "simulate", str(system), "--json", "--master", line.get("master", "gauss-seidel")]
    for name in ("stop", "settle"):
        if name in line:
            command += [f"--{name}", str(line[name])]
    settings = line.get("set", [])
    if isinstance(settings, dict):
        settings = [f"{name}={json.dumps(value)}" for name, value in settings.items()]
    for setting in settings:
        command += ["--set", setting]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.stdout.strip():
        return json.loads(result.stdout)
    return {"error": result.stderr.strip().splitlines()[-1].removeprefix("robofmu: error: ")}


def without_timing(summary):
    return {name: value for name, value in summary.items() if name not in TIMING}


def test_a_batch_gives_what_a_process_per_run_gives(robofmu, system, tmp_path):
    # "PiDrive.gamma[*]" is a study's wildcard, not a variable: that line is refused by name.
    runs = tmp_path / "runs.jsonl"
    runs.write_text("".join(json.dumps(line) + "\n" for line in LINES) + "\nnot json\n")
    batch = subprocess.run([str(robofmu), "simulate", str(system), "--batch", str(runs)], capture_output=True,
                           text=True)
    assert batch.returncode == 0, batch.stderr
    answers = [json.loads(line) for line in batch.stdout.splitlines()]
    assert len(answers) == len(LINES) + 1
    for line, answer in zip(LINES, answers):
        assert answer.pop("key") == line["key"]
        expected = separately(robofmu, system, line)
        if "error" in expected:
            assert answer == expected, line
        else:
            assert without_timing(answer) == without_timing(expected), line
    assert "kp[1] = -1" in answers[2]["error"]
    assert "unknown variable" in answers[3]["error"] or "no variable" in answers[3]["error"], answers[3]
    assert answers[-1] == {"error": "line 8: not JSON: expected ident at line 1 column 2"}


def test_a_line_longer_than_a_mebibyte_is_refused_by_its_number(robofmu, system, tmp_path):
    # The runs before it are answered; the line is read only up to its limit, so a stream
    # without line breaks (/dev/zero) ends at once too.
    runs = tmp_path / "runs.jsonl"
    runs.write_text(json.dumps({"key": "first", "stop": 0.01}) + "\n" + "x" * (2 << 20) + "\n{}\n")
    batch = subprocess.run([str(robofmu), "simulate", str(system), "--batch", str(runs)], capture_output=True,
                           text=True, timeout=60)
    assert batch.returncode == 1, batch.stderr
    assert [json.loads(line)["key"] for line in batch.stdout.splitlines()] == ["first"]
    assert "line 2 is longer than 1048576 bytes" in batch.stderr, batch.stderr
    with open("/dev/zero", "rb") as zeros:
        endless = subprocess.run([str(robofmu), "simulate", str(system), "--batch", "-"], stdin=zeros,
                                 capture_output=True, text=True, timeout=60)
    assert endless.returncode == 1 and "line 1 is longer than 1048576 bytes" in endless.stderr, endless.stderr


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmRSS:"))


def test_memory_stays_flat_over_a_hundred_thousand_runs(robofmu, system):
    process = subprocess.Popen([str(robofmu), "simulate", str(system), "--batch", "-", "--stop", "0.001"],
                               stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
    rss = {}
    for k in range(100_000):
        process.stdin.write(f'{{"key": {k}, "set": {{"Manipulator.payload_mass": {k % 7 * 0.1}}}}}\n')
        process.stdin.flush()
        answer = json.loads(process.stdout.readline())
        assert answer["key"] == k and answer["failure"] is None, answer
        if k + 1 in (10_000, 100_000):
            rss[k + 1] = rss_kib(process.pid)
    process.stdin.close()
    assert process.wait() == 0
    assert rss[100_000] - rss[10_000] < 1024, f"the resident set grew from {rss[10_000]} to {rss[100_000]} KiB"


def test_concurrent_processes_unpack_a_system_once_and_share_it(robofmu, system, tmp_path):
    # Eight processes start at once on a cold cache: each either renames its own copy into place
    # or finds another's; every one gives the same run, and one entry per archive remains
    # (the .ssp and its four FMUs), with no private folder left behind.
    cache = tmp_path / "cache"
    command = [str(robofmu), "simulate", str(system), "--json", "--stop", "0.2"]
    processes = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  env={**os.environ, "ROBOFMU_CACHE": str(cache)}) for _ in range(8)]
    outputs = [process.communicate() for process in processes]
    assert all(process.returncode == 0 for process in processes), outputs
    summaries = [without_timing(json.loads(stdout)) for stdout, _ in outputs]
    assert all(summary == summaries[0] for summary in summaries)
    assert sorted(p.name.startswith("v1-") for p in cache.iterdir()) == [True] * 5, list(cache.iterdir())
    uncached = subprocess.run(command, capture_output=True, text=True, env={**os.environ, "ROBOFMU_CACHE": "off"})
    assert without_timing(json.loads(uncached.stdout)) == summaries[0]


def test_a_worker_keeps_its_batch_process_and_replaces_one_that_ended(robofmu, system, tmp_path):
    runs = [(f"run{k}", {"Manipulator.payload_mass": 0.1 * k},
             ["--set", f"Manipulator.payload_mass={0.1 * k}"]) for k in range(4)]
    base = ["--stop", "0.1", "--json"]
    first = run_batch(str(robofmu), str(system), base, runs[:2])
    process = batch_process(str(robofmu), str(system), base)
    second = run_batch(str(robofmu), str(system), base, runs[2:])
    assert batch_process(str(robofmu), str(system), base) is process, "a second chunk starts no process"
    assert [row["key"] for row in first + second] == [key for key, _, _ in runs]
    assert all(row["reason"] is None for row in first + second), first + second
    process.process.kill()
    process.process.wait()
    again = run_batch(str(robofmu), str(system), base, runs[:2])
    assert [row["reason"] for row in again] == [None, None]
    assert [row["ultimate_position_error"] for row in again] == [row["ultimate_position_error"] for row in first]


def test_a_batch_process_that_dies_mid_chunk_costs_only_the_run_it_was_on(tmp_path):
    # A stand-in for a batch process whose third-party FMU crashes on its second run of a process.
    dies = tmp_path / "robofmu"
    dies.write_text(f"""#!{sys.executable}
import json, sys
for k, line in enumerate(sys.stdin):
    if k == 1:
        sys.exit("robofmu: error: component 'Plant' crashed")
    print(json.dumps({{"key": json.loads(line)["key"], "failure": None}}), flush=True)
""")
    dies.chmod(0o755)
    runs = [(f"run{k}", {}, []) for k in range(5)]
    rows = run_batch(str(dies), "system.ssp", [], runs)
    assert [row["key"] for row in rows] == [key for key, _, _ in runs]
    reasons = [row["reason"] for row in rows]
    assert reasons[0] is None and reasons[2] is None and reasons[4] is None, reasons
    assert reasons[1] == reasons[3] == "robofmu simulate --batch exited 1: component 'Plant' crashed", reasons
