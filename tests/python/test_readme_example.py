"""The first example of python/README.md runs as written (in a temporary folder, headless)."""
import os
import re

import matplotlib

matplotlib.use("Agg")


def test_the_readmes_first_example_runs(tmp_path, monkeypatch):
    source = os.environ["FORCESIM_SOURCE_DIR"]
    with open(os.path.join(source, "python", "README.md"), encoding="utf-8") as f:
        code = re.findall(r"```python\n(.*?)```", f.read(), re.S)[0]
    code = code.replace('"scenarios/default.yaml"', repr(os.path.join(source, "scenarios", "default.yaml")))
    monkeypatch.chdir(tmp_path)
    namespace = {}
    exec(compile(code, "python/README.md", "exec"), namespace)
    assert os.path.getsize(tmp_path / "push.png") > 10000
    # the push (t = 2-4 s) is estimated: away from its onset and end, within 2 % of the true force
    steady = [k for k, t in enumerate(namespace["t"]) if 2.5 <= t <= 3.5]
    for k in steady:
        assert abs(namespace["f_hat"][k] - namespace["f_true"][k]) < 0.02 * namespace["f_true"][k]
