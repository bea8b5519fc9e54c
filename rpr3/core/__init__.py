"""Exact numbers and their grammar, designs, the position ideal, and the one conversion boundary."""
