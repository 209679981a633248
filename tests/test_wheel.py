"""The Python package as a user gets it: the wheel of scripts/build-wheel, installed with pip into a
fresh venv (numpy and pandas from PyPI), runs the README's Python example; its export, simulate
and inspect give what the wheel's own `robofmu` program gives, to the last bit; the program runs
from the venv's bin. Skipped until the wheel is built (it takes long: see the skip message)."""

import json
import re
import subprocess
import venv
import zipfile
from pathlib import Path

import numpy as np
import pytest

# This checkout's wheel (the tests may run from another checkout's .venv).
ROOT = Path(__file__).resolve().parents[1]
WHEELS = sorted((ROOT / "target" / "wheels").glob("robofmu-*.whl"))
# A state away from the PUMA's singularities.
Q = [0.1, -0.6, 0.7, 0.2, -0.4, 0.3]

pytestmark = pytest.mark.skipif(
    len(WHEELS) != 1,
    reason="no single wheel in target/wheels: build it with scripts/build-wheel (about 20 minutes from "
    "nothing on 2 cores, 2 to 3 after a change of the library), then this file installs and checks it")


def run(args, **options):
    result = subprocess.run([str(a) for a in args], capture_output=True, text=True, **options)
    assert result.returncode == 0, f"`{' '.join(map(str, args))}` exited {result.returncode}:\n{result.stderr[-3000:]}"
    return result


@pytest.fixture(scope="module")
def user(tmp_path_factory):
    """(the fresh venv's bin folder, a folder to work in, the environment) with the wheel installed."""
    home = tmp_path_factory.mktemp("wheel_user")
    venv.create(home / "venv", with_pip=True)
    bin_folder = home / "venv" / "bin"
    run([bin_folder / "python", "-m", "pip", "install", "--disable-pip-version-check", "-q", WHEELS[0]])
    work = home / "work"
    work.mkdir()
    # The FMUs' unpacked copies in a cache of this test's own.
    environment = {"PATH": f"{bin_folder}:/usr/bin:/bin", "ROBOFMU_CACHE": str(home / "cache")}
    return bin_folder, work, environment


def python(user, code):
    bin_folder, work, environment = user
    return run([bin_folder / "python", "-c", code], cwd=work, env=environment)


def test_the_program_runs_from_the_venvs_bin(user):
    bin_folder, work, environment = user
    help_text = run([bin_folder / "robofmu", "--help"], cwd=work, env=environment).stdout
    assert "export" in help_text and "simulate" in help_text, help_text


def test_the_readme_example_runs(user):
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Python"):]
    example = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    python(user, example)


def test_simulate_records_what_the_program_writes_to_the_last_bit(user):
    bin_folder, work, environment = user
    python(user, """
import numpy as np, robofmu
paths = robofmu.export(out="same")
data, summary = robofmu.simulate(paths["puma560_System"])
assert summary["failure"] is None and summary["points"] == len(data), summary
np.save("python_run.npy", data.to_numpy())
open("python_columns.txt", "w").write(",".join(data.columns))
""")
    run([bin_folder / "robofmu", "simulate", "same/puma560_System.ssp", "--csv", "cli_run.csv"], cwd=work,
        env=environment)
    header, *rows = (work / "cli_run.csv").read_text().splitlines()
    assert (work / "python_columns.txt").read_text() == header
    # float() reads the CSV's shortest round-trip digits back to the very double written.
    cli = np.array([[float(v) for v in row.split(",")] for row in rows])
    ours = np.load(work / "python_run.npy")
    assert ours.shape == cli.shape and ours.shape[0] > 1000, (ours.shape, cli.shape)
    q = [k for k, name in enumerate(header.split(",")) if re.fullmatch(r"Manipulator\.q\[\d\]", name)]
    assert len(q) == 6
    assert np.array_equal(ours[-1, q], cli[-1, q]), (ours[-1, q], cli[-1, q])
    assert np.array_equal(ours, cli), "the run differs from the program's beyond the last q"


def test_inspect_gives_the_programs_json_as_arrays(user):
    bin_folder, work, environment = user
    python(user, f"""
import numpy as np, robofmu
model = robofmu.inspect(None, {Q!r}, qd=[0.5] * 6)
np.savez("inspect.npz", **{{k: v for k, v in model.items() if isinstance(v, np.ndarray)}})
""")
    printed = run([bin_folder / "robofmu", "inspect", "--q", ",".join(map(repr, Q)), "--qd", ",".join(["0.5"] * 6)],
                  cwd=work, env=environment).stdout
    expected = json.loads(printed)
    ours = np.load(work / "inspect.npz")
    names = {"armature", "friction", "M", "C", "g", "rnea", "aba", "tip_pose", "J", "x", "J_task", "Jdot_qd"}
    assert set(ours.files) == names
    for name in names:
        assert np.array_equal(ours[name], np.array(expected[name])), name


def test_bad_input_is_a_value_error_naming_what_would_be_right(user):
    result = python(user, """
import robofmu
try:
    robofmu.inspect(None, [0.1, 0.2])
except ValueError as e:
    print(e)
""")
    assert "2" in result.stdout and "6" in result.stdout, result.stdout


def test_the_fmus_carry_the_packages_library_which_does_not_need_python(user):
    bin_folder, work, _ = user
    python(user, 'import robofmu; robofmu.export(out="carried", fmi="2")')
    site = next((bin_folder.parent / "lib").glob("python3*/site-packages/robofmu"))
    library = (site / "bin" / "librobofmu.so").read_bytes()
    with zipfile.ZipFile(work / "carried" / "puma560_Rmrc.fmu") as fmu:
        assert fmu.read("binaries/linux64/puma560_Rmrc.so") == library
    # Importers that are not Python load it.
    assert b"libpython" not in library and b"PyInit" not in library
