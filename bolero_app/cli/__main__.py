"""Allow ``python -m bolero_app.cli``."""

from . import main

main()
