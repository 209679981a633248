"""SSP systems written by other tools' conventions, in `robofmu simulate` and in libcosim.

robofmu writes one .ssv per component; other tools give values inline in the SSD
(`<ssd:ParameterValues>`, as libcosim and FMPy read them) and rename and rescale a parameter
file's values through a parameter mapping (`.ssm` or inline `<ssd:ParameterMapping>`, SSP 1.0
section 5.3; FMPy's `read_ssm` reads them), in units of their own (`<ssc:Unit>` with a
BaseUnit factor). The hand-written system here is the planar arm's exported System with:

- Rmrc's task gain inline (changed), under the binding's prefix "task." and renamed back to
  the FMU's K[i] by an inline mapping;
- PiDrive's values from an .ssv of other names (Kp_i, Ki_i, Xi0_i) mapped by an .ssm:
  ki given in kN.m/rad (a unit the .ssv defines, converted to the FMU's N.m/rad), xi0 given in
  mrad through a LinearTransformation (factor 1e-3, unit conversion suppressed), kp raised;
- units declared in the SSD and the .ssv.

Oracles: the same values given the original way (one .ssv per component, the FMUs' names, in
the FMUs' units, computed by the same IEEE operations) run bit for bit the same in `simulate`;
libcosim, whose Jacobi-style stepping `simulate --master jacobi` reproduces exactly, runs the
inline values to the same joint positions (tests/test_third_party.py's tolerance, 1e-9 rad).
libcosim (libcosimpy 0.0.6) reads no parameter mapping (it warns "No such variable" and skips
the .ssv's names), so it gets PiDrive's values from the resolved .ssv.
"""

import subprocess
import zipfile

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd, read_ssm
from lxml import etree

from conftest import simulate
from test_third_party import LIBCOSIM_SAMPLE_STEPS, NS, SSC, SSD, SSV, STOP, TOLERANCE, component_element, component_parameters, \
    libcosim_joint_positions, read_system, xml_bytes

SSM = "http://ssp-standard.org/SSP1/SystemStructureParameterMapping"
N = 2  # the planar arm's joints
KILO = 1000.0  # kN.m/rad in N.m/rad
MILLI = 1e-3  # mrad in rad
TASK_GAIN_SCALE = 0.8
KP_SCALE = 1.25


@pytest.fixture(scope="module")
def original(exported):
    return exported("cicese_2dof", "planar-xz").systems["System"]


def unit_element(parent, name, factor=None, **exponents):
    unit = etree.SubElement(parent, f"{{{SSC}}}Unit", name=name)
    base = etree.SubElement(unit, f"{{{SSC}}}BaseUnit", {k: str(v) for k, v in exponents.items()})
    if factor is not None:
        base.set("factor", repr(factor))
    return unit


def drive_values(original, kp_scale):
    """PiDrive's values as given by the other tool (its names and units), and as the FMU takes them."""
    drive = component_parameters(original, "PiDrive")
    given, resolved = {}, dict(drive)
    for i in range(1, N + 1):
        kp = drive[f"kp[{i}]"] * kp_scale
        ki = drive[f"ki[{i}]"] / KILO
        xi0 = drive[f"xi0[{i}]"] / MILLI
        given |= {f"Kp_{i}": (kp, "N.m.s/rad"), f"Ki_{i}": (ki, "kN.m/rad"), f"Xi0_{i}": (xi0, "mrad")}
        # What the master computes: the unit conversion factor kN.m/rad -> N.m/rad is 1000 / 1, its
        # offset (0 - 0) / 1; the transformation factor * value + offset.
        resolved |= {f"kp[{i}]": kp, f"ki[{i}]": ki * (KILO / 1.0) + 0.0, f"xi0[{i}]": MILLI * xi0 + 0.0}
    return given, resolved


def parameter_set(name, values, units=()):
    """An <ssv:ParameterSet>: values {name: bool, float or (float, unit)}, units [(name, factor, exponents)]."""
    root = etree.Element(f"{{{SSV}}}ParameterSet", nsmap={"ssv": SSV, "ssc": SSC}, version="1.0", name=name)
    parameters = etree.SubElement(root, f"{{{SSV}}}Parameters")
    for parameter, value in values.items():
        element = etree.SubElement(parameters, f"{{{SSV}}}Parameter", name=parameter)
        if isinstance(value, bool):
            etree.SubElement(element, f"{{{SSV}}}Boolean", value="true" if value else "false")
        elif isinstance(value, tuple):
            etree.SubElement(element, f"{{{SSV}}}Real", value=repr(value[0]), unit=value[1])
        else:
            etree.SubElement(element, f"{{{SSV}}}Real", value=repr(value))
    if units:
        definitions = etree.SubElement(root, f"{{{SSV}}}Units")
        for unit, factor, exponents in units:
            unit_element(definitions, unit, factor, **exponents)
    return root


