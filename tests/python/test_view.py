"""The viewer (`fineplan view`) in a real browser: headless Chromium loads the
page of the default task, with and without its plan file, and of every task of
the corpus; the page builds its scene without a script error, draws every
primary state that `fineplan cspace` lists, and its screenshot is not blank.
Screenshots go to $FINEPLAN_SCREENSHOTS (default build/release/screenshots),
which tools/test.sh prints and keeps."""

import concurrent.futures
import glob
import json
import os
import re
import shutil
import struct
import subprocess
import tempfile
import zlib

import pytest

FINEPLAN = os.environ.get("FINEPLAN_BIN", "build/release/apps/fineplan")
SHOTS = os.environ.get("FINEPLAN_SCREENSHOTS", "build/release/screenshots")
CORPUS = sorted(p for p in glob.glob("tests/data/corpus/*.yaml") if not p.endswith(".expect.yaml"))
FLAGS = ["--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--disable-gpu-sandbox", "--hide-scrollbars", "--virtual-time-budget=20000"]


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    pytest.fail("no Chromium: apt-get install chromium (tools/deps.sh --dev installs it)")


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True, check=False, timeout=600)


def browse(*args):
    """Headless Chromium with a profile of its own (runs may be concurrent)."""
    with tempfile.TemporaryDirectory(prefix="fineplan-chromium-") as profile:
        return run(chromium(), *FLAGS, "--user-data-dir=" + profile, *args)


def fragment(path):
    """The "#..." of a page's address, or nothing."""
    return "#" + path.split("#", 1)[1] if "#" in path else ""


def body_attributes(html_path):
    """The <body> element's data- attributes after the page's scripts ran."""
    out = browse("--dump-dom", "file://" + os.path.abspath(html_path.split("#")[0]) + fragment(html_path))
    assert out.returncode == 0, out.stderr[-2000:]
    m = re.search(r"<body([^>]*)>", out.stdout)
    assert m, "no <body> in the dumped DOM"
    return dict(re.findall(r'data-([a-z-]+)="([^"]*)"', m.group(1)))


def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit non-interlaced PNG."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
            assert depth == 8 and interlace == 0 and colour in (2, 6)
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def coloured_fraction(path, left):
    """The fraction of the 3-D view's pixels (right of the panel) that are
    saturated colours, not the grey background or the panel's text."""
    width, height, ch, rows = png_pixels(path)
    coloured = total = 0
    for row in rows[::4]:
        for x in range(left, width, 4):
            r, g, b = row[x * ch], row[x * ch + 1], row[x * ch + 2]
            total += 1
            if max(r, g, b) - min(r, g, b) > 40:
                coloured += 1
    return coloured / total


def pixels_near(path, left, rgb):
    """How many pixels of the 3-D view are within 12 of the colour rgb."""
    width, height, ch, rows = png_pixels(path)
    count = 0
    for row in rows:
        for x in range(left, width):
            if all(abs(row[x * ch + k] - rgb[k]) <= 12 for k in range(3)):
                count += 1
    return count


def states_of(task):
    out = run(FINEPLAN, "cspace", task)
    assert out.returncode == 0, out.stderr
    return len(json.loads(out.stdout)["states"])


def view(task, name, *extra):
    os.makedirs(SHOTS, exist_ok=True)
    html = os.path.join(SHOTS, name + ".html")
    out = run(FINEPLAN, "view", task, "--html", html, *extra)
    assert out.returncode == 0, out.stderr
    return html


def screenshot(html, name):
    png = os.path.join(SHOTS, name + ".png")
    out = browse("--window-size=1400,900", "--screenshot=" + os.path.abspath(png),
                 "file://" + os.path.abspath(html.split("#")[0]) + fragment(html))
    assert out.returncode == 0 and os.path.exists(png), out.stderr[-2000:]
    return png


def check_page(task, html):
    a = body_attributes(html)
    check_attributes(a, states_of(task))
    return a


def check_attributes(a, n):
    """The page built its scene, with no script error, and drew all n states."""
    assert a.get("ready") == "1", a
    assert a.get("errors") == "0", a
    assert a.get("webgl") == "1", a
    assert int(a["states"]) == n
    # Every primary state has something drawn: a surface, a curve or a point.
    assert int(a["states-drawn"]) == n, a
    assert int(a["triangles"]) > 0 and int(a["curves"]) > 0


def test_the_default_task_with_its_plan(tmp_path):
    plan = tmp_path / "plan.json"
    out = run(FINEPLAN, "plan", "default", "--json", str(plan))
    assert out.returncode in (0, 3), out.stderr
    p = json.loads(plan.read_text())
    html = view("default", "default", "--plan", str(plan))
    a = check_page("default", html)
    assert int(a["plan-nodes"]) == len(p["nodes"]) + len(p["uncovered"])
    # The goal's state is the one whose DR and DC are drawn, at some orientations.
    goal = json.loads(run(FINEPLAN, "locate", "default", "50", "25", "0").stdout)
    assert a["focus"] == str(goal["state"]["id"])
    assert int(a["dr"]) > 0 and int(a["dc"]) > 0
    png = screenshot(html, "default")
    assert coloured_fraction(png, 320) > 0.05
    # A state, a node and an orientation chosen through the page's address
    # (the panel's handlers run): the node's arrows, from above.
    node = p["uncovered"][0] if p["uncovered"] else p["nodes"][0]
    node_id = node["node"] if "node" in node else node["id"]
    state = node["candidates"][0]
    chosen = html + "#view=top&state=%d&node=%d&phi=-10" % (state, node_id)
    b = body_attributes(chosen)
    assert b.get("errors") == "0" and b.get("ready") == "1", b
    assert b["state"] == str(state) and b["node"] == str(node_id) and b["view"] == "top"
    assert abs(float(b["slice"]) + 10) < 1e-9
    # The node's arrows at its candidates: the blocked node's colour, #ff6040.
    assert pixels_near(screenshot(chosen, "default_node"), 320, (0xFF, 0x60, 0x40)) > 50


def test_a_bad_plan_file_is_refused_and_nothing_is_written(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "fineplan-plan 1", "nodes": 5')
    html = tmp_path / "v.html"
    out = run(FINEPLAN, "view", "default", "--plan", str(bad), "--html", str(html))
    assert out.returncode == 2
    assert str(bad) in out.stderr and "not JSON" in out.stderr
    assert not html.exists()
    out = run(FINEPLAN, "view", "default", "--state", "100000", "--html", str(html))
    assert out.returncode == 2 and "--state" in out.stderr
    assert not html.exists()


def corpus_page(task):
    """What the browser shows of one corpus task's page (run in parallel)."""
    name = os.path.basename(task)[:-5]
    html = view(task, name, "--step", "2")
    return body_attributes(html), states_of(task), coloured_fraction(screenshot(html, name), 320)


@pytest.fixture(scope="module")
def corpus_pages():
    # The pages are independent: two at a time on CI's two cores.
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        return dict(zip(CORPUS, pool.map(corpus_page, CORPUS)))


@pytest.mark.parametrize("task", CORPUS, ids=[os.path.basename(p)[:-5] for p in CORPUS])
def test_every_corpus_task(task, corpus_pages):
    a, states, coloured = corpus_pages[task]
    check_attributes(a, states)
    assert coloured > 0.02
