"""sabre: SABRE-style evolution of BAGEL graph structure and parameters, on DEAP."""
