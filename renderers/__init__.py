"""Bottom layer: cameras and rasterisers of road polygons; knows nothing of towns, SUMO or agents."""
