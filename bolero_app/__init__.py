"""bolero_app: the application layer of pybolero (DESIGN.md section 2).

Everything a user runs lives here: the ``bolero`` command line (:mod:`bolero_app.cli`),
locomotion evolution runs with their results folders, plots and reports
(:mod:`bolero_app.evolution`). It sits on top of ``sabre`` and ``locomotion_env``, which
sit on ``bolero_core``, ``bagel`` and ``bolero_data``; nothing below imports it.
"""

__all__: list[str] = []
