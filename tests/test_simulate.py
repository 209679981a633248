"""`robofmu simulate`, the native master, as a user meets it.

Its loop is checked elsewhere (bit for bit against the fmpy master and in every importer, in
tests/test_systems.py; with third-party FMUs in tests/test_third_party.py). Here: the summary
(tracking result, steps per second, allocations), the CSV and the plot, a run that fails
(component, call, time and the FMU's last log lines, a non-zero exit code, and what was computed
up to then still written), every kind of bad input named, designs applied or refused, and a
guarantee a --set of the gains or the model sets aside.
"""

import json
import subprocess
import zipfile

import numpy as np
import pytest
from matplotlib import image

from conftest import REPO_ROOT, rewritten, simulate
from robofmu_scripts import fmpy_master


@pytest.fixture(scope="module")
def puma(exported):
    return exported("puma560", "pose")


def run(robofmu, *args):
    return subprocess.run([str(robofmu), "simulate", *map(str, args)], capture_output=True, text=True)


def test_the_summary_reports_the_tracking_result(robofmu, puma):
    result = run(robofmu, puma.systems["System"])
    assert result.returncode == 0, result.stderr
    text = result.stdout
    assert "Gauss-Seidel master over Trajectory -> Rmrc -> PiDrive -> Manipulator" in text
    assert "task position error |x~|: final" in text and "m, max" in text
    assert "task orientation error: final" in text and "rad" in text
    assert "steps/s" in text and "inside the FMUs" in text and "0 heap allocations in the loop" in text


def test_the_json_summary_has_every_figure(robofmu, puma):
    summary, _ = simulate(robofmu, puma.systems["DrivenSystem"], "--stop", 2)
    assert summary["steps"] == 2000 and summary["points"] == 2001
    assert summary["order"] == ["Trajectory", "Rmrc", "DrivenManipulator"]
    assert summary["algebraic_loops"] == []
    assert summary["allocations_in_loop"] == 0
    assert summary["steps_per_second"] > 0 and 0 < summary["inside_fmus_share"] <= 1
    tracking = summary["tracking"]
    assert tracking["position_error"]["max"] < 1e-3 and tracking["orientation_error"]["max"] < 1e-3
    assert tracking["z"]["max"] > 0 and tracking["guarantee"] is None
    assert summary["failure"] is None


def test_csv_and_plot(robofmu, puma, tmp_path):
    csv, png = tmp_path / "run.csv", tmp_path / "run.png"
    result = run(robofmu, puma.systems["System"], "--stop", 1, "--csv", csv, "--plot", png, "--record-every", 5)
    assert result.returncode == 0, result.stderr
    header = csv.read_text().splitlines()[0].split(",")
    assert header[0] == "time" and "Rmrc.x_err[6]" in header and "PiDrive.xi[1]" in header
    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert table.shape == (201, len(header))
    np.testing.assert_allclose(table[:, 0], np.arange(201) * 5e-3, atol=1e-12)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    pixels = image.imread(png)[..., :3]
    assert pixels.shape[0] > 1000 and pixels.shape[1] > 1000
    assert len(np.unique(pixels.reshape(-1, 3), axis=0)) > 50


POSE_PANELS = ["task position error |x~|", "task orientation error |x~| (roll, pitch, yaw)", "task path (x, y)",
               "joint positions", "drive torques", "drive velocity error v~"]
PLANAR_GUARANTEED_PANELS = ["task position error |x~|", "task path (x, z)", "joint positions", "drive torques",
                            "|z| = |(x~, xi, v~)| against the guarantee"]


def overlap(a, b):
    """Whether the pixel rectangles (x0, y0, x1, y1), ends excluded, share a pixel."""
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def colored(pixels, area, color, rows=None):
    """How many pixels of `area` (or of its `rows`) have `color` (0-255 RGB)."""
    x0, y0, x1, y1 = area
    y0, y1 = rows if rows is not None else (y0, y1)
    patch = pixels[y0:y1, x0:x1]
    return int(np.sum(np.all(np.abs(patch - np.array(color) / 255) < 2 / 255, axis=-1)))


