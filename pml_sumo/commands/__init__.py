"""Subcommands of the pml-sumo command line."""
