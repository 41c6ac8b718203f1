nodes:
- {id: 1, type: SUBGRAPH, name: me, subgraph_name: self_include.yml}
