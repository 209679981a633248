"""scripts/cosim.py and robofmu_scripts.fmpy_master, the fmpy cross-check of `robofmu simulate`.

Its loop is checked against robofmu simulate bit for bit in tests/test_systems.py (with an
algebraic loop in tests/test_simulate.py, with third-party FMUs in tests/test_third_party.py);
here: its command line (the CSV; a run that diverges stops with the component, the call and the
time and still writes what it computed) and its settings.
"""

import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO_ROOT
from robofmu_scripts import fmpy_master


@pytest.fixture(scope="module")
def system(exported):
    return exported("cicese_2dof", "planar-xz").systems["System"]


def cosim(*args):
    return subprocess.run([sys.executable, REPO_ROOT / "scripts" / "cosim.py", *map(str, args)], capture_output=True,
                          text=True)


def test_the_csv_holds_every_output_and_the_closed_loop_signals(system, tmp_path):
    csv_path = tmp_path / "run.csv"
    done = cosim(system, "--stop", 0.5, "--csv", csv_path)
    assert done.returncode == 0, done.stderr
    assert "gauss-seidel over Trajectory -> Rmrc -> PiDrive -> Manipulator, 500 steps recorded" in done.stdout
    header = csv_path.read_text().splitlines()[0].split(",")
    assert header[0] == "time"
    for column in ("Rmrc.x_err[1]", "Rmrc.vd[2]", "PiDrive.tau[1]", "Manipulator.q[2]", "PiDrive.xi[1]"):
        assert column in header, f"{column} is not among {header}"
    table = np.loadtxt(csv_path, delimiter=",", skiprows=1)
    assert table.shape == (501, len(header))
    assert np.all(np.isfinite(table))
    np.testing.assert_allclose(table[:, 0], np.arange(501) * 1e-3, atol=1e-12)


def test_a_diverging_run_stops_with_the_call_and_still_writes(system, tmp_path):
    """Drive gains far past the step limit: the Manipulator refuses the step that overflows."""
    csv_path = tmp_path / "run.csv"
    done = cosim(system, "--stop", 2, "--csv", csv_path, "--set", "PiDrive.kp[1]=1e6", "--set", "PiDrive.kp[2]=1e6")
    assert done.returncode == 1
    assert "component 'Manipulator': fmi2DoStep at t = " in done.stderr, done.stderr
    assert "its last log lines:" in done.stderr and "the motion diverged" in done.stderr, done.stderr
    rows = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
    assert 1 <= len(rows) < 2001, "the points up to the failure are written"


@pytest.mark.parametrize("setting, message", [
    ("Rmrc.K[1]", "expected COMPONENT.VARIABLE=VALUE"),
    ("Rmrc.K[1]=fast", "'fast' is not a number or true/false"),
])
def test_a_bad_setting_is_an_argument_error(system, setting, message):
    done = cosim(system, "--set", setting)
    assert done.returncode == 2 and message in done.stderr, done.stderr


def test_settings_change_values_by_component_and_name(system):
    result = fmpy_master.run(system, stop=0.2, settings={"Rmrc.K[1]": 3.0, "Trajectory.radius": 0.02})
    assert result.failure is None
    plain = fmpy_master.run(system, stop=0.2)
    assert not np.array_equal(result.column("Rmrc.vd[1]"), plain.column("Rmrc.vd[1]"))
    with pytest.raises(ValueError, match="there is no component 'Nope'"):
        fmpy_master.run(system, stop=0.1, settings={"Nope.K[1]": 1})
    with pytest.raises(ValueError, match="component 'Rmrc' has no variable 'K\\[9\\]'"):
        fmpy_master.run(system, stop=0.1, settings={"Rmrc.K[9]": 1})
