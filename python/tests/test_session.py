"""Session: training from Python equals the CLI, evaluation keys, errors, arrays, logs, checkpoints."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import aidrl
from conftest import EXAMPLES

RESIDUAL_PPO = str(EXAMPLES / "residual_ppo.toml")

TRAIN_5000 = (
    "import aidrl, json, sys\n"
    "with aidrl.Session.from_file(sys.argv[1]) as s:\n"
    "    s.train(5000)\n"
    "    print(json.dumps(s.evaluate()))\n"
)


def run_cli(cli, *args):
    out = subprocess.run([cli, *args], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def test_residual_ppo_5000_steps_from_python_equals_the_cli(cli, tmp_path):
    py = subprocess.run(
        [sys.executable, "-c", TRAIN_5000, RESIDUAL_PPO], check=True, capture_output=True, text=True
    )
    figures = json.loads(py.stdout)
    trained = run_cli(
        cli, "train", RESIDUAL_PPO, "--set", "training.total_steps=5000", "--out", str(tmp_path / "run"),
        "--json", "--no-progress",
    )
    assert trained["steps"] == 5000
    assert figures["mean_return"] == pytest.approx(trained["mean_return"], abs=1e-9)
    assert figures["mean_return"] > -371.6515 + 1.0  # it learned: better than the P prior alone
    # The same keys as `aidrl evaluate --json`, with the same figures.
    evaluated = run_cli(cli, "evaluate", RESIDUAL_PPO, "--checkpoint", trained["checkpoint"], "--json",
                        "--csv", str(tmp_path / "eval.csv"))
    for key in ("manifest", "csv", "checkpoint"):
        evaluated.pop(key)
    assert set(figures) == set(evaluated)
    for key, value in evaluated.items():
        assert figures[key] == (pytest.approx(value, abs=1e-9) if isinstance(value, float) else value)


def test_p_prior_reference_figure_and_signals():
    with aidrl.Session.from_file(EXAMPLES / "p_prior.toml") as s:
        e = s.evaluate()
        assert e["mean_return"] == pytest.approx(-371.6515, abs=1e-4)
        assert e["episodes"] == 100 and e["steps_per_episode"] == 200
        assert (e["output_unit"], e["input_unit"]) == ("cm", "V")
        assert "outputs" not in e
        returns, errors = s.evaluation_episodes()
        assert returns.dtype == np.float64 and returns.shape == (100,)
        assert returns.mean() == pytest.approx(e["mean_return"])
        assert s.signals["output"] == [aidrl.Signal("x2", "cm", 0.0, 10.0)]
        assert s.sample_time == 2.0
        low, high = s.input_bounds()
        assert low.tolist() == [0.0] and high.tolist() == [10.0]


def test_train_in_slices_with_a_callback_to_total_steps():
    text = (EXAMPLES / "residual_ppo.toml").read_text().replace("total_steps = 50000", "total_steps = 3000")
    seen = []
    with aidrl.Session.from_text(text, base_dir=str(EXAMPLES)) as s:
        result = s.train(callback=lambda p: seen.append(p["steps"]))
        assert result["done"] and result["steps"] == 3000 and result["updates"] == 3
        assert seen == [1000, 2000, 3000]
        assert s.train()["steps"] == 3000  # nothing more to do
        logs = s.logs()
        assert ("info", "evaluation: step 0 (0 updates): mean return -371.6515, mean |e| 1.858258 cm per step") in logs
        assert s.logs() == []  # drained


def test_a_callback_returning_false_ends_training():
    with aidrl.Session.from_file(RESIDUAL_PPO) as s:
        assert s.train(callback=lambda p: False)["steps"] == 1000


def test_errors_carry_status_name_and_message(tmp_path):
    with pytest.raises(aidrl.AidrlIOError) as e:
        aidrl.Session.from_file(tmp_path / "missing.toml")
    assert e.value.status == -6 and e.value.name == "AIDRL_E_IO"
    assert e.value.message.startswith("aidrl_open_file: cannot read manifest")
    assert str(tmp_path / "missing.toml") in e.value.message

    with pytest.raises(aidrl.InvalidArgumentError) as e:
        aidrl.Session.from_text('[plant]\nplugin = "double_tank"\n[task]\nepisode_steps = -3\n')
    assert e.value.status == -2 and "episode_steps" in e.value.message

    with aidrl.Session.from_file(EXAMPLES / "p_prior.toml") as s:
        with pytest.raises(aidrl.UnsupportedError) as e:
            s.train(1000)
        assert e.value.status == -4
        assert e.value.message.startswith("aidrl_train: the manifest has no [learner] section")
        with pytest.raises(aidrl.BadStateError) as e:
            s.evaluation_episodes()
        assert e.value.status == -3 and "no evaluation yet" in e.value.message
        with pytest.raises(aidrl.UnsupportedError):
            s.save(tmp_path / "x.ckpt")
        with pytest.raises(ValueError, match="log level 'loud'"):
            s.set_log_level("loud")
    with pytest.raises(aidrl.InvalidHandleError) as e:
        s.reset()  # closed
    assert e.value.status == -100 and isinstance(e.value, aidrl.AidrlError)


def test_control_step_refuses_wrong_shapes_and_dtypes():
    with aidrl.Session.from_file(EXAMPLES / "p_prior.toml") as s:
        s.reset()
        u = s.control_step(np.array([3.0, 4.0]), [4.0], 7.5)
        assert u.dtype == np.float64 and u.tolist() == [pytest.approx(2.0 * (7.5 - 4.0) + 5.0)]
        with pytest.raises(ValueError, match=r"x has shape \(3,\); it must have shape \(2,\)"):
            s.control_step(np.zeros(3), [4.0], [1.0])
        with pytest.raises(ValueError, match=r"y has shape \(1, 1\)"):
            s.control_step(np.zeros(2), np.zeros((1, 1)), [1.0])
        with pytest.raises(TypeError, match="x has dtype float32; aidrl takes float64"):
            s.control_step(np.zeros(2, dtype=np.float32), [4.0], [1.0])
        with pytest.raises(TypeError, match="r must hold 1 real numbers"):
            s.control_step(np.zeros(2), [4.0], ["a"])
        with pytest.raises(aidrl.InvalidArgumentError, match=r"aidrl_control_step: r\[0\] is not finite"):
            s.control_step(np.zeros(2), [4.0], [np.nan])


def test_save_and_load_continue_the_same_run(tmp_path):
    text = (EXAMPLES / "residual_ppo.toml").read_text().replace("total_steps = 50000", "total_steps = 2000")
    with aidrl.Session.from_text(text, base_dir=str(EXAMPLES)) as a:
        a.train(1000)
        a.save(tmp_path / "half.ckpt")
        a.train()
        full = a.evaluate()["mean_return"]
    with aidrl.Session.from_text(text, base_dir=str(EXAMPLES)) as b:
        b.load(tmp_path / "half.ckpt")
        assert b.progress()["steps"] == 1000
        b.train()
        assert b.evaluate()["mean_return"] == full
        (tmp_path / "bad.ckpt").write_bytes(b"not a checkpoint")
        with pytest.raises(aidrl.FormatError) as e:
            b.load(tmp_path / "bad.ckpt")
        assert e.value.status == -9


def test_a_missing_library_says_how_to_fix_it(tmp_path):
    code = (
        "import aidrl\n"
        "try:\n"
        "    aidrl.Session.from_file('x.toml')\n"
        "except aidrl.LibraryNotFoundError as e:\n"
        "    print(e)\n"
    )
    env = dict(os.environ, AIDRL_LIBRARY=str(tmp_path / "nowhere.so"))
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    assert "AIDRL_LIBRARY=" in out and "is not a file; set it to the path of libaidrl.so" in out
    (tmp_path / "broken.so").write_text("not a library")
    env["AIDRL_LIBRARY"] = str(tmp_path / "broken.so")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    assert out.startswith("cannot load libaidrl from AIDRL_LIBRARY=") and "cmake --install" in out


def test_several_outputs_give_each_outputs_figures_like_the_cli(cli, tmp_path):
    manifest = str(EXAMPLES / "quadruple_tank_residual_ppo_minimum_phase.toml")
    with aidrl.Session.from_file(manifest) as s:
        figures = s.evaluate()
        assert [o.name for o in s.signals["output"]] == [o["name"] for o in figures["outputs"]]
    evaluated = run_cli(cli, "evaluate", manifest, "--json", "--csv", str(tmp_path / "eval.csv"))
    assert figures["mean_return"] == pytest.approx(evaluated["mean_return"], abs=1e-9)
    assert len(figures["outputs"]) == 2
    assert figures["outputs"] == [
        {k: pytest.approx(v, abs=1e-12) if isinstance(v, float) else v for k, v in o.items()}
        for o in evaluated["outputs"]
    ]
