"""Binaries for other platforms and older Linux: the library built against glibc 2.17
(scripts/build-portable) and DLLs added with `export --binary`, each checked by `robofmu validate`
(ELF, PE and Mach-O read with goblin: format, exported fmi2 functions, newest glibc symbol, the DLLs
a PE imports).

The Windows side is a stand-in: a DLL built here with MinGW-w64 that exports the FMI 2.0
Co-Simulation functions (it is not robofmu; Rust's Windows std cannot be fetched here)."""

import json
import re
import subprocess
import zipfile

import pytest

from conftest import REPO_ROOT

FMI2_FUNCTIONS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset fmi2GetReal
fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean fmi2SetString
fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate
fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus
fmi2GetStringStatus""".split()
UNITS = ("Rmrc", "PiDrive", "Manipulator", "DrivenManipulator", "Trajectory")


def mingw_dll(dll, source):
    """`dll` built with MinGW-w64 from the C text `source`, linked against the DLLs beside it."""
    dll.with_suffix(".c").write_text(source)
    built = subprocess.run(["x86_64-w64-mingw32-gcc", "-shared", "-o", str(dll), str(dll.with_suffix(".c")),
                            f"-L{dll.parent}", *(f"-l:{other.name}" for other in dll.parent.glob("helper*.dll"))],
                           capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    return dll


def stand_in_dll(directory, leave_out=()):
    """A win64 DLL exporting the fmi2 functions (each returns 0), less `leave_out`."""
    return mingw_dll(directory / f"stand_in_{len(leave_out)}.dll",
                     "".join(f"__declspec(dllexport) int {name}(void) {{ return 0; }}\n"
                             for name in FMI2_FUNCTIONS if name not in leave_out))


def importing_stand_in_dll(directory):
    """A stand-in whose fmi2DoStep calls into helper.dll, a DLL that is not Windows' own."""
    directory.mkdir()
    mingw_dll(directory / "helper.dll", "__declspec(dllexport) int helper(void) { return 0; }\n")
    return mingw_dll(directory / "importing.dll", "__declspec(dllimport) int helper(void);\n" + "".join(
        f"__declspec(dllexport) int {name}(void) {{ return {'helper()' if name == 'fmi2DoStep' else 0}; }}\n"
        for name in FMI2_FUNCTIONS))


@pytest.fixture(scope="module")
def mingw():
    installed = subprocess.run([str(REPO_ROOT / "scripts" / "setup"), "mingw"], capture_output=True, text=True)
    assert installed.returncode == 0, installed.stderr


