"""The searches of the locomotion benchmark: moved to :mod:`bolero_app.bench.methods`.

Kept so that ``run_locomotion.py`` and ``tune_start_gait.py`` import them as before.
"""

from bolero_app.bench.methods import *  # noqa: F403
from bolero_app.bench.methods import __all__  # noqa: F401