@pytest.mark.parametrize("case", ["puma560 pose", "cicese_2dof planar-xz with a guarantee", "panda pose"])
def test_the_plot_tells_the_truth(robofmu, exported, request, tmp_path, case):
    """The panels a run has data for, each with its lines; legends beside the charts, not on them; the torque
    axis scaled to the torques, every joint's limit drawn in its colour or named off scale."""
    robot, task = case.split()[:2]
    export = exported(robot, task)
    png = tmp_path / "run.png"
    if "guarantee" in case:
        design = request.getfixturevalue("cicese_design")
        summary, _ = simulate(robofmu, export.systems["DrivenSystem"], "--params", design, "--plot", png)
        assert summary["tracking"]["guarantee"] is not None
    else:
        summary, _ = simulate(robofmu, export.systems["System"], "--plot", png)
    figure, pixels = summary["plot"], image.imread(png)[..., :3]
    width, height = figure["size"]
    assert pixels.shape[:2] == (height, width)
    panels = {panel["title"]: panel for panel in figure["panels"]}
    assert list(panels) == (PLANAR_GUARANTEED_PANELS if "guarantee" in case else POSE_PANELS)
    areas = [panel["plot_area"] for panel in panels.values()]
    for panel in panels.values():
        assert sum(colored(pixels, panel["plot_area"], s["color"]) for s in panel["series"]) > 300, panel["title"]
        legend = panel["legend_box"]
        if legend is not None:
            assert 0 <= legend[0] < legend[2] <= width and 0 <= legend[1] < legend[3] <= height, panel["title"]
            assert not any(overlap(legend, area) for area in areas), panel["title"]
    torques = panels["drive torques"]
    (lo, hi), (data_lo, data_hi) = torques["y_range"], torques["data_range"]
    assert lo <= data_lo and data_hi <= hi and hi - lo <= 2.2 * (data_hi - data_lo), torques
    joints = len(torques["series"])
    limits = figure["torque_limits"]
    assert sorted(j for group in limits for j in group["joints"]) == list(range(1, joints + 1))
    drawn = [(group, sign) for group in limits for sign, side in ((1, "upper_drawn"), (-1, "lower_drawn"))
             if group[side]]
    assert len(torques["levels"]) == len(drawn)
    x0, y0, x1, y1 = torques["plot_area"]
    for group, sign in drawn:
        value = sign * group["value"]
        assert lo < value < hi
        row = round(y0 + (hi - value) / (hi - lo) * (y1 - y0))
        for j in group["joints"]:
            color = torques["series"][j - 1]["color"]
            assert colored(pixels, torques["plot_area"], color, rows=(row - 3, row + 4)) > 20, (value, j)
    if robot == "panda":
        # 87 N m at joints 1-4, 12 N m at 5-7: the torques reach 22 N m, so 87 is off scale.
        assert [(g["joints"], g["value"], g["upper_drawn"]) for g in limits] == [([1, 2, 3, 4], 87, False),
                                                                                 ([5, 6, 7], 12, True)]


def test_jacobi_reads_the_previous_step_and_still_tracks(robofmu, puma):
    gauss_seidel, _ = simulate(robofmu, puma.systems["System"], "--stop", 6)
    jacobi, _ = simulate(robofmu, puma.systems["System"], "--stop", 6, "--master", "jacobi")
    a, b = gauss_seidel["tracking"]["position_error"], jacobi["tracking"]["position_error"]
    assert a["final"] != b["final"], "one step of delay must change the loop"
    assert b["max_settled"] < 2.5e-3, b


