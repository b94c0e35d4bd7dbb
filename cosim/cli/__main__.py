"""`python -m cosim.cli`: the `cosim` command."""

import sys

from cosim.cli.command_line import main

sys.exit(main())
