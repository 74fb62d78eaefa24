"""OmniXtreme reproduction library: G1 model, motions, simulation, policies, evaluation."""
