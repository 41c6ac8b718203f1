"""Keep MuJoCo from writing ``MUJOCO_LOG.TXT`` into the user's current folder.

MuJoCo's default warning handler appends every warning to that file. Our
evaluations count warnings through ``MjData.warning`` and report them in the
metrics instead (a diverging simulation is a failed evaluation), so the file is
only clutter (DESIGN.md section 11, habit 15).
"""

from __future__ import annotations

import mujoco

__all__ = ["quiet_mujoco_log"]


def quiet_mujoco_log(console: bool = False) -> None:
    """Stop MuJoCo's log file; optionally silence its console messages too.

    Parameters
    ----------
    console : bool
        Also stop printing warnings on the console.
    """
    config = mujoco.MjLogConfig.get()
    config.logto_file = False
    if console:
        config.logto_console = False
    mujoco.MjLogConfig.set(config)
