"""pip installs the package offline (Debian's setuptools, no index, no build
isolation), and the installed copy works on its own.

--target makes pip ignore the packages already installed, so it would look
for numpy in the (absent) index: --no-deps leaves it to Debian's
python3-numpy, which the installed copy then imports."""

import os
import shutil
import subprocess
import sys

import pytest

from conftest import EXAMPLES, PYTHON_DIR


def test_pip_install_offline_into_a_target_folder(tmp_path):
    pytest.importorskip("pip", reason="python3-pip is not installed (apt-get install python3-pip)")
    # A copy, so the build's egg-info and build/ folders stay out of the source tree.
    source = tmp_path / "src"
    shutil.copytree(PYTHON_DIR, source, ignore=shutil.ignore_patterns("tests", "__pycache__", "*.egg-info", "build"))
    target = tmp_path / "site"
    pip = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-cache-dir",
         "--disable-pip-version-check", "--no-deps", "--target", str(target), str(source)],
        capture_output=True, text=True,
    )
    assert pip.returncode == 0, pip.stdout + pip.stderr
    assert (target / "aidrl" / "env.py").is_file()
    code = (
        "import aidrl, sys\n"
        "assert aidrl.__file__.startswith(sys.argv[1]), aidrl.__file__\n"
        "with aidrl.Session.from_file(sys.argv[2]) as s:\n"
        "    print(round(s.evaluate()['mean_return'], 4))\n"
    )
    env = dict(os.environ, PYTHONPATH=str(target))
    run = subprocess.run([sys.executable, "-c", code, str(target), str(EXAMPLES / "p_prior.toml")],
                         env=env, capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "-371.6515"