def test_a_failed_step_stops_the_run_and_names_what_failed(robofmu, puma, tmp_path):
    """Drive gains far past the step limit: the Manipulator refuses the step whose state overflows."""
    csv, png = tmp_path / "run.csv", tmp_path / "run.png"
    settings = [arg for i in range(1, 7) for arg in ("--set", f"PiDrive.kp[{i}]=1e9")]
    result = run(robofmu, puma.systems["System"], "--stop", 2, "--csv", csv, "--plot", png, *settings)
    assert result.returncode == 1
    err = result.stderr
    assert "the run stopped: component 'Manipulator': fmi2DoStep at t = " in err, err
    assert "returned fmi2Error" in err and "its last log lines:" in err and "the motion diverged" in err, err
    rows = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    assert 1 <= len(rows) < 2001, "the points computed before the failure are written"
    assert np.all(np.isfinite(rows))
    assert png.is_file()


USAGE_ERROR = 2  # the exit code of input that must change, as clap's and export's


@pytest.mark.parametrize("arguments, message, code", [
    (["--set", "Nope.K[1]=1"], "there is no component 'Nope'; the components are Trajectory, Rmrc, PiDrive, Manipulator",
     USAGE_ERROR),
    (["--set", "PiDriv.kp[1]=1"], "there is no component 'PiDriv' (did you mean 'PiDrive'?)", USAGE_ERROR),
    (["--set", "Rmrc.K[9]=1"], "component 'Rmrc' has no variable 'K[9]'", USAGE_ERROR),
    (["--set", "PiDrive.kpp[1]=1"], "component 'PiDrive' has no variable 'kpp[1]' (did you mean 'kp[1]'?)",
     USAGE_ERROR),
    (["--set", "Rmrc.K[1]"], "expected COMPONENT.VARIABLE=VALUE", USAGE_ERROR),
    (["--set", "Rmrc.K[1]=fast"], "'fast' is not a finite number", USAGE_ERROR),
    (["--set", "Trajectory.shape=0.5"], "'Trajectory.shape' is Integer", USAGE_ERROR),
    (["--set", "Rmrc.K[1]=-1"], "component 'Rmrc': fmi2ExitInitializationMode failed: [ERROR] fmi2ExitInitializationMode: K[1] = -1 must be > 0", 1),
    (["--step", "0"], "the step 0 must be a finite number > 0", USAGE_ERROR),
    (["--stop=-1"], "the stop time -1 must be after the start time 0", USAGE_ERROR),
    (["--record-every", "0"], "--record-every must be at least 1", USAGE_ERROR),
    (["--master", "newton"], "invalid value 'newton' for '--master <MASTER>'", USAGE_ERROR),
])
def test_bad_input_is_named(robofmu, puma, arguments, message, code):
    result = run(robofmu, puma.systems["System"], *arguments)
    assert result.returncode == code, result.stderr
    assert message in result.stderr, result.stderr


def test_a_file_that_is_no_system_is_named(robofmu, puma, tmp_path):
    broken = tmp_path / "not.ssp"
    broken.write_text("hello")
    result = run(robofmu, broken)
    assert result.returncode == USAGE_ERROR and "not.ssp: not an .ssp (zip) archive" in result.stderr, result.stderr
    result = run(robofmu, tmp_path / "missing.ssp")
    assert result.returncode == 1 and "missing.ssp: cannot open" in result.stderr, result.stderr
    result = run(robofmu, puma["Manipulator"])
    assert result.returncode == USAGE_ERROR, result.stderr
    assert "puma560_Manipulator.fmu is an FMU; simulate runs an SSP system of FMUs: give the .ssp that " \
           "`robofmu export` wrote beside it (" in result.stderr, result.stderr
    assert str(puma.systems["System"]) in result.stderr and "or wrap the FMU in an .ssp" in result.stderr


def without_member(archive, target, member):
    with zipfile.ZipFile(archive) as source, zipfile.ZipFile(target, "w") as out:
        assert member in source.namelist(), f"{archive.name} has no {member}"
        for item in source.infolist():
            if item.filename != member:
                out.writestr(item, source.read(item))
    return target


