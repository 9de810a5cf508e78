"""Figures and videos: town maps, trajectories, decision videos."""
