"""``python -m rpr3``: see :mod:`rpr3.cli`."""

import sys

from .cli import main

sys.exit(main())
