"""Allow ``python -m bolero_core.cli``."""

from . import main

main()
