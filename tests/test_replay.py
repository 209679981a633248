"""The 3D replay page, opened as a user opens it: from file:// in headless Chromium (WebGL through
SwiftShader), by tests/replay/check.mjs. The pages are robofmu's (`simulate --animate`, `animate`)
and one filled in here from the template, for what robofmu's runs do not show.

Each page must load with no console error and no network request; the arm moves between t = 0 and
t = T/2 while the background stays put; the tip the scene graph puts at T/2 (urdf-loader's
kinematics) is `robofmu inspect`'s x(q(T/2)) to 1e-5 m and projects onto the same pixel; the
scrubber, a click on the plot and playback move time. The bundled libraries (assets/replay/vendor.js,
LICENSES.txt) are what scripts/vendor-replay makes from the pinned lock file, byte for byte.
"""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conftest import Once, checked_run

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
ASSETS = REPO / "assets" / "replay"
CHECK = HERE / "replay" / "check.mjs"
CHROMIUM = Path("/usr/bin/chromium")
PLACEHOLDERS = ("/*ROBOFMU_VENDOR*/", "/*ROBOFMU_VIEWER*/", "/*ROBOFMU_DATA*/", "<!--ROBOFMU_LICENSES-->")

# A robot of urdf-loader's primitives (box, cylinder, sphere), a texture and a mesh the page does
# not hold: drawn without any request, the two files named in the page's messages. Its run
# (primitives_payload) starts at the joint's upper limit with the torque at its limit.
PRIMITIVES_URDF = """<?xml version="1.0"?>
<robot name="primitives">
  <material name="red"><color rgba="0.8 0.2 0.2 1"/></material>
  <link name="base">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><box size="0.2 0.2 0.1"/></geometry><material name="red"/></visual>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="0.34" effort="10" velocity="2"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0.2 0 0.1"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual>
      <origin xyz="0.2 0 0.1" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.03" length="0.4"/></geometry>
      <material name="wood"><color rgba="1 1 1 1"/><texture filename="package://nowhere/textures/wood.png"/></material>
    </visual>
    <visual><origin xyz="0.42 0 0.1"/><geometry><sphere radius="0.05"/></geometry></visual>
    <visual><geometry><mesh filename="package://nowhere/meshes/gone.stl"/></geometry></visual>
  </link>
  <joint name="flange" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0.47 0 0.1"/></joint>
  <link name="tool"/>
</robot>
"""


@pytest.fixture(scope="session")
def browser():
    """Node, Debian's Chromium and the pinned playwright-core: what `scripts/setup browser` installs."""
    missing = []
    if shutil.which("node") is None:
        missing.append("node")
    if not CHROMIUM.exists():
        missing.append(str(CHROMIUM))
    if not (ASSETS / "node_modules" / "playwright-core").is_dir():
        missing.append("assets/replay/node_modules (npm ci)")
    if missing:
        pytest.fail(f"{', '.join(missing)} missing: run `scripts/setup browser`", pytrace=False)


def fill_template(payload):
    """The page as robofmu writes it: each placeholder replaced once, in order."""
    # `<` only occurs in JSON strings, where \u003c is the same character: no `</script>` in it.
    data = json.dumps(payload).replace("<", "\\u003c")
    contents = [(ASSETS / "vendor.js").read_text(), (ASSETS / "viewer.js").read_text(), data,
                (ASSETS / "LICENSES.txt").read_text()]
    page, rest = "", (ASSETS / "template.html").read_text()
    for placeholder, content in zip(PLACEHOLDERS, contents):
        before, rest = rest.split(placeholder, 1)
        page += before + content
    return page + rest


def primitives_payload(inspect, urdf, duration=4.0, frames=41):
    """A run of PRIMITIVES_URDF written by hand: its joint along half a sine wave from 0.337 rad (0.003
    short of its limit) to 0.216 at T/2, the tip path from `robofmu inspect`, the torque from its
    limit (10 N m) at t = 0 to 0 at T/2, and no desired path (as from a CSV without xd columns)."""
    time = np.linspace(0.0, duration, frames)
    q = 0.4 * np.sin(np.pi * time / duration + 1.0)
    tips = [np.array(inspect(urdf, [angle], tip="tool")["tip_pose"])[:3, 3] for angle in q]
    return {
        "format": 1, "title": f"primitives: {duration:g} s by hand", "robot": "primitives", "urdf": PRIMITIVES_URDF,
        "base": "base", "tip": "tool", "meshes": {},
        "joints": [{"name": "turn", "lower": -1.5, "upper": 0.34, "tau_max": 10.0}],
        "time": time.tolist(), "q": [[angle] for angle in q], "tip_actual": [t.tolist() for t in tips],
        "tip_desired": None, "tip_error": None,
        "tau": [[v] for v in np.clip(12 * np.cos(np.pi * time / duration), -10, 10)], "messages": [],
    }


