"""The `robofmu` command of the wheel: the bundled program itself, which finds the FMU library
next to it (robofmu/bin/)."""

import os
import sys

from . import PROGRAM


def main():
    os.execv(PROGRAM, [str(PROGRAM), *sys.argv[1:]])