@pytest.mark.parametrize("member, message", [
    ("resources/puma560_Manipulator.fmu",
     "component 'Manipulator' is resources/puma560_Manipulator.fmu, which the archive does not hold"),
    ("resources/PiDrive.ssv", "does not hold resources/PiDrive.ssv, the parameter file of component 'PiDrive'"),
])
def test_a_member_missing_from_the_ssp_is_named_inside_it(robofmu, puma, tmp_path, member, message):
    system = without_member(puma.systems["System"], tmp_path / "incomplete.ssp", member)
    result = run(robofmu, system)
    assert result.returncode == 1
    assert f"{system}: {message}" in result.stderr or f"{system} {message}" in result.stderr, result.stderr
    assert "robofmu-ssp" not in result.stderr, "the temporary folder is no name for the user"


def test_a_system_without_a_step_asks_for_one(robofmu, puma, tmp_path):
    """An SSD without the OSP step annotation (what other tools write): --step is needed."""

    def without_the_step(content):
        text = content.decode()
        start, end = text.index("<ssd:DefaultExperiment"), text.index("</ssd:DefaultExperiment>")
        return (text[:start] + '<ssd:DefaultExperiment startTime="0.0" stopTime="1.0" />'
                + text[end + len("</ssd:DefaultExperiment>"):]).encode()

    stripped = rewritten(puma.systems["System"], tmp_path / "plain.ssp", "SystemStructure.ssd", without_the_step)
    result = run(robofmu, stripped)
    assert result.returncode == USAGE_ERROR and "gives no step size" in result.stderr and "--step" in result.stderr
    summary, _ = simulate(robofmu, stripped, "--step", 1e-3)
    assert summary["steps"] == 1000


def test_a_design_is_applied_and_one_for_another_robot_refused(robofmu, puma, exported, tmp_path):
    design_path = tmp_path / "design.json"
    export_run = subprocess.run(
        [str(robofmu), "tune", "--robot", REPO_ROOT / "robots" / "ur5.urdf", "--task", "pose", "--trajectory",
         "shape=circle;x0=0.5446,0.1092,0.2353,2.9783,-0.0502,-1.8667;radius=0.05;period=4;axes=1,2", "--tube",
         "0.05", "--z0", "1e-3", "--q0=0,-1.2,1.6,-1.8,-1.5707963267948966,0.3", "--search", "--params-out",
         design_path], capture_output=True, text=True)
    assert export_run.returncode == 0, export_run.stderr
    refused = run(robofmu, puma.systems["System"], "--params", design_path)
    assert refused.returncode == 1
    assert "the design was made for robot 'ur5', but component 'Trajectory' has robot 'puma560'" in refused.stderr, (
        refused.stderr
    )
    ur5 = exported("ur5", "pose").systems["DrivenSystem"]
    summary, _ = simulate(robofmu, ur5, "--params", design_path, "--stop", 1)
    design = json.loads(design_path.read_text())
    assert summary["tracking"]["guarantee"]["sigma"] == design["guarantee"]["sigma"]
    assert summary["tracking"]["guarantee"]["sigma_holds"] is True


@pytest.fixture(scope="module")
def cicese_design(tune):
    """The planar arm's design of the gain search (tests/test_guarantee.py's cicese_search): its file."""
    _, path = tune("cicese_2dof", "planar-xz", "shape=circle;x0=-0.56,-0.28;radius=0.05;period=4;axes=1,2", 0.05,
                   0.005, [0.3, 1.6], ("--search",))
    return path


@pytest.mark.parametrize("field, value", [("tip", "link2"), ("task", "planar-xy"), ("urdf_sha256", "0" * 64),
                                          ("drives_sha256", "0" * 64)])
def test_a_design_for_another_tip_task_urdf_or_drive_trains_is_refused(robofmu, exported, cicese_design, tmp_path,
                                                                         field, value):
    design = tmp_path / "design.json"
    design.write_text(json.dumps(json.loads(cicese_design.read_text()) | {field: value}))
    result = run(robofmu, exported("cicese_2dof", "planar-xz").systems["DrivenSystem"], "--params", design)
    assert result.returncode == 1
    assert "the design was made for " in result.stderr and f"'{value}', but component" in result.stderr, result.stderr


