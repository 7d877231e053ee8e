"""pytest set-up of the Python suite: run by CTest with PYTHONPATH at <build>/python (one CTest
test per file, tests/CMakeLists.txt)."""
import os
import signal
import subprocess
import sys
import time

import pytest

# Ctrl-C and thread tests assume a real interpreter; nothing to configure beyond the path.
SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture
def source_dir():
    return SOURCE_DIR


def interrupt_after_start(code, wait):
    """Runs `code` in a fresh interpreter; once it prints 'start', waits `wait` seconds and sends
    SIGINT. Returns (its stdout after 'start', seconds from the signal to its exit)."""
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "start"
    time.sleep(wait)
    t0 = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    return out, time.perf_counter() - t0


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
