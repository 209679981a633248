"""The README runs as written. Every command of its code blocks is run here verbatim, in the
README's order, from the repository root (its fmus/ as on a fresh clone) with `robofmu` on PATH
(target/release, where `cargo install --path .` would put a copy); the Python scripts run again
from another folder; every synopsis names only options its command's --help lists; and no code
block holds a command this file does not know."""

import os
import re
import shlex
import shutil
import subprocess
import sys

import pytest

from robofmu_scripts import REPO_ROOT

README = REPO_ROOT / "README.md"
# The commands not run here: the suite that runs this file, and builds of an hour and more.
NOT_RUN = {"scripts/test": "the test suite itself, which runs this file",
           "scripts/build-platforms": "about 40 minutes a platform from nothing; tests/test_wine.py runs its DLL"}
COMMAND = re.compile(r"^(\$ )?([A-Z_]+=|robofmu |target/release/robofmu |cargo |scripts/\S|\.venv/bin/python )")
# A synopsis: optional parts in brackets or a placeholder in capitals for the user's own file.
SYNOPSIS = re.compile(r"\[--|\b(FILE|SYSTEM|STUDY|RESULTS|DIR|LINK)\b")
OUTPUT_OPTIONS = ("--out", "--plot", "--csv", "--params-out", "--json-out")


def code_blocks(text):
    """[(line number, [logical lines])] of the README's indented code blocks; a line ending in a
    backslash is joined with the next, as the shell joins it, and an indented line with the one
    before it."""
    blocks, lines, start, previous = [], [], None, ""
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith("    ") and (lines or not previous.strip()):
            if not lines:
                start = number
            lines.append(line[4:])
        elif lines and line.strip():
            blocks.append((start, lines))
            lines = []
        previous = line
    if lines:
        blocks.append((start, lines))
    out = []
    for start, lines in blocks:
        logical, pending = [], ""
        for line in lines:
            if not line.strip():
                continue
            if line.rstrip().endswith("\\"):
                pending += line.rstrip()[:-1].rstrip() + " "
            elif line[0].isspace() and logical and not pending:
                logical[-1] += " " + line.strip()  # a synopsis wrapped onto an indented line
            else:
                logical.append(pending + line.strip())
                pending = ""
        out.append((start, logical))
    return out


def readme_commands():
    """[(line, command)] of every command in the README's code blocks, in order."""
    commands = []
    for start, lines in code_blocks(README.read_text()):
        for line in lines:
            line = line.strip()
            if COMMAND.match(line) or line in NOT_RUN:
                commands.append((start, line.removeprefix("$ ")))
    return commands


def runnable():
    return [(line, command) for line, command in readme_commands()
            if command not in NOT_RUN and not SYNOPSIS.search(command)]


def synopses():
    return [(line, command) for line, command in readme_commands() if SYNOPSIS.search(command)]


@pytest.fixture(scope="module", autouse=True)
def fresh_output_folder():
    """fmus/, where the README's commands write, as on a fresh clone: an existing one (exports of
    another build, which export would rightly refuse to overwrite) is moved to target/."""
    fmus = REPO_ROOT / "fmus"
    if fmus.exists():
        kept = REPO_ROOT / "target" / "fmus-before-readme-test"
        shutil.rmtree(kept, ignore_errors=True)
        fmus.rename(kept)


def environment():
    env = dict(os.environ)
    env["PATH"] = f"{REPO_ROOT / 'target' / 'release'}{os.pathsep}{env['PATH']}"
    return env


def outputs(command):
    """The files and folders a command is told to write (the values of its output options)."""
    words = shlex.split(command, comments=True)
    return [words[i + 1] for i, word in enumerate(words[:-1]) if word in OUTPUT_OPTIONS]


def test_every_code_block_line_is_a_known_command_or_text():
    """A command the patterns above miss would go untested: text blocks hold no options or scripts."""
    commands = {command for _, command in readme_commands()}
    for start, lines in code_blocks(README.read_text()):
        for line in lines:
            if line.strip().removeprefix("$ ") not in commands:
                assert not re.search(r"--|scripts/|robofmu", line), f"README.md:{start}: `{line}` is not recognised as a command"
    assert {command for command in NOT_RUN} <= commands, "NOT_RUN names a command the README no longer has"


@pytest.mark.parametrize("line, command", runnable(), ids=[f"README.md:{line}" for line, _ in runnable()])
def test_the_command_runs_as_written(robofmu, line, command):
    result = subprocess.run(["bash", "-c", command], cwd=REPO_ROOT, env=environment(), capture_output=True,
                            text=True, timeout=900)
    assert result.returncode == 0, f"README.md:{line}: `{command}` exited {result.returncode}:\n{result.stderr[-3000:]}"
    for path in outputs(command):
        assert (REPO_ROOT / path).exists(), f"README.md:{line}: `{command}` did not write {path}"
    assert "Traceback" not in result.stderr and "killing" not in result.stderr, result.stderr[-3000:]


def from_another_folder(command, folder):
    """The command as a user in `folder` writes it: repository paths absolute, outputs into `folder`."""
    words = shlex.split(command)
    out = []
    for i, word in enumerate(words):
        if i > 0 and words[i - 1] in OUTPUT_OPTIONS:
            out.append(str(folder / word))
        elif (REPO_ROOT / word).exists() and not word.startswith("-"):
            out.append(str(REPO_ROOT / word))
        else:
            out.append(word)
    return shlex.join(out)


SCRIPTS = [(line, command) for line, command in runnable() if command.startswith(".venv/bin/python scripts/")]


@pytest.mark.parametrize("line, command", SCRIPTS, ids=[f"README.md:{line}" for line, _ in SCRIPTS])
def test_the_script_runs_from_another_folder(robofmu, line, command, tmp_path):
    moved = from_another_folder(command, tmp_path)
    result = subprocess.run(["bash", "-c", moved], cwd=tmp_path, env=environment(), capture_output=True, text=True,
                            timeout=900)
    assert result.returncode == 0, f"README.md:{line} from {tmp_path}: `{moved}` exited {result.returncode}:\n{result.stderr[-3000:]}"
    for path in outputs(command):
        assert (tmp_path / path).exists(), f"README.md:{line} from another folder did not write {path}"


@pytest.mark.parametrize("line, command", synopses(), ids=[f"README.md:{line}" for line, _ in synopses()])
def test_the_synopsis_names_only_options_of_its_command(robofmu, line, command):
    robofmu_command = re.search(r"(?:^|\s)(?:target/release/)?robofmu (\w+)", command)
    if robofmu_command:
        program = [str(robofmu), robofmu_command.group(1)]
    else:
        program = [sys.executable, str(REPO_ROOT / re.search(r"\.venv/bin/python (scripts/\S+)", command).group(1))]
    help_text = subprocess.run([*program, "--help"], capture_output=True, text=True, cwd=REPO_ROOT).stdout
    known = set(re.findall(r"--[a-z][a-z0-9-]*", help_text))
    named = set(re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", command))
    assert named <= known, f"README.md:{line}: {sorted(named - known)} are not options of `{' '.join(program[-2:])}`"
