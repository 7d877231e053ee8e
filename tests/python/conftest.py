"""pytest set-up of the Python suite: run by CTest with PYTHONPATH at <build>/python (one CTest
test per file, tests/CMakeLists.txt)."""
import os
import sys

import pytest

# Ctrl-C and thread tests assume a real interpreter; nothing to configure beyond the path.
SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture
def source_dir():
    return SOURCE_DIR


def pytest_report_header(config):
    import gaitlab
    return f"gaitlab {gaitlab.__version__} from {os.path.dirname(gaitlab.__file__)}; {sys.executable}"


def pytest_sessionfinish(session, exitstatus):
    """Exit code 77 (CTest's SKIP_RETURN_CODE) when every test of the file was skipped: an
    optional package is absent."""
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is None or exitstatus not in (0, 5):  # 5: the module itself was skipped
        return
    if reporter.stats.get("skipped") and not reporter.stats.get("passed"):
        session.exitstatus = 77