def payload_of(page):
    """The JSON payload of a page."""
    text = page.read_text()
    start = text.index('<script id="robofmu-replay" type="application/json">')
    start = text.index(">", start) + 1
    return json.loads(text[start:text.index("</script>", start)])


def q_at(payload, t):
    """The joint positions the page shows at t: linear between the frames about t."""
    time, q = np.array(payload["time"]), np.array(payload["q"], dtype=float)
    i = min(int(np.searchsorted(time, t, side="right")) - 1, len(time) - 1)
    if i == len(time) - 1:
        return q[i]
    alpha = (t - time[i]) / (time[i + 1] - time[i])
    return q[i] if alpha == 0 else q[i] + alpha * (q[i + 1] - q[i])


def run_check(page, tmp_path, points=()):
    """check.mjs's report of `page`, its screenshots in tmp_path."""
    shots = [tmp_path / f"{page.stem}_start.png", tmp_path / f"{page.stem}_middle.png"]
    result = checked_run(["node", CHECK, page, *shots, json.dumps([list(map(float, p)) for p in points])])
    return json.loads(result.stdout)


# The pages robofmu makes: the PUMA 560 by `simulate --animate` (no visuals: the page draws its
# kinematic tree), the UR5 and the Panda by `animate` of a run's CSV with example-robot-data's URDF
# (meshes found beside it). The UR5 runs robots/ur5.urdf, the same chain without the meshes.
ANIMATED = {"ur5": ("ur_description/urdf/ur5_robot.urdf", "tool0"),
            "panda": ("panda_description/urdf/panda.urdf", "panda_link8")}
ROBOTS = ["puma560", *ANIMATED, "primitives"]


@pytest.fixture(scope="module")
def replay(browser, robofmu, exported, inspect, erd_robots_dir, tmp_path_factory):
    """`replay(robot)` -> (payload, x at start and middle, check.mjs's report); each page is made and
    opened once."""
    folder = tmp_path_factory.mktemp("replay_pages")
    once = Once()

    def make(robot, page):
        if robot == "primitives":
            urdf = folder / "primitives.urdf"
            urdf.write_text(PRIMITIVES_URDF)
            page.write_text(fill_template(primitives_payload(inspect, urdf)))
        elif robot == "puma560":
            checked_run([robofmu, "simulate", exported(robot).systems["System"], "--animate", page])
        else:
            run = folder / f"{robot}.csv"
            checked_run([robofmu, "simulate", exported(robot).systems["System"], "--csv", run])
            urdf, tip = ANIMATED[robot]
            checked_run([robofmu, "animate", run, "--robot", erd_robots_dir / urdf, "--tip", tip, "-o", page])

    def opened(robot):
        page = folder / f"{robot}.html"
        make(robot, page)
        payload = payload_of(page)
        # x from the URDF the page holds, at the joint positions it shows.
        urdf = folder / f"{robot}_page.urdf"
        urdf.write_text(payload["urdf"])
        start = payload["time"][0]
        times = (start, start + (payload["time"][-1] - start) / 2)
        expected = [np.array(inspect(urdf, q_at(payload, t), tip=payload["tip"])["tip_pose"])[:3, 3]
                    for t in times]
        return payload, expected, run_check(page, folder, expected)

    return lambda robot: once(robot, lambda: opened(robot))


def panel_free_corners(report, size=32, inset=4):
    """(left, top, right, bottom) boxes at the corners of the 3D view that no panel covers."""
    width, height = report["viewport"]
    bottom = report["panels"]["bar"][1]
    corners = [(inset, inset), (width - inset - size, inset), (inset, bottom - inset - size),
               (width - inset - size, bottom - inset - size)]
    boxes = [(x, y, x + size, y + size) for x, y in corners]

    def overlaps(box, rect):
        return box[0] < rect[2] and rect[0] < box[2] and box[1] < rect[3] and rect[1] < box[3]

    return [box for box in boxes if not any(overlaps(box, rect) for rect in report["panels"].values())]