@pytest.mark.parametrize("setting, set_aside", [
    ("Rmrc.K[2]=1", True), ("DrivenManipulator.kp[1]=5", True), ("DrivenManipulator.payload_mass=2", True),
    ("Trajectory.radius=0.04", True),
    ("DrivenManipulator.q0[1]=0.31", False), ("DrivenManipulator.xi0[2]=0", False),
    ("DrivenManipulator.max_step=1e-4", False),
])
def test_a_setting_of_the_gains_or_the_model_sets_the_guarantee_aside_and_one_of_the_start_state_does_not(
        robofmu, exported, cicese_design, setting, set_aside):
    system = exported("cicese_2dof", "planar-xz").systems["DrivenSystem"]
    summary, _ = simulate(robofmu, system, "--params", cicese_design, "--stop", 0.05, "--set", setting)
    assert summary["guarantee_set_aside"] is set_aside
    assert (summary["tracking"]["guarantee"] is None) is set_aside


def test_help_explains_the_options(robofmu):
    result = subprocess.run([str(robofmu), "simulate", "--help"], capture_output=True, text=True)
    assert result.returncode == 0
    for option in ("--stop", "--step", "--master", "--set", "--params", "--csv", "--plot", "--json",
                   "algebraic loop", "Gauss-Seidel"):
        assert option in result.stdout, option


def with_algebraic_loop(system, target):
    """The system rewired so that Rmrc reads PiDrive's v_err as its q: Rmrc.vd -> PiDrive.vd and
    PiDrive.v_err -> Rmrc.q, both direct feedthrough, close an algebraic loop. The miswired
    connections join rad/s to rad: suppressUnitConversion says that is meant."""
    from lxml import etree

    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}

    def rewired(content):
        root = etree.fromstring(content)
        drive = root.find("ssd:System/ssd:Elements/ssd:Component[@name='PiDrive']/ssd:Connectors", ns)
        for connection in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", ns):
            if connection.get("endElement") == "Rmrc" and connection.get("endConnector").startswith("q["):
                index = connection.get("endConnector")[2:-1]
                connection.set("startElement", "PiDrive")
                connection.set("startConnector", f"v_err[{index}]")
                connection.set("suppressUnitConversion", "true")
                connector = etree.SubElement(drive, f"{{{ns['ssd']}}}Connector", name=f"v_err[{index}]", kind="output")
                etree.SubElement(connector, f"{{{ns['ssc']}}}Real", unit="rad/s")
        return etree.tostring(root, xml_declaration=True, encoding="UTF-8")

    return rewritten(system, target, "SystemStructure.ssd", rewired)


def test_an_algebraic_loop_is_named_and_broken_the_same_way_by_both_masters(robofmu, exported, tmp_path):
    system = with_algebraic_loop(exported("cicese_2dof", "planar-xz").systems["System"], tmp_path / "loop.ssp")
    csv = tmp_path / "loop.csv"
    # The miswired loop runs away (the arm leaves its limits within 0.1 s, and the plant's
    # state stops being finite at about 0.44 s): 0.3 s is far enough to compare the masters.
    summary, process = simulate(robofmu, system, "--stop", 0.3, "--csv", csv)
    expected = ("algebraic loop Rmrc.vd[1] -> PiDrive.vd[1], PiDrive.v_err[1] -> Rmrc.q[1]: "
                "broken by a one-step delay on Rmrc -> PiDrive")
    assert summary["algebraic_loops"] == [expected]
    assert f"robofmu: warning: {expected}" in process.stderr
    assert summary["order"] == ["Trajectory", "PiDrive", "Rmrc", "Manipulator"]
    python = fmpy_master.run(system, stop=0.3)
    assert python.delayed == [("Rmrc", "PiDrive")]
    native = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
    for name in python.columns:
        np.testing.assert_array_equal(native[name], python.column(name), err_msg=name)