def drive_ssv(given, passed_through):
    return parameter_set("drive", given | passed_through, [
        ("N.m.s/rad", None, dict(kg=1, m=2, s=-1, rad=-1)),
        ("kN.m/rad", KILO, dict(kg=1, m=2, s=-2, rad=-1)),
        ("mrad", MILLI, dict(rad=1)),
    ])


def drive_ssm():
    root = etree.Element(f"{{{SSM}}}ParameterMapping", nsmap={"ssm": SSM, "ssc": SSC}, version="1.0")
    for i in range(1, N + 1):
        etree.SubElement(root, f"{{{SSM}}}MappingEntry", source=f"Kp_{i}", target=f"kp[{i}]")
        etree.SubElement(root, f"{{{SSM}}}MappingEntry", source=f"Ki_{i}", target=f"ki[{i}]")
        entry = etree.SubElement(root, f"{{{SSM}}}MappingEntry", source=f"Xi0_{i}", target=f"xi0[{i}]",
                                 suppressUnitConversion="true")
        etree.SubElement(entry, f"{{{SSC}}}LinearTransformation", factor=repr(MILLI), offset="0.0")
    return root


def task_gain(original):
    """Rmrc's task gain, changed; its other values stay the FMU's start values (the export's)."""
    values = component_parameters(original, "Rmrc")
    return {f"K[{i}]": values[f"K[{i}]"] * TASK_GAIN_SCALE for i in range(1, N + 1)}


def inline_binding(component, name, values):
    """The component's bindings replaced by its values inline: <ssd:ParameterValues><ssv:ParameterSet>."""
    bindings = component.find("ssd:ParameterBindings", NS)
    for binding in list(bindings):
        bindings.remove(binding)
    binding = etree.SubElement(bindings, f"{{{SSD}}}ParameterBinding")
    etree.SubElement(binding, f"{{{SSD}}}ParameterValues").append(parameter_set(name, values))
    return binding


def prefixed_and_mapped_back(binding, prefix, names):
    """The binding's names get `prefix`, and an inline <ssd:ParameterMapping> maps them back."""
    binding.set("prefix", prefix)
    mapping = etree.SubElement(etree.SubElement(binding, f"{{{SSD}}}ParameterMapping"),
                               f"{{{SSM}}}ParameterMapping", nsmap={"ssm": SSM}, version="1.0")
    for name in names:
        etree.SubElement(mapping, f"{{{SSM}}}MappingEntry", source=f"{prefix}{name}", target=name)


def write_system(original, out, edit, files):
    """`original` with its SSD edited by edit(root) and `files` ({member: bytes}) added or replaced."""
    root = read_system(original)
    edit(root)
    with zipfile.ZipFile(original) as source, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as target:
        for entry in source.namelist():
            if entry != "SystemStructure.ssd" and entry not in files:
                target.writestr(entry, source.read(entry))
        for member, content in files.items():
            target.writestr(member, content)
        target.writestr("SystemStructure.ssd", xml_bytes(root))
    return out


