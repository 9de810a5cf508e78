"""The driving core: vehicle dynamics, reference lines, the stepping core that drives egos, episodes."""
