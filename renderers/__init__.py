"""Bottom layer: cameras and rasterisers of road polygons; knows nothing of towns, SUMO or agents.

Public API: `CameraConfig`, `Camera`, `RoadScene`, `MarkingLine`, `GreyLevels`, `MaskRenderer`,
`WorldRasterConfig` (heavy dependencies - numba, shapely, cv2 - load on first use).
"""
from .camera import CAMERA_MODES, Camera, CameraConfig
from .mask_renderer import RENDER_CLASSES, RENDER_PATHS, MaskRenderer
from .scene import MARKING_KINDS, GreyLevels, MarkingLine, RoadScene
from .world_raster import WorldRasterConfig

__all__ = ["CAMERA_MODES", "Camera", "CameraConfig", "MaskRenderer", "RENDER_CLASSES", "RENDER_PATHS",
           "MARKING_KINDS", "GreyLevels", "MarkingLine", "RoadScene", "WorldRasterConfig"]
