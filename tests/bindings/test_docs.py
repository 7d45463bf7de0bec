"""The worked scripts of docs/python.md run as written (issue 11): each ```python block of its
"Worked examples", in order, in one fresh directory with runs/ in it."""
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import unittest

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md"


def examples():
    text = DOC.read_text()
    section = text.split("### Worked examples", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, re.S)


class WorkedExamples(unittest.TestCase):
    def test_the_three_scripts_run_as_written(self):
        scripts = examples()
        self.assertEqual(len(scripts), 3)
        with tempfile.TemporaryDirectory(prefix="unjam-docs-") as tmp:
            (pathlib.Path(tmp) / "runs").mkdir()
            for k, script in enumerate(scripts, 1):
                path = pathlib.Path(tmp) / f"ex{k}.py"
                path.write_text(script)
                p = subprocess.run([sys.executable, path.name], cwd=tmp, capture_output=True,
                                   text=True, env=dict(os.environ), timeout=300)
                self.assertEqual(p.returncode, 0, f"example {k}:\n{p.stdout}\n{p.stderr}")
                print(f"\nexample {k}:\n{p.stdout}", end="")
            out = p.stdout
            self.assertIn("complete: avalanche at theta_a", out)


if __name__ == "__main__":
    unittest.main()
