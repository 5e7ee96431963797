"""Soft Actor-Critic from three libraries on the gymnasium vector env: the shared harness and one runner per
library, driven by benchmarks/offpolicy_libraries.py."""
