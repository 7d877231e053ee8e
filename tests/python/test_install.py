"""The install rule: `cmake --install <build> --component python` puts a package that Debian's
python3 imports without the build tree (here into a DESTDIR, not the system)."""
import os
import subprocess
import sys

import pytest

BUILD = os.environ.get("GAITLAB_BINARY_DIR")


@pytest.mark.skipif(not BUILD, reason="needs GAITLAB_BINARY_DIR (set by CTest)")
def test_the_installed_package_imports_outside_the_build_tree(tmp_path):
    env = dict(os.environ, DESTDIR=str(tmp_path))
    subprocess.run(["cmake", "--install", BUILD, "--component", "python"], env=env, check=True,
                   capture_output=True)
    found = [root for root, dirs, files in os.walk(tmp_path) if "__init__.py" in files
             and os.path.basename(root) == "gaitlab"]
    assert len(found) == 1, found
    site = os.path.dirname(found[0])
    assert "dist-packages" in site or "site-packages" in site
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = site
    out = subprocess.run([sys.executable, "-c",
                          "import gaitlab; print(gaitlab.__file__); "
                          "print(gaitlab.models.VanDerPol().params)"],
                         env=env, cwd=tmp_path, capture_output=True, text=True, check=True)
    assert out.stdout.startswith(str(tmp_path)) and "'mu': 0.2" in out.stdout
