"""Documented limits on what a configuration may ask for (docs/config.md, "Limits").

A configuration from someone else (a shared results folder, a colleague's experiment) must
not be able to exhaust the machine: a value over a limit is an error naming the file, the
line and the key, before anything is allocated. The limits of the YAML file itself (size,
number of values with aliases expanded, nesting) are those of the one loader every
configuration goes through, :mod:`bagel.limits`, and are re-exported here so that this
module lists every limit a configuration meets.

=========================  ===========  ==========================================================
limit                      value        what it bounds
=========================  ===========  ==========================================================
MAX_POPULATION_SIZE        10,000       SABRE's ``population_size`` (and the sizes that cannot
                                        usefully exceed it: ``hall_of_fame_size``,
                                        ``target_species``, ``tournament_size``); one
                                        individual of the EASY4 CPG takes about 130 KB
MAX_ADDED_NODES            10,000       SABRE's ``structure.max_added_nodes`` per genome
MAX_KERNELS                100          SABRE's ``structure.max_kernels`` per joint
MAX_EPISODE_STEPS          150,000      physics steps of one locomotion episode
                                        (``MaxTime`` / ``PhysicsTimestep``: 300 s at the default
                                        2 ms); an episode records about 120 bytes per step
MAX_FILE_BYTES             8 MiB        size of one configuration file (bagel.limits)
MAX_YAML_VALUES            1,000,000    values of one file, each alias counted with what it
                                        repeats (bagel.limits): an alias bomb stops here
MAX_YAML_DEPTH             100          nesting of lists and mappings (bagel.limits)
=========================  ===========  ==========================================================
"""

from __future__ import annotations

from bagel.limits import MAX_FILE_BYTES, MAX_YAML_DEPTH, MAX_YAML_VALUES

__all__ = [
    "MAX_POPULATION_SIZE",
    "MAX_ADDED_NODES",
    "MAX_KERNELS",
    "MAX_EPISODE_STEPS",
    "MAX_FILE_BYTES",
    "MAX_YAML_VALUES",
    "MAX_YAML_DEPTH",
]

#: Most individuals per SABRE generation (about 130 KB each for the EASY4 CPG: 1.3 GB).
MAX_POPULATION_SIZE = 10_000
#: Most hidden nodes SABRE may add to one genome.
MAX_ADDED_NODES = 10_000
#: Most Gaussian kernels per joint pattern.
MAX_KERNELS = 100
#: Most physics steps of one locomotion episode (300 s at the default 2 ms step).
MAX_EPISODE_STEPS = 150_000

