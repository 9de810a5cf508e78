"""Top library layer: scenario matrices, runners, metrics and reports; drives pml_sumo."""
