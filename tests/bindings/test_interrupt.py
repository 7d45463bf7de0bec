"""Ctrl-C during world.step(10**6) stops within a second (issue 11)."""
import os
import signal
import subprocess
import sys
import time
import unittest

from engine_support import pile

SCRIPT = f"""
import sys, time
import unjam
w = unjam.load({str(pile())!r})
print("ready", flush=True)
t = time.monotonic()
try:
    w.step(10**6)
except KeyboardInterrupt:
    print("interrupted", w.step_count, flush=True)
    sys.exit(3)
"""


class CtrlC(unittest.TestCase):
    def test_sigint_stops_a_long_step_within_a_second(self):
        p = subprocess.Popen([sys.executable, "-c", SCRIPT], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=dict(os.environ))
        self.assertEqual(p.stdout.readline().strip(), "ready")
        time.sleep(0.5)  # well inside the million steps
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=10)
        elapsed = time.monotonic() - sent
        self.assertEqual(p.returncode, 3, err)
        self.assertLess(elapsed, 1.0)
        steps = int(out.split()[1])
        self.assertGreater(steps, 0)
        self.assertLess(steps, 10**6)


class Gil(unittest.TestCase):
    def test_step_releases_the_gil(self):
        import threading
        import unjam
        w = unjam.load(str(pile()))
        ticks = []
        done = threading.Event()

        def count():
            while not done.is_set():
                ticks.append(1)
                time.sleep(0.001)

        t = threading.Thread(target=count)
        t.start()
        time.sleep(0.01)
        before = len(ticks)
        w.step(2000)  # some hundred milliseconds in C++
        during = len(ticks) - before
        done.set()
        t.join()
        self.assertGreater(during, 10)


if __name__ == "__main__":
    unittest.main()
