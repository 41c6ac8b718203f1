nodes:
- {id: 1, type: SUBGRAPH, name: a, subgraph_name: include_a.yml}
