"""Agents sharing one interface, registered by name."""
