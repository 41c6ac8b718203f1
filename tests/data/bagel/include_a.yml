nodes:
- {id: 1, type: SUBGRAPH, name: b, subgraph_name: include_b.yml}