@pytest.mark.parametrize("robot", ROBOTS)
def test_the_page_loads_nothing_and_logs_no_error(replay, robot):
    payload, _, report = replay(robot)
    assert report["console_errors"] == [] and report["page_errors"] == []
    assert report["requests"] == [], "the page must load nothing"
    assert report["frames"] == len(payload["time"])


@pytest.mark.parametrize("robot", ROBOTS)
def test_the_scene_puts_the_tip_where_inspect_does(replay, robot):
    _, expected, report = replay(robot)
    for k, (seen, x) in enumerate(zip(report["at"], expected)):
        assert np.abs(np.array(seen["tip_world"]) - x).max() < 1e-5, (seen["time"], seen["tip_world"], x)
        # expected[k] was projected at the time of report["at"][k].
        assert np.abs(np.array(seen["tip_projected"]) - seen["projected"][k]).max() < 1.0


@pytest.mark.parametrize("robot", ROBOTS)
def test_the_arm_moves_and_the_background_stays(replay, robot):
    _, _, report = replay(robot)
    shots = [np.asarray(Image.open(seen["screenshot"]).convert("RGB")).astype(int) for seen in report["at"]]
    changed = np.abs(shots[0] - shots[1]).max(axis=2) > 0
    corners = panel_free_corners(report)
    assert corners, report["panels"]
    for left, top, right, bottom in corners:
        assert not changed[int(top):int(bottom), int(left):int(right)].any(), "the background moved"
    for seen in report["at"]:
        x, y = (int(round(v)) for v in seen["tip_projected"])
        near_tip = changed[max(0, y - 30):y + 30, max(0, x - 30):x + 30]
        assert near_tip.mean() > 0.05, f"the arm did not move near the tip at t = {seen['time']}"


def test_the_scrubber_the_plot_and_playback_move_time(replay):
    payload, _, report = replay("puma560")
    start, end = payload["time"][0], payload["time"][-1]
    scrubber = report["scrubber"]
    assert scrubber["time"] == pytest.approx(scrubber["set_to"]) and scrubber["time"] > start
    assert start + 0.3 * (end - start) < report["plot_click"]["time"] < start + 0.7 * (end - start)
    playback = report["playback"]
    moved = playback["to"] - playback["from"]
    assert 0.2 < moved <= playback["speed"] * playback["wall_s"] + 0.1, playback


@pytest.mark.parametrize("robot", ANIMATED)
def test_every_mesh_robofmu_found_is_drawn(replay, robot):
    payload, _, report = replay(robot)
    assert payload["meshes"]
    assert report["messages"] == payload["messages"], "the page looked for a mesh by another name"


def test_joints_near_a_limit_and_saturated_torques_are_marked(replay):
    _, _, report = replay("primitives")
    at_start, at_middle = (seen["joints"] for seen in report["at"])
    assert at_start == [{"near_limit": True, "saturated": True}]
    assert at_middle == [{"near_limit": False, "saturated": False}]


def test_files_the_page_does_not_hold_are_named_not_loaded(replay):
    _, _, report = replay("primitives")
    assert any("package://nowhere/meshes/gone.stl" in m for m in report["messages"]), report["messages"]
    assert any("package://nowhere/textures/wood.png" in m for m in report["messages"]), report["messages"]


def test_the_template_holds_each_placeholder_once_in_the_order_robofmu_fills_them():
    template = (ASSETS / "template.html").read_text()
    lines = template.splitlines()
    assert [lines.index(p) for p in PLACEHOLDERS] == sorted(lines.index(p) for p in PLACEHOLDERS)
    assert all(template.count(p) == 1 for p in PLACEHOLDERS)


def test_the_bundle_is_what_the_pinned_packages_make(browser, tmp_path):
    subprocess.run([REPO / "scripts" / "vendor-replay", "--out", tmp_path], check=True, capture_output=True)
    for name in ("vendor.js", "LICENSES.txt"):
        assert (tmp_path / name).read_bytes() == (ASSETS / name).read_bytes(), \
            f"assets/replay/{name} is not what scripts/vendor-replay makes: run it and commit the result"
