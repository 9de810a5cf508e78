"""The only layer that imports libsumo."""
