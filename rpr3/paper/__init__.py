"""The paper's printed values, their check against the recomputation, and the paper's figures."""
