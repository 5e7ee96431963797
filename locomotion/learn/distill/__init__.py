"""Learning from a trained policy: the DAgger student (`distill`) and RMA's encoder and adaptation (`adapt`)."""
