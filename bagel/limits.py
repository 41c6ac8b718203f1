"""Documented limits on what a graph (or YAML) file may hold.

They protect a process that loads files it did not write (a shared results folder, a graph
from a colleague) against resource bombs: a huge file, a YAML alias bomb, a fan-out of
sub-graph files that expands to millions of nodes, or nesting deep enough to exhaust the
stack. A file over a limit is rejected with one line naming the file (and line) and the
limit. The c_bagel limits follow from how c_bagel reads a file (DESIGN.md section 3).

=========================  ==============  ================================================
limit                      value           what it bounds
=========================  ==============  ================================================
MAX_FILE_BYTES             8 MiB           size of one YAML file (graph or configuration)
MAX_YAML_VALUES            1,000,000       scalars, lists and mappings of one file, each
                                           alias counted with everything it repeats
MAX_YAML_DEPTH             100             nesting of lists and mappings in one file
MAX_GRAPH_NODES            20,000          nodes of a graph with every sub-graph instance
                                           expanded (what evaluating it costs)
MAX_SUBGRAPH_DEPTH         32              levels of sub-graphs inside sub-graphs
MAX_NAME_LENGTH            254             characters of a node, port or sub-graph file
                                           name (c_bagel truncates longer ones)
MAX_NODE_ID                2,147,483,647   node ids are 1 ... 2**31 - 1 (c_bagel reads ids
                                           with ``atol``; id 0 ends its evaluation)
=========================  ==============  ================================================
"""

from __future__ import annotations

__all__ = [
    "MAX_FILE_BYTES",
    "MAX_YAML_VALUES",
    "MAX_YAML_DEPTH",
    "MAX_GRAPH_NODES",
    "MAX_SUBGRAPH_DEPTH",
    "MAX_NAME_LENGTH",
    "MAX_NODE_ID",
]

#: Largest YAML file read, in bytes (the shipped graphs are below 50 KB).
MAX_FILE_BYTES = 8 * 1024 * 1024
#: Most YAML values (scalars, lists, mappings) one file may expand to, aliases included.
MAX_YAML_VALUES = 1_000_000
#: Deepest nesting of YAML lists and mappings.
MAX_YAML_DEPTH = 100
#: Most nodes of a graph with all its sub-graph instances expanded.
MAX_GRAPH_NODES = 20_000
#: Most levels of sub-graphs (a graph with a SUBGRAPH node has depth 1).
MAX_SUBGRAPH_DEPTH = 32
#: Longest node, port or sub-graph file name (c_bagel keeps 254 characters).
MAX_NAME_LENGTH = 254
#: Largest node id (ids start at 1).
MAX_NODE_ID = 2**31 - 1