@pytest.fixture(scope="module")
def systems(original, tmp_path_factory):
    """{"others": the hand-written system, "resolved": its values the original way, "libcosim": the
    hand-written system with PiDrive's mapping resolved (libcosim reads no mappings), "others at start":
    the hand-written system with PiDrive's values the FMU's start values (the export's), which libcosim
    runs as it is}."""
    out = tmp_path_factory.mktemp("ssp_from_other_tools")
    given, resolved = drive_values(original, KP_SCALE)
    passed_through = {k: v for k, v in resolved.items() if not k.startswith(("kp[", "ki[", "xi0["))}
    given_at_start, _ = drive_values(original, 1.0)
    gain = task_gain(original)
    rmrc = component_parameters(original, "Rmrc") | gain

    def hand_written(root):
        binding = inline_binding(component_element(root, "Rmrc"), "Rmrc", gain)
        prefixed_and_mapped_back(binding, "task.", gain)
        binding = component_element(root, "PiDrive").find("ssd:ParameterBindings/ssd:ParameterBinding", NS)
        binding.set("source", "resources/drive_gains.ssv")
        etree.SubElement(binding, f"{{{SSD}}}ParameterMapping", source="resources/drive_gains.ssm")

    def inline_rmrc(root):
        inline_binding(component_element(root, "Rmrc"), "Rmrc", gain)

    return {
        "others": write_system(original, out / "others.ssp", hand_written, {
            "resources/drive_gains.ssv": xml_bytes(drive_ssv(given, passed_through)),
            "resources/drive_gains.ssm": xml_bytes(drive_ssm()),
        }),
        "resolved": write_system(original, out / "resolved.ssp", lambda root: None, {
            "resources/Rmrc.ssv": xml_bytes(parameter_set("Rmrc", rmrc)),
            "resources/PiDrive.ssv": xml_bytes(parameter_set("PiDrive", resolved)),
        }),
        "libcosim": write_system(original, out / "libcosim.ssp", inline_rmrc, {
            "resources/PiDrive.ssv": xml_bytes(parameter_set("PiDrive", resolved)),
        }),
        "others at start": write_system(original, out / "others_at_start.ssp", hand_written, {
            "resources/drive_gains.ssv": xml_bytes(drive_ssv(given_at_start, passed_through)),
            "resources/drive_gains.ssm": xml_bytes(drive_ssm()),
        }),
    }


def csv_run(robofmu, system, tmp_path, *args):
    csv = tmp_path / f"{system.stem}{'_'.join(map(str, args))}.csv"
    summary, _ = simulate(robofmu, system, "--stop", STOP, "--csv", csv, *args)
    assert summary["failure"] is None, summary["failure"]
    return np.genfromtxt(csv, delimiter=",", names=True, deletechars="")


def test_the_hand_written_system_is_valid_ssp(systems):
    # FMPy validates against the SSP 1.0 schemas and reads the binding's values and mapping.
    ssd = read_ssd(str(systems["others"]))
    components = {c.name: c for c in ssd.system.elements}
    assert components["Rmrc"].parameterBindings[0].parameterValues[0].parameters, "no inline Rmrc values"
    mapping = read_ssm(str(systems["others"]), resource="resources/drive_gains.ssm")
    assert {(e.source, e.target) for e in mapping.mappingEntries} >= {("Ki_1", "ki[1]"), ("Xi0_2", "xi0[2]")}


def test_simulate_runs_the_mapped_values_bit_for_bit_as_the_resolved_ones(robofmu, systems, original, tmp_path):
    others = csv_run(robofmu, systems["others"], tmp_path)
    resolved = csv_run(robofmu, systems["resolved"], tmp_path)
    assert others.dtype.names == resolved.dtype.names
    for name in others.dtype.names:
        np.testing.assert_array_equal(others[name], resolved[name], err_msg=name)
    # The values differ from the export's, so a value the mapping lost would show above; the
    # loop tracks either way, so the joints differ little (3e-7 rad) but they differ.
    unchanged = csv_run(robofmu, original, tmp_path)
    assert not np.array_equal(others["Manipulator.q[1]"], unchanged["Manipulator.q[1]"])


@pytest.mark.parametrize("libcosims, simulates", [("libcosim", "others"), ("others at start", "others at start")])
def test_libcosim_runs_the_inline_values_as_simulate_does(robofmu, systems, tmp_path, libcosims, simulates):
    """libcosim skips the mapped names (with a warning); where their values are the FMU's start values
    (converted back to rounding), it runs the hand-written file itself as simulate does."""
    t, libcosim = libcosim_joint_positions(systems[libcosims])
    jacobi = csv_run(robofmu, systems[simulates], tmp_path, "--master", "jacobi")
    positions = np.column_stack([jacobi[f"Manipulator.q[{i}]"] for i in range(1, N + 1)])
    # libcosim's samples are every LIBCOSIM_SAMPLE_STEPS communication points.
    rows = np.arange(1, len(t) + 1) * LIBCOSIM_SAMPLE_STEPS
    np.testing.assert_allclose(jacobi["time"][rows], t, rtol=0, atol=1e-12)
    assert np.ptp(libcosim, axis=0).max() > 0.01, "the arm must move for the comparison to mean something"
    difference = np.abs(positions[rows] - libcosim).max()
    assert difference <= TOLERANCE, f"simulate --master jacobi and libcosim differ by {difference:.3e} rad"


def member_edited(system, member, old, new):
    """{member: its bytes with `old` replaced by `new`} of the system's archive; `old` must be there."""
    with zipfile.ZipFile(system) as archive:
        content = archive.read(member)
    assert old.encode() in content, f"{member} has no {old!r}"
    return {member: content.replace(old.encode(), new.encode())}


