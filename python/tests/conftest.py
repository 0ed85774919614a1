"""Shared by the Python module's tests: the C++ programs to compare with (paths from the
environment ctest sets, python/tests/CMakeLists.txt) and a runner for them."""
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("OMPL_MCOA_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def program(variable):
    """The path of a C++ program, or a skip when this build has none (benchmarks off)."""
    path = os.environ.get(variable)
    if not path or not os.path.exists(path):
        pytest.skip(f"${variable} is not set: the program is not built")
    return path


def run(*cmd, expect=0):
    """Runs a program; returns (stdout, stderr); fails unless the exit code is expect."""
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=120)
    assert p.returncode == expect, f"{cmd}: exit {p.returncode}\n{p.stderr}"
    return p.stdout, p.stderr


def message(stderr, program_name):
    """The message of a program's last error line 'program: message'."""
    line = stderr.strip().splitlines()[-1]
    assert line.startswith(program_name + ": "), line
    return line[len(program_name) + 2:]
