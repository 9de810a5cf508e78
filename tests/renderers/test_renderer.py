"""Ego-view road-mask renderer: camera geometry, symmetry, the two render paths, SUMO adapter, goldens."""
from __future__ import annotations

import math
import os
import shutil
import subprocess
import zlib
from pathlib import Path

import numpy as np
import pytest
import shapely
from pml_sumo.renderers import Camera, CameraConfig, GreyLevels, MarkingLine, MaskRenderer, RoadScene
from pml_sumo.renderers.synthetic import grid_city_scene
from pml_sumo.renderers.world_raster import WorldRaster, road_union
from support.paths import GOLDEN

from pml_sumo.errors import ConfigError

HALF_W = 3.5   # half width of the test road, m


# ------------------------------------------------------------------------------------------------
# helpers
def straight_scene(markings: bool = False) -> RoadScene:
    road = np.array([[-50.0, -HALF_W], [3000.0, -HALF_W], [3000.0, HALF_W], [-50.0, HALF_W]])
    lines = (MarkingLine(np.array([[-50.0, 0.0], [3000.0, 0.0]]), "dashed"),
             MarkingLine(np.array([[-50.0, -3.2], [3000.0, -3.2]]), "solid")) if markings else ()
    return RoadScene((road,), lines)


def iou(a: np.ndarray, b: np.ndarray) -> float:
    union = np.logical_or(a, b).sum()
    return float(np.logical_and(a, b).sum() / union) if union else 1.0


def lane_poses(net, n: int, seed: int) -> np.ndarray:
    """Poses on random points of normal lanes, heading along the lane with some noise."""
    rng = np.random.default_rng(seed)
    lanes = [ln for e in net.getEdges() for ln in e.getLanes() if ln.allows("passenger")]
    out = []
    for _ in range(n):
        shape = np.asarray(lanes[rng.integers(len(lanes))].getShape(), dtype=float)[:, :2]
        i = rng.integers(len(shape) - 1)
        a, b = shape[i], shape[i + 1]
        p = a + rng.random() * (b - a)
        yaw = math.atan2(b[1] - a[1], b[0] - a[0]) + rng.normal(0.0, 0.15)
        out.append([p[0] + rng.normal(0, 0.5), p[1] + rng.normal(0, 0.5), yaw])
    return np.array(out)


def netconvert(directory: Path, name: str, nodes: str, edges: str, *extra: str) -> Path:
    import sumo

    binary = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
    binary = str(binary) if binary.is_file() else shutil.which("netconvert")
    (directory / f"{name}.nod.xml").write_text(f"<nodes>\n{nodes}\n</nodes>\n")
    (directory / f"{name}.edg.xml").write_text(f"<edges>\n{edges}\n</edges>\n")
    out = directory / f"{name}.net.xml"
    subprocess.run([binary, "-n", str(directory / f"{name}.nod.xml"), "-e", str(directory / f"{name}.edg.xml"),
                    "-o", str(out), "--no-turnarounds", "true", "--offset.disable-normalization", "true",
                    *extra], check=True, capture_output=True, text=True)
    return out


TEE_EDGES = """<edge id="ab" from="a" to="b" numLanes="2" width="3.5"/>
<edge id="ba" from="b" to="a" numLanes="2" width="3.5"/>
<edge id="bc" from="b" to="c" numLanes="1" width="3.5"/>
<edge id="cb" from="c" to="b" numLanes="1" width="3.5"/>
<edge id="bd" from="b" to="d" numLanes="1" width="3.5"/>
<edge id="db" from="d" to="b" numLanes="1" width="3.5"/>"""


def tee_nodes(mirror: bool = False) -> str:
    s = -1.0 if mirror else 1.0
    pts = {"a": (-120.0, 0.0), "b": (0.0, 0.0), "c": (120.0, 10.0), "d": (10.0, 120.0)}
    return "\n".join(f'<node id="{k}" x="{x:g}" y="{s * y:g}" type="priority"/>' for k, (x, y) in pts.items())


