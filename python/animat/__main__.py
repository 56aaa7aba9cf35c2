"""`python -m animat` runs the command line."""

import sys

from animat.cli import main

sys.exit(main())
