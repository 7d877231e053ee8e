"""README's first Python example runs as written, and prints what the compass gait's fixed point
is (Goswami et al. 1996 at 3°, sign-flipped: stance angle −0.2187)."""
import contextlib
import io
import os
import re

README = os.path.join(os.path.dirname(__file__), "..", "..", "README.md")


def python_blocks():
    text = open(README, encoding="utf-8").read()
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_the_first_example_runs_as_written():
    blocks = python_blocks()
    assert blocks, "README.md has no ```python block"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(blocks[0], "README.md", "exec"), {})
    first = out.getvalue().split("]")[0]
    stance_angle = float(first.strip("[ ").split()[0])
    assert abs(stance_angle - (-0.2187)) < 1e-3
