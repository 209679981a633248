"""`robofmu export` names: the default name carries the task, a different export under the same name
is refused without --force (in either FMI version), --fmi chooses the versions written, --name must be
a C identifier, and a default tip that puts a gripper joint on the chain is reported with the flange
to choose instead."""

import subprocess

from conftest import ERD_ROBOTS_DIR, ROBOTS_DIR


def export(robofmu, out, *extra):
    return subprocess.run([str(robofmu), "export", "--robot", str(ROBOTS_DIR / "cicese_2dof.urdf"), "--out", str(out),
                           *extra], capture_output=True, text=True)


def test_the_task_is_in_the_default_name_and_another_export_is_not_overwritten(robofmu, tmp_path):
    first = export(robofmu, tmp_path, "--task", "planar-xz")
    assert first.returncode == 0, first.stderr
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "cicese_2dof_planar_xz_Rmrc.fmu" in names and "cicese_2dof_planar_xz_System.ssp" in names, names
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}

    again = export(robofmu, tmp_path, "--task", "planar-xz")
    assert again.returncode == 0, "the same export again overwrites itself: " + again.stderr

    other = export(robofmu, tmp_path, "--task", "planar-xz", "--q0", "0.2,-1.5")
    assert other.returncode == 1
    assert "cicese_2dof_planar_xz_Rmrc.fmu exists and holds another export" in other.stderr, other.stderr
    assert "--force" in other.stderr and "--name" in other.stderr, other.stderr
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before, "a refused export wrote something"

    forced = export(robofmu, tmp_path, "--task", "planar-xz", "--q0", "0.2,-1.5", "--force")
    assert forced.returncode == 0, forced.stderr
    assert (tmp_path / "cicese_2dof_planar_xz_Rmrc.fmu").read_bytes() != before["cicese_2dof_planar_xz_Rmrc.fmu"]


UNITS = ["Rmrc", "PiDrive", "Manipulator", "DrivenManipulator", "Trajectory"]
SYSTEMS = ["System", "DrivenSystem"]


def files_of(version, name="cicese_2dof_planar_xz"):
    suffix = {"2": "", "3": "_fmi3"}[version]
    return {f"{name}_{unit}{suffix}.fmu" for unit in UNITS} | {f"{name}_{system}{suffix}.ssp" for system in SYSTEMS}


def test_fmi_chooses_the_versions_written_side_by_side(robofmu, tmp_path):
    for fmi, versions in [("2", ["2"]), ("3", ["3"]), ("both", ["2", "3"]), (None, ["2", "3"])]:
        out = tmp_path / (fmi or "default")
        written = export(robofmu, out, "--task", "planar-xz", *(["--fmi", fmi] if fmi else []))
        assert written.returncode == 0, written.stderr
        expected = set().union(*(files_of(v) for v in versions))
        assert {p.name for p in out.iterdir()} == expected, fmi
    bad = export(robofmu, tmp_path / "bad", "--fmi", "4")
    assert bad.returncode == 2 and "'4'" in bad.stderr and "both" in bad.stderr, bad.stderr


def test_another_export_is_not_written_over_an_fmi3_unit(robofmu, tmp_path):
    assert export(robofmu, tmp_path, "--task", "planar-xz", "--fmi", "3").returncode == 0
    other = export(robofmu, tmp_path, "--task", "planar-xz", "--q0", "0.2,-1.5")
    assert other.returncode == 1
    assert "cicese_2dof_planar_xz_Rmrc_fmi3.fmu exists and holds another export" in other.stderr, other.stderr
    assert {p.name for p in tmp_path.iterdir()} == files_of("3"), "a refused export wrote something"


def test_a_name_that_is_no_c_identifier_is_refused_with_one_that_is(robofmu, tmp_path):
    refused = export(robofmu, tmp_path, "--task", "planar-xz", "--name", "my arm-2")
    assert refused.returncode == 2
    assert "--name 'my arm-2' is not a C identifier" in refused.stderr and "--name my_arm_2" in refused.stderr
    assert not list(tmp_path.iterdir())


def test_a_default_tip_past_the_gripper_joint_is_reported_with_the_flange(robofmu):
    z1 = ERD_ROBOTS_DIR / "z1_description" / "urdf" / "z1.urdf"
    default = subprocess.run([str(robofmu), "inspect", "--robot", str(z1)], capture_output=True, text=True)
    assert default.returncode == 0, default.stderr
    note = default.stderr
    assert "puts joint 'jointGripper', a gripper or finger joint" in note and "7-joint chain" in note, note
    assert "joint6 (link06) -> jointGripper (gripperMover)" in note and "give --tip link06" in note, note
    flange = subprocess.run([str(robofmu), "inspect", "--robot", str(z1), "--tip", "link06"], capture_output=True,
                            text=True)
    assert flange.returncode == 0 and "gripper or finger joint" not in flange.stderr, flange.stderr


def test_variable_descriptions_name_the_joint_or_task_coordinate_and_carry_units(robofmu, tmp_path):
    import zipfile
    from xml.etree import ElementTree

    done = subprocess.run([str(robofmu), "export", "--out", str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with zipfile.ZipFile(tmp_path / "puma560_Rmrc.fmu") as fmu:
        root = ElementTree.fromstring(fmu.read("modelDescription.xml"))
    variables = {v.get("name"): v for v in root.iter("ScalarVariable")}
    assert variables["q[3]"].get("description") == "joint position, joint_3"
    assert variables["x_err[4]"].get("description").endswith(", roll")
    assert variables["K[6]"].get("description").endswith(", yaw") and variables["K[6]"][0].get("unit") == "1/s"
    declared = {u.get("name") for u in root.iter("Unit")}
    assert {"rad", "m", "1/s"} <= declared, declared