def system_binding(root, source="resources/drive_gains.ssv", prefix=None):
    """A binding of the system itself, before its elements (the schema's order)."""
    bindings = etree.Element(f"{{{SSD}}}ParameterBindings")
    root.find("ssd:System/ssd:Elements", NS).addprevious(bindings)
    binding = etree.SubElement(bindings, f"{{{SSD}}}ParameterBinding", source=source)
    if prefix:
        binding.set("prefix", prefix)


def connector_unit(root):
    connector = component_element(root, "PiDrive").find("ssd:Connectors/ssd:Connector[@name='tau[1]']", NS)
    connector.find("ssc:Real", NS).set("unit", "N")


@pytest.mark.parametrize("edit, member, old, new, message", [
    (None, "resources/drive_gains.ssv", 'unit="kN.m/rad"/>', 'unit="mrad"/>',
     "unit 'mrad' (rad) cannot be converted to unit 'N.m/rad' (kg.m^2.s^-2.rad^-1) (the unit of 'PiDrive.ki[1]')"),
    (None, "resources/drive_gains.ssv", 'unit="kN.m/rad"', 'unit="kN.m/deg"',
     "unit 'kN.m/deg' is not defined (in the values' or the SSD's Units or the FMU's UnitDefinitions)"),
    (None, "resources/drive_gains.ssm", 'source="Kp_2"', 'source="Kp_3"',
     "the mapping entry for 'Kp_3' (-> 'kp[2]') names no parameter of the values (did you mean"),
    (None, "resources/drive_gains.ssm", '<ssc:LinearTransformation factor="0.001" offset="0.0"/>',
     '<ssc:BooleanMappingTransformation/>',
     "ssc:BooleanMappingTransformation is not supported (only ssc:LinearTransformation)"),
    (None, "resources/drive_gains.ssm", 'target="xi0[1]" suppressUnitConversion="true"', 'target="xi0[1]"',
     "both a LinearTransformation and a unit conversion ('mrad' -> 'rad') would apply"),
    (system_binding, None, None, None,
     "parameter 'Kp_1': a value of the system must be named COMPONENT.VARIABLE; there is no component 'Kp_1'"),
    (connector_unit, None, None, None,
     "the SSD gives connector PiDrive.tau[1] unit 'N', but the FMU declares it in 'N.m'"),
])
def test_what_is_not_supported_or_does_not_fit_is_named(robofmu, systems, tmp_path, edit, member, old, new, message):
    files = member_edited(systems["others"], member, old, new) if member else {}
    broken = write_system(systems["others"], tmp_path / "broken.ssp", edit or (lambda root: None), files)
    result = subprocess.run([str(robofmu), "simulate", str(broken), "--stop", "0.01"], capture_output=True, text=True)
    assert result.returncode == 1, result.stderr
    assert message in result.stderr, result.stderr


def test_a_missing_mapping_file_is_named_inside_the_ssp(robofmu, systems, tmp_path):
    with zipfile.ZipFile(systems["others"]) as source, zipfile.ZipFile(tmp_path / "x.ssp", "w") as target:
        for entry in source.namelist():
            if entry != "resources/drive_gains.ssm":
                target.writestr(entry, source.read(entry))
    result = subprocess.run([str(robofmu), "simulate", str(tmp_path / "x.ssp")], capture_output=True, text=True)
    assert result.returncode == 1
    assert (f"{tmp_path / 'x.ssp'} does not hold resources/drive_gains.ssm, the parameter mapping of component "
            "'PiDrive'") in result.stderr, result.stderr


def test_a_binding_of_the_system_with_the_components_name_as_prefix_sets_its_values(robofmu, systems, tmp_path):
    """SSP's own use of the prefix: a component's parameter set bound on the system, "PiDrive." before
    every name. PiDrive's own binding is gone, so the values come from the system's alone."""

    def moved(root):
        bindings = component_element(root, "PiDrive").find("ssd:ParameterBindings", NS)
        bindings.getparent().remove(bindings)
        system_binding(root, "resources/PiDrive.ssv", "PiDrive.")

    system = write_system(systems["resolved"], tmp_path / "system_binding.ssp", moved, {})
    read_ssd(str(system))  # valid SSP 1.0
    bound, resolved = csv_run(robofmu, system, tmp_path), csv_run(robofmu, systems["resolved"], tmp_path)
    for name in resolved.dtype.names:
        np.testing.assert_array_equal(bound[name], resolved[name], err_msg=name)