@pytest.fixture(scope="module")
def portable_library():
    built = subprocess.run([str(REPO_ROOT / "scripts" / "build-portable")], capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    return built.stdout.strip()


def export(robofmu, out, *extra):
    return subprocess.run([str(robofmu), "export", "--out", str(out), *map(str, extra)], capture_output=True,
                          text=True)


def newest_glibc(validate_output):
    found = re.findall(r"needs glibc (\d+)\.(\d+)", validate_output)
    assert found, validate_output
    return max((int(a), int(b)) for a, b in found)


def simulate(robofmu, system):
    run = subprocess.run([str(robofmu), "simulate", str(system), "--json", "--stop", "2"], capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)["tracking"]


def test_the_portable_library_needs_glibc_2_17_at_most_and_runs_the_same_loop(robofmu, portable_library, tmp_path):
    assert export(robofmu, tmp_path / "portable", "--library", portable_library).returncode == 0
    assert export(robofmu, tmp_path / "native").returncode == 0
    for unit in UNITS:
        report = subprocess.run([str(robofmu), "validate", str(tmp_path / "portable" / f"puma560_{unit}.fmu")],
                                capture_output=True, text=True)
        assert report.returncode == 0, report.stdout
        assert "ELF x86-64, exports every fmi2 Co-Simulation function" in report.stdout, report.stdout
        assert newest_glibc(report.stdout) <= (2, 17), report.stdout
    native = subprocess.run([str(robofmu), "validate", str(tmp_path / "native" / "puma560_Rmrc.fmu")],
                            capture_output=True, text=True)
    assert newest_glibc(native.stdout) > (2, 17), "the check would not tell the two builds apart"
    # The same code, linked against older symbols: the same numbers.
    assert simulate(robofmu, tmp_path / "portable" / "puma560_System.ssp") == \
        simulate(robofmu, tmp_path / "native" / "puma560_System.ssp")


def test_a_windows_dll_goes_into_every_fmu_and_validates(robofmu, mingw, tmp_path):
    dll = stand_in_dll(tmp_path)
    # The stand-in exports the fmi2 functions alone: FMI 3.0 units cannot carry it.
    refused = export(robofmu, tmp_path / "both", "--binary", f"win64={dll}")
    assert refused.returncode == 1 and "does not export fmi3GetVersion" in refused.stderr \
        and "needed for the FMI 3.0 FMUs; --fmi chooses the versions" in refused.stderr, refused.stderr
    assert not (tmp_path / "both").exists(), "a refused export wrote something"
    done = export(robofmu, tmp_path / "fmus", "--binary", f"win64={dll}", "--fmi", "2")
    assert done.returncode == 0, done.stderr
    for unit in UNITS:
        fmu = tmp_path / "fmus" / f"puma560_{unit}.fmu"
        with zipfile.ZipFile(fmu) as archive:
            names = archive.namelist()
            assert f"binaries/win64/puma560_{unit}.dll" in names and f"binaries/linux64/puma560_{unit}.so" in names
            assert archive.read(f"binaries/win64/puma560_{unit}.dll") == dll.read_bytes()
        report = subprocess.run([str(robofmu), "validate", str(fmu)], capture_output=True, text=True)
        assert report.returncode == 0, report.stdout
        assert f"binaries/win64/puma560_{unit}.dll: PE x86-64, exports every fmi2 Co-Simulation function" \
            in report.stdout, report.stdout


def test_a_binary_that_is_not_a_library_of_its_platform_is_refused(robofmu, mingw, tmp_path):
    partial = stand_in_dll(tmp_path, leave_out=("fmi2DoStep", "fmi2GetReal"))
    refused = export(robofmu, tmp_path / "a", "--binary", f"win64={partial}", "--fmi", "2")
    assert refused.returncode == 1
    assert "does not export fmi2GetReal, fmi2DoStep" in refused.stderr, refused.stderr
    elf = REPO_ROOT / "target" / "release" / "librobofmu.so"
    refused = export(robofmu, tmp_path / "b", "--binary", f"win64={elf}")
    assert refused.returncode == 1 and "is an ELF file in binaries/win64/, which needs an x86-64 PE DLL" \
        in refused.stderr, refused.stderr
    refused = export(robofmu, tmp_path / "c", "--binary", f"darwin64={stand_in_dll(tmp_path)}")
    assert refused.returncode == 1 and "a PE (Windows) file in binaries/darwin64/" in refused.stderr, refused.stderr
    for given, message in ((f"beos={elf}", "unknown platform 'beos'; export takes linux64, win64, darwin64, aarch64-darwin"),
                           (str(elf), "expected PLATFORM=FILE")):
        refused = export(robofmu, tmp_path / "d", "--binary", given)
        assert refused.returncode == 2 and message in refused.stderr, refused.stderr
    for name in "abcd":
        assert not (tmp_path / name).exists(), "a refused export wrote something"


def test_a_dll_importing_a_dll_windows_lacks_needs_it_beside(robofmu, mingw, tmp_path):
    importing = importing_stand_in_dll(tmp_path / "importing")
    refused = export(robofmu, tmp_path / "refused", "--binary", f"win64={importing}", "--fmi", "2")
    assert refused.returncode == 1 and "imports helper.dll, which Windows does not have" in refused.stderr, \
        refused.stderr
    assert export(robofmu, tmp_path / "fmus", "--binary", f"win64={stand_in_dll(tmp_path)}", "--fmi", "2") \
        .returncode == 0
    exported = tmp_path / "fmus" / "puma560_Rmrc.fmu"
    library = "binaries/win64/puma560_Rmrc.dll"
    for extra, problem in (({}, True), ({"binaries/win64/helper.dll": b"the helper"}, False)):
        fmu = tmp_path / f"with_{len(extra)}.fmu"
        with zipfile.ZipFile(exported) as source, zipfile.ZipFile(fmu, "w") as out:
            for item in source.infolist():
                out.writestr(item, importing.read_bytes() if item.filename == library else source.read(item))
            for name, content in extra.items():
                out.writestr(name, content)
        report = subprocess.run([str(robofmu), "validate", str(fmu)], capture_output=True, text=True)
        message = f"{library} imports helper.dll, which Windows does not have: binaries/win64/ must carry it"
        assert (message in report.stdout) == problem and (report.returncode != 0) == problem, report.stdout
        assert f"{library}: PE x86-64, exports every fmi2 Co-Simulation function, imports helper.dll (not " \
            "Windows' own)" in report.stdout, report.stdout


BUILT = REPO_ROOT / "target" / "platforms"
# (FMI 2.0 folder or None, FMI 3.0 folder, built file, what validate calls it)
BUILT_LIBRARIES = (("win64", "x86_64-windows", "robofmu.dll", "PE x86-64"),
                   ("darwin64", "x86_64-darwin", "librobofmu.dylib", "Mach-O x86-64"),
                   (None, "aarch64-darwin", "librobofmu.dylib", "Mach-O AArch64"))


def test_the_libraries_scripts_build_platforms_built_go_into_every_fmu_and_validate(robofmu, tmp_path):
    built = [entry for entry in BUILT_LIBRARIES if (BUILT / entry[1] / entry[2]).is_file()]
    if not built:
        pytest.skip("no library in target/platforms: run scripts/build-platforms (about 40 minutes a platform)")
    done = export(robofmu, tmp_path)
    assert done.returncode == 0, done.stderr
    for fmi2, fmi3, file, format in built:
        assert f"{fmi2 or fmi3} library: {BUILT / fmi3 / file}" in done.stdout, done.stdout
    for unit in UNITS:
        for fmu, folders in ((f"puma560_{unit}.fmu", 0), (f"puma560_{unit}_fmi3.fmu", 1)):
            report = subprocess.run([str(robofmu), "validate", str(tmp_path / fmu)], capture_output=True, text=True)
            assert report.returncode == 0, report.stdout
            for entry in built:
                folder, extension = entry[folders], entry[2].rsplit(".", 1)[1]
                if folder is not None:
                    functions = "fmi3" if folders else "fmi2 Co-Simulation"
                    assert f"binaries/{folder}/puma560_{unit}.{extension}: {entry[3]}, exports every {functions} " \
                        "function" in report.stdout, report.stdout
