"""Shared settings of the package tests, from the environment ctest sets:
AIDRL_LIBRARY (libaidrl.so), AIDRL_CLI (the aidrl program) and
AIDRL_SOURCE_DIR (the source tree, for examples/)."""

import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("AIDRL_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE_DIR / "examples"
PYTHON_DIR = SOURCE_DIR / "python"

# The P prior on the double tank with ranges a test can recompute by hand.
PRIOR_TASK = """
[plant]
plugin = "double_tank"

[prior]
plugin = "p_controller"
kp = 2.0
u0 = 5.0

[task]
episode_steps = 20
setpoint_min = 1.0
setpoint_max = 9.0
initial_state_min = 0.0
initial_state_max = 5.0
action_scale = 1.5
"""


def pytest_configure(config):
    if not os.environ.get("AIDRL_LIBRARY"):
        raise pytest.UsageError(
            "AIDRL_LIBRARY is not set: run these tests through ctest (ctest -R python/), or set "
            "AIDRL_LIBRARY=<build>/capi/src/libaidrl.so and AIDRL_CLI=<build>/bin/aidrl"
        )


@pytest.fixture
def cli():
    path = os.environ.get("AIDRL_CLI")
    if not path:
        pytest.fail("AIDRL_CLI is not set: set it to <build>/bin/aidrl (ctest does)")
    return path


@pytest.fixture
def prior_env():
    import aidrl

    env = aidrl.AidrlEnv(text=PRIOR_TASK, base_dir=str(EXAMPLES))
    yield env
    env.close()
