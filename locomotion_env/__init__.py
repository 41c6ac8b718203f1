"""locomotion_env: the MuJoCo EASY4-like quadruped benchmark and the paper's fitness."""
