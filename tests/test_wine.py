"""robofmu's Windows library (target/platforms/x86_64-windows/robofmu.dll, scripts/build-platforms
win64) runs under Wine and computes what the Linux library computes, bit for bit.

A small C importer (tests/harness/run_unit.c), built with MinGW-w64 for Windows (LoadLibrary,
GetProcAddress, the resources as a file:/// URI of a Z:\\ path) and with gcc for Linux (dlopen),
runs the PUMA 560's Manipulator, Rmrc and DrivenManipulator for 1000 steps with the same inputs
and prints every output's IEEE 754 bits. The two libraries come from one source; the hot path
calls libm's functions (Rust's libm crate, not the platform's C library), so the outputs must be
equal: the test asks for 1e-12 relative and reports the largest difference (0 when they are equal).

Skipped unless the DLL is built (about 40 minutes from nothing: the default suite does not build
it) and Wine is installed; scripts/build-platforms installs Wine and builds the DLL."""

import os
import shutil
import struct
import subprocess
import xml.etree.ElementTree as ElementTree
import zipfile

import pytest

from conftest import REPO_ROOT, checked_run

DLL = REPO_ROOT / "target" / "platforms" / "x86_64-windows" / "robofmu.dll"
HARNESS = REPO_ROOT / "tests" / "harness" / "run_unit.c"
PROCESS_PRNG = REPO_ROOT / "tests" / "harness" / "bcryptprimitives.c"
STEPS = 1000
STEP_SIZE = 1e-3
# The inputs' sawtooth amplitude (N.m for the Manipulator's tau, rad/s for vd, rad and m for the
# Rmrc's measurements and demands): enough to move every joint through the friction's tanh.
UNITS = {"Manipulator": 5.0, "Rmrc": 0.05, "DrivenManipulator": 0.2}


@pytest.fixture(scope="module")
def wine():
    if not DLL.is_file():
        pytest.skip(f"{DLL.relative_to(REPO_ROOT)} is not built: run scripts/build-platforms win64 "
                    "(about 40 minutes from nothing)")
    wine = shutil.which("wine") or shutil.which("wine64")
    if wine is None:
        pytest.skip("Wine is not installed (Debian's wine64; scripts/setup platforms installs it)")
    # A prefix of the test's own under target/, made once (wineboot takes some seconds).
    env = dict(os.environ, WINEPREFIX=str(REPO_ROOT / "target" / "wine-prefix"), WINEDEBUG="-all")
    return wine, env


@pytest.fixture(scope="module")
def harnesses(tmp_path_factory):
    """(Linux executable, Windows executable) of the C importer; beside the Windows one the
    bcryptprimitives.dll that Wine 8 (Debian 12's) lacks and Rust's std imports."""
    folder = tmp_path_factory.mktemp("harness")
    linux, windows = folder / "run_unit", folder / "run_unit.exe"
    checked_run(["gcc", "-O2", "-Wall", "-o", linux, HARNESS, "-ldl"])
    checked_run(["x86_64-w64-mingw32-gcc", "-O2", "-Wall", "-o", windows, HARNESS])
    checked_run(["x86_64-w64-mingw32-gcc", "-O2", "-Wall", "-shared", "-o", folder / "bcryptprimitives.dll",
                 PROCESS_PRNG, "-ladvapi32"])
    return linux, windows


@pytest.fixture(scope="module")
def unpacked_units(robofmu, wine, tmp_path_factory):
    """{unit: unpacked FMU folder} of the PUMA 560's FMI 2.0 units, both libraries inside."""
    folder = tmp_path_factory.mktemp("wine_fmus")
    checked_run([robofmu, "export", "--out", folder / "fmus", "--fmi", "2", "--platforms", DLL.parent.parent])
    units = {}
    for unit in UNITS:
        with zipfile.ZipFile(folder / "fmus" / f"puma560_{unit}.fmu") as archive:
            assert f"binaries/win64/puma560_{unit}.dll" in archive.namelist()
            archive.extractall(folder / unit)
        units[unit] = folder / unit
    return units


def references(unpacked, causality):
    root = ElementTree.parse(unpacked / "modelDescription.xml").getroot()
    found = [v.get("valueReference") for v in root.iter("ScalarVariable")
             if v.get("causality") == causality and v.find("Real") is not None]
    return ",".join(found) or "-"


def run(command, unpacked, unit, library, resources, env=None):
    """Every step's outputs (a list of rows of floats) of `unit` run by the harness `command`."""
    guid = ElementTree.parse(unpacked / "modelDescription.xml").getroot().get("guid")
    result = checked_run([*command, library, guid, resources, STEPS, STEP_SIZE, UNITS[unit],
                          references(unpacked, "input"), references(unpacked, "output")], env=env)
    rows = [[struct.unpack(">d", bytes.fromhex(bits))[0] for bits in line.split()]
            for line in result.stdout.splitlines()]
    assert len(rows) == STEPS, result.stdout[-500:]
    return rows


def windows_path(path):
    """`path` as Wine's Windows programs see it: Z: is the Unix root."""
    return "Z:" + str(path).replace("/", "\\")


@pytest.mark.parametrize("unit", UNITS)
def test_the_windows_library_under_wine_computes_what_the_linux_library_does(unit, unpacked_units, harnesses,
                                                                            wine):
    unpacked = unpacked_units[unit]
    linux_harness, windows_harness = harnesses
    wine_program, env = wine
    linux = run([linux_harness], unpacked, unit, unpacked / "binaries" / "linux64" / f"puma560_{unit}.so",
                (unpacked / "resources").as_uri())
    dll = unpacked / "binaries" / "win64" / f"puma560_{unit}.dll"
    windows = run([wine_program, windows_harness], unpacked, unit, windows_path(dll),
                  "file:///" + windows_path(unpacked / "resources").replace("\\", "/"), env=env)
    largest = max(abs(a - b) / max(1.0, abs(a)) for ours, theirs in zip(linux, windows) for a, b in zip(ours, theirs))
    differing = sum(a != b for ours, theirs in zip(linux, windows) for a, b in zip(ours, theirs))
    print(f"{unit}: {STEPS} steps x {len(linux[0])} outputs, {differing} differ, largest relative difference "
          f"{largest:.3e}")
    assert largest <= 1e-12, f"{differing} outputs differ, by up to {largest:.3e}"
    # Both moved: a unit whose outputs stand still would compare nothing.
    assert linux[0] != linux[-1]
