"""Ctrl-C during Session.train: the library is asked to stop, the slice ends
at its update boundary, KeyboardInterrupt reaches the caller, and the
session trains on afterwards."""

import signal
import subprocess
import sys
import time

from conftest import EXAMPLES

CHILD = """
import sys, aidrl
text = open(sys.argv[1]).read().replace("total_steps = 50000", "total_steps = 100000000")
with aidrl.Session.from_text(text, base_dir=sys.argv[2]) as s:
    try:
        s.train(callback=lambda p: print("training", p["steps"], flush=True), slice_steps=1000000)
        print("never interrupted")
    except KeyboardInterrupt:
        p = s.progress()
        print("stopped cleanly at step", p["steps"], "after", p["updates"], "updates", flush=True)
        after = s.train(1000)["steps"]
        print("continued to step", after, flush=True)
"""


def test_sigint_stops_a_long_train_cleanly():
    child = subprocess.Popen(
        [sys.executable, "-u", "-c", CHILD, str(EXAMPLES / "residual_ppo.toml"), str(EXAMPLES)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        # One slice is a million steps (a minute or more): the stop must come from the request, not its end.
        time.sleep(2.0)
        assert child.poll() is None, child.communicate()
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=60)
        waited = time.monotonic() - sent
    finally:
        if child.poll() is None:
            child.kill()
    assert child.returncode == 0, err
    lines = out.splitlines()
    assert lines[0].startswith("stopped cleanly at step "), out
    steps = int(lines[0].split()[4])
    assert steps > 0 and steps % 1000 == 0  # whole updates of 5 episodes x 200 samples
    assert lines[1] == f"continued to step {steps + 1000}"
    assert waited < 10.0
