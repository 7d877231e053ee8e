"""``python3 -m gaitlab.plot RUN_DIR [EXPERIMENT]``: see :func:`gaitlab.plot.main`."""
import sys

from . import main

sys.exit(main())