@pytest.fixture(scope="module")
def nets(tmp_path_factory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("nets")
    flat = '<node id="a" x="0" y="0"/>\n<node id="b" x="600" y="0"/>'
    graded = '<node id="a" x="0" y="0" z="0"/>\n<node id="b" x="600" y="0" z="30"/>'
    two_way = ('<edge id="ab" from="a" to="b" numLanes="1" width="3.5"/>\n'
               '<edge id="ba" from="b" to="a" numLanes="1" width="3.5"/>')
    return {
        "flat": netconvert(d, "flat", flat, two_way),
        "graded": netconvert(d, "graded", graded, two_way),
        "tee": netconvert(d, "tee", tee_nodes(), TEE_EDGES),
        "tee_mirrored": netconvert(d, "tee_mirrored", tee_nodes(True), TEE_EDGES, "--lefthand", "true"),
    }


# ------------------------------------------------------------------------------------------------
# camera model
def test_ground_point_projects_to_the_pixel_the_camera_model_says():
    h_m, pitch = 1.5, math.radians(12.0)
    cam = Camera(CameraConfig(width_px=160, height_px=160, height_m=h_m, pitch_deg=12.0, fov_deg=90.0))
    f = 80.0 / math.tan(math.radians(45.0))
    for dist in (2.0, 5.0, 12.0, 40.0):
        # straight ahead: the ray dips atan(h / d) below horizontal, i.e. that minus pitch below the axis
        v = 80.0 + f * math.tan(math.atan2(h_m, dist) - pitch)
        for lateral in (0.0, 1.0, -2.5):
            depth = dist * math.cos(pitch) + h_m * math.sin(pitch)      # along the optical axis
            u = 80.0 - f * lateral / depth                               # left of the ego -> left in image
            got = cam.project_ground(np.array([[dist, lateral]]))[0]
            if lateral == 0.0:
                assert got[1] == pytest.approx(v, abs=1e-9)
            assert got[0] == pytest.approx(u, abs=1e-9)
            back = cam.image_to_ground_points(got[None])[0]
            assert back == pytest.approx([dist, lateral], abs=1e-9)
    # the pixel-centre ground points are the inverse of the projection
    uv = cam.project_ground(cam.ground_points_m)
    idx = cam.ground_pixel_index
    np.testing.assert_allclose(uv, np.column_stack([idx % 160 + 0.5, idx // 160 + 0.5]), atol=1e-6)
    assert cam.horizon_v == pytest.approx(80.0 - f * math.tan(pitch))
    assert (idx // 160 + 0.5 > cam.horizon_v).all()


def test_a_ground_patch_lights_the_predicted_pixel():
    cam = Camera(CameraConfig(width_px=96, height_px=96))
    for target in (np.array([9.0, 1.3]), np.array([4.0, -1.1]), np.array([25.0, 6.0])):
        u, v = cam.project_ground(target[None])[0]
        col, row = int(u), int(v)
        centre = cam.image_to_ground_points(np.array([[col + 0.5, row + 0.5]]))[0]
        # exact path: a 10 x 6 cm patch around the pixel centre's ground point lights that pixel only
        tiny = RoadScene((centre + np.array([[-0.05, -0.03], [0.05, -0.03], [0.05, 0.03], [-0.05, 0.03]]),))
        mask = MaskRenderer(tiny, cam).render(np.zeros((1, 3)), path="exact")[0]
        assert mask[row, col] == 255 and (mask > 0).sum() == 1
        # fast path (0.5 m raster): a 2 m square centred there lights the pixel, centred on it
        big = RoadScene((centre + np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]),))
        mask = MaskRenderer(big, cam).render(np.zeros((1, 3)))[0]
        rows, cols = np.nonzero(mask)
        assert mask[row, col] == 255
        assert abs(np.median(cols) + 0.5 - u) < 1.5


def test_camera_config_validation_names_the_bad_value():
    with pytest.raises(ConfigError, match="fisheye"):
        CameraConfig(mode="fisheye")
    with pytest.raises(ConfigError, match="width_px=0"):
        CameraConfig(width_px=0)
    with pytest.raises(ConfigError, match="pitch_deg=-60"):
        CameraConfig(pitch_deg=-60.0)
    with pytest.raises(ConfigError, match="zoom"):
        CameraConfig.from_mapping({"zoom": 2})
    assert CameraConfig.from_mapping({"width_px": 32, "height_px": 32}).width_px == 32
    assert CameraConfig.paper().width_px == 160


def test_renderer_rejects_bad_inputs():
    scene = straight_scene()
    with pytest.raises(ConfigError, match="sky"):
        MaskRenderer(scene, classes=("road", "sky"))
    with pytest.raises(ConfigError, match="raytrace"):
        MaskRenderer(scene, path="raytrace")
    r = MaskRenderer(scene)
    with pytest.raises(ConfigError, match=r"\(B, 3\)"):
        r.render(np.zeros(3))
    with pytest.raises(ConfigError, match="not finite"):
        r.render(np.array([[0.0, np.nan, 0.0]]))
    with pytest.raises(ConfigError, match="at least 3 points"):
        RoadScene((np.zeros((2, 2)),))
    with pytest.raises(ConfigError, match="zigzag"):
        MarkingLine(np.zeros((2, 2)), "zigzag")
    with pytest.raises(ConfigError, match="300"):
        GreyLevels(road=300)


# ------------------------------------------------------------------------------------------------
# symmetry and geometry of the image
@pytest.mark.parametrize("path", ["fast", "exact"])
def test_centred_straight_road_is_symmetric_and_edges_meet_at_horizon(path):
    cam = Camera(CameraConfig(width_px=160, height_px=160))
    mask = MaskRenderer(straight_scene(), cam).render(np.zeros((1, 3)), path=path)[0] > 0
    assert (mask != mask[:, ::-1]).sum() <= 2
    assert not mask[: int(math.ceil(cam.horizon_v)) - 1].any()
    rows, left, right = [], [], []
    for v in range(int(cam.horizon_v) + 4, 160):
        cols = np.flatnonzero(mask[v])
        if len(cols) and cols[0] > 0 and cols[-1] < 159:
            rows.append(v + 0.5)
            left.append(cols[0])
            right.append(cols[-1] + 1.0)
    assert len(rows) > 30
    al, bl = np.polyfit(rows, left, 1)
    ar, br = np.polyfit(rows, right, 1)
    v_meet = (br - bl) / (al - ar)
    assert v_meet == pytest.approx(cam.horizon_v, abs=0.75)
    assert al * v_meet + bl == pytest.approx(80.0, abs=0.75)
    # road width in the bottom row: the road edges at +-3.5 m sit outside the view there
    assert mask[-1].all()


@pytest.mark.parametrize("path", ["fast", "exact"])
def test_mirrored_pose_on_mirrored_scene_gives_mirrored_mask(path):
    scene = grid_city_scene(400.0, block_m=80.0, arterial_every=2)
    mirrored = scene.mirrored()
    rng = np.random.default_rng(3)
    poses = np.column_stack([rng.uniform(20, 380, 12), rng.choice([0.0, 80.0, 160.0], 12) + rng.normal(0, 1.5, 12),
                             rng.normal(0, 0.4, 12)])
    flip = poses * np.array([1.0, -1.0, -1.0])
    for classes in (("road",), ("road", "markings")):
        a = MaskRenderer(scene, CameraConfig(), classes=classes).render(poses, path=path)
        b = MaskRenderer(mirrored, CameraConfig(), classes=classes).render(flip, path=path)
        assert (a != b[:, :, ::-1]).mean() < (0.001 if path == "exact" else 0.003)


def test_mirrored_sumo_network_gives_mirrored_masks(nets):
    from pml_sumo.views.road_scene import road_scene_from_net

    scene = road_scene_from_net(nets["tee"])
    mirrored = road_scene_from_net(nets["tee_mirrored"])
    poses = np.array([[-60.0, -1.75, 0.0], [-20.0, -4.0, 0.1], [-5.0, 2.0, 1.2], [50.0, 3.0, -0.05], [3.0, 60.0, -1.5]])
    flip = poses * np.array([1.0, -1.0, -1.0])
    for classes in (("road",), ("road", "markings")):
        a = MaskRenderer(scene, CameraConfig(), classes=classes).render(poses)
        b = MaskRenderer(mirrored, CameraConfig(), classes=classes).render(flip)
        assert (a != b[:, :, ::-1]).mean() < 0.005


def test_steady_grade_renders_like_flat_road(nets):
    from pml_sumo.views.road_scene import road_scene_from_net

    flat, graded = road_scene_from_net(nets["flat"]), road_scene_from_net(nets["graded"])
    poses = np.array([[50.0, -1.6, 0.0], [300.0, -1.75, 0.02], [400.0, 1.75, math.pi]])
    a = MaskRenderer(flat, CameraConfig()).render(poses)
    b = MaskRenderer(graded, CameraConfig()).render(poses)
    np.testing.assert_array_equal(a, b)
    assert (a[0] > 0).mean() > 0.2


def test_road_scene_from_net_lanes_junctions_and_markings(nets, tmp_path):
    from pml_sumo.errors import NetworkFileError
    from pml_sumo.views.road_scene import road_scene_from_net

    flat = road_scene_from_net(nets["flat"])
    kinds = sorted(m.kind for m in flat.markings)
    assert kinds == ["solid", "solid", "solid"]           # two edge lines, one shared centre line
    mean_y = sorted(float(m.points_m[:, 1].mean()) for m in flat.markings)
    inset = flat.marking_width_m / 2.0 + 0.1
    np.testing.assert_allclose(mean_y, [-3.5 + inset, 0.0, 3.5 - inset], atol=1e-6)
    union = road_union(flat)
    xmin, ymin, xmax, ymax = union.bounds
    assert (ymin, ymax) == pytest.approx((-3.5, 3.5), abs=1e-6) and xmax - xmin > 590.0
    tee = road_scene_from_net(nets["tee"])
    dashed = [m for m in tee.markings if m.kind == "dashed"]
    assert len(dashed) == 2                                  # between the two lanes of ab and of ba
    for m in dashed:
        assert abs(abs(m.points_m[:, 1].mean()) - 3.5) < 0.01  # the border between 3.5 m lanes
    # junction area and internal lanes fill the T: the junction centre is road
    assert road_union(tee).contains(shapely.Point(0.0, 0.0))
    with pytest.raises(NetworkFileError, match="does not exist"):
        road_scene_from_net(tmp_path / "missing.net.xml")


# ------------------------------------------------------------------------------------------------
# the two paths agree
def _agreement(scene: RoadScene, poses: np.ndarray, size: int, classes: tuple[str, ...]) -> tuple[float, float, float]:
    r = MaskRenderer(scene, CameraConfig(width_px=size, height_px=size), classes=classes)
    fast, exact = r.render(poses), r.render(poses, path="exact")
    # per frame, over frames whose road covers at least 2.5 % of the image (on a sliver of road a
    # few edge pixels swing the IoU)
    enough = 0.025 * fast[0].size
    per_frame = min((iou(f > 0, e > 0) for f, e in zip(fast, exact) if (e > 0).sum() >= enough), default=1.0)
    paint = iou(fast == r.grey.marking, exact == r.grey.marking) if "markings" in classes else 1.0
    return iou(fast > 0, exact > 0), per_frame, paint


def _towns() -> list[str]:
    try:
        from pml_sumo.towns.town import known_towns
    except ImportError:
        return []
    return known_towns()


@pytest.mark.parametrize("town", _towns())
def test_fast_and_exact_paths_agree_on_every_town(town):
    from pml_sumo.towns.town import load_town
    from pml_sumo.views.road_scene import road_scene_from_net

    t = load_town(town)
    scene = road_scene_from_net(t.net)
    poses = lane_poses(t.net, 40, seed=zlib.crc32(town.encode()))  # hash() of a str varies per process
    for size, classes in ((64, ("road",)), (160, ("road",)), (64, ("road", "markings"))):
        overall, worst, paint = _agreement(scene, poses, size, classes)
        assert overall >= 0.98, (town, size, classes, overall)
        assert worst >= 0.95, (town, size, classes, worst)
        assert paint >= 0.9, (town, size, classes, paint)


def test_fast_and_exact_paths_agree_on_tiny_network_and_grid_city(nets):
    from pml_sumo.views.road_scene import road_scene_from_net

    tee = road_scene_from_net(nets["tee"])
    import sumolib

    poses = lane_poses(sumolib.net.readNet(str(nets["tee"]), withInternal=True), 12, seed=5)
    overall, worst, paint = _agreement(tee, poses, 64, ("road", "markings"))
    assert overall >= 0.98 and worst >= 0.95 and paint >= 0.9
    city = grid_city_scene(600.0)
    rng = np.random.default_rng(2)
    poses = np.column_stack([rng.uniform(0, 600, 10), rng.choice([100.0, 200.0, 500.0], 10), rng.normal(0, 0.5, 10)])
    overall, worst, paint = _agreement(city, poses, 96, ("road", "markings"))
    assert overall >= 0.98 and worst >= 0.95 and paint >= 0.9


def test_world_raster_road_test_matches_polygons():
    scene = grid_city_scene(500.0, block_m=70.0)
    raster = WorldRaster(scene)
    union = road_union(scene)
    rng = np.random.default_rng(0)
    pts = rng.uniform(-10, 510, (20000, 2))
    got = raster.road_at(pts)
    want = shapely.contains_xy(union, pts[:, 0], pts[:, 1])
    near_edge = shapely.distance(shapely.points(pts), union.boundary) < 0.01
    assert (got != want)[~near_edge].sum() == 0
    assert want.mean() > 0.1


def test_prepared_geometry_is_small():
    # a 1 x 1 km dense grid city (streets every 100 m): 25 of these make the 5 x 5 km benchmark city
    scene = grid_city_scene(1000.0)
    road = WorldRaster(scene)
    marks = WorldRaster(scene, markings=True)
    assert road.nbytes < 2.0e6
    assert marks.nbytes < 2.0e6


# ------------------------------------------------------------------------------------------------
# classes, vehicles, BEV
def test_grey_levels_per_class():
    scene = straight_scene(markings=True)
    pose = np.array([[0.0, 1.75, 0.0]])
    road_only = MaskRenderer(scene).render(pose)[0]
    assert set(np.unique(road_only)) == {0, 255}
    with_marks = MaskRenderer(scene, classes=("road", "markings")).render(pose)[0]
    assert set(np.unique(with_marks)) == {0, 160, 255}
    np.testing.assert_array_equal(road_only > 0, with_marks > 0)   # paint lies on the road
    custom = MaskRenderer(scene, classes=("road", "markings"), grey=GreyLevels(road=100, marking=200))
    assert set(np.unique(custom.render(pose)[0])) == {0, 100, 200}


@pytest.mark.parametrize("path", ["fast", "exact"])
def test_vehicles_are_drawn_in_front_and_not_behind(path):
    scene = straight_scene()
    r = MaskRenderer(scene, CameraConfig(width_px=96, height_px=96), classes=("road", "vehicles"), path=path)
    ego = np.array([[0.0, 0.0, 0.0]])
    ahead = np.array([[12.0, 0.0, 0.0, 4.5, 1.8]])
    img = r.render(ego, vehicles=ahead)[0]
    ys, xs = np.nonzero(img == r.grey.vehicle)
    assert len(ys) > 30
    assert abs(xs.mean() - 47.5) < 2.0                         # centred
    foot = r.camera.project_ground(np.array([[12.0 - 2.25, 0.0]]))[0]
    assert ys.max() == pytest.approx(foot[1], abs=1.5)          # stands on the ground at its rear
    assert (r.render(ego, vehicles=np.array([[-10.0, 0.0, 0.0, 4.5, 1.8]]))[0] == r.grey.vehicle).sum() == 0
    per_pose = r.render(np.zeros((2, 3)), vehicles=[ahead, np.zeros((0, 5))])
    assert (per_pose[0] == r.grey.vehicle).any() and not (per_pose[1] == r.grey.vehicle).any()
    road_only = MaskRenderer(scene, CameraConfig(width_px=96, height_px=96), path=path)
    assert set(np.unique(road_only.render(ego, vehicles=ahead))) == {0, 255}   # class off: ignored


def test_bev_camera_shows_road_band_to_scale():
    cam = CameraConfig(mode="bev", width_px=80, height_px=80, bev_ahead_m=40.0, bev_behind_m=0.0, bev_half_width_m=20.0)
    r = MaskRenderer(straight_scene(), cam, classes=("road", "vehicles"))
    for path in ("fast", "exact"):
        img = r.render(np.array([[100.0, 0.0, 0.0]]), vehicles=np.array([[110.0, 0.0, 0.0, 4.0, 2.0]]), path=path)[0]
        road = img > 0
        assert (np.flatnonzero(road.any(axis=0)) == np.arange(33, 47)).all()   # 7 m at 2 px/m, centred
        assert road[:, 33:47].all()
        assert (img == r.grey.vehicle).sum() == 8 * 4                        # 4 m x 2 m at 2 px/m
    turned = r.render(np.array([[100.0, 0.0, math.pi / 2]]))[0] > 0     # facing north: road crosses
    assert (np.flatnonzero(turned.any(axis=1)) == np.arange(73, 80)).all()   # its near 3.5 m, ahead only
    assert turned[73:80].all()


def test_with_camera_shares_prepared_geometry():
    r = MaskRenderer(straight_scene()).prepare()
    other = r.with_camera(CameraConfig.paper())
    assert other.raster is r.raster and other.shape == (160, 160)
    assert r.nbytes > 0


# ------------------------------------------------------------------------------------------------
# goldens on a committed tiny network
GOLDEN_CASES = {
    "tee_road_64": (CameraConfig(), ("road",)),
    "tee_markings_96": (CameraConfig(width_px=96, height_px=96), ("road", "markings")),
    "tee_bev_96": (CameraConfig(mode="bev", width_px=96, height_px=96, bev_ahead_m=48.0, bev_behind_m=0.0,
                                bev_half_width_m=24.0), ("road", "markings")),
}
GOLDEN_POSES = np.array([[-60.0, -1.75, 0.0], [-12.0, -5.25, 0.05], [-3.0, -2.0, 0.9], [3.0, 40.0, -1.6]])


def _golden_strip(name: str, path: str) -> np.ndarray:
    from pml_sumo.views.road_scene import road_scene_from_net

    cam, classes = GOLDEN_CASES[name]
    scene = road_scene_from_net(GOLDEN / "tee.net.xml")
    masks = MaskRenderer(scene, cam, classes=classes).render(GOLDEN_POSES, path=path)
    return np.concatenate(list(masks), axis=1)      # (H, 4 W)


@pytest.mark.parametrize("name", sorted(GOLDEN_CASES))
def test_golden_masks(name):
    import cv2

    file = GOLDEN / f"{name}.png"
    fast = _golden_strip(name, "fast")
    if os.environ.get("PML_SUMO_UPDATE_GOLDEN"):
        cv2.imwrite(str(file), fast)
    golden = cv2.imread(str(file), cv2.IMREAD_UNCHANGED)
    assert golden is not None, f"missing golden {file}; run with PML_SUMO_UPDATE_GOLDEN=1"
    assert golden.shape == fast.shape
    assert (golden != fast).mean() <= 0.002
    assert (golden != _golden_strip(name, "exact")).mean() <= 0.006
