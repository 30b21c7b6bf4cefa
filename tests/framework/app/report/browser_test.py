#!/usr/bin/env python3
"""report.html, comparison.html and batch.html in a real headless Chromium.

Runs reduced studies with the narrowgap command line, opens their pages from
file:// and drives them over the DevTools protocol (--remote-debugging-pipe:
NUL-separated JSON on fds 3 and 4). Checks: no console errors, exceptions or
network requests, the 3D canvas draws, the scrubber and "Frame the gap"
change the picture, the charts are drawn. Screenshots are kept in --out.

Exit 0 all passed, 1 a check failed, 77 skipped (no Chromium found).
Python 3 standard library only.
"""
import argparse
import base64
import fcntl
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse

SKIP = 77
REDUCED = ["parameters.theta_step=15", "parameters.n1=4", "parameters.n2=40", "parameters.threads=2"]


class Failure(Exception):
    pass


class Browser:
    """Chromium over --remote-debugging-pipe: commands on fd 3, replies on fd 4."""

    def __init__(self, binary, profile):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()

        def wire():  # in the child, before exec: the pipe ends become fds 3 and 4 (inheritable)
            high_r = fcntl.fcntl(to_child_r, fcntl.F_DUPFD, 10)  # out of the way of 3 and 4 first
            high_w = fcntl.fcntl(from_child_w, fcntl.F_DUPFD, 10)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        args = [binary, "--headless=new", "--no-sandbox", "--remote-debugging-pipe", "--user-data-dir=" + profile,
                "--no-first-run", "--no-default-browser-check", "--disable-extensions", "--hide-scrollbars",
                "--mute-audio", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1400,1000",
                "about:blank"]
        self.proc = subprocess.Popen(args, preexec_fn=wire, close_fds=False, stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=open(os.path.join(profile, "chromium.log"), "wb"))
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise Failure("no answer from Chromium in time")
            chunk = os.read(self.from_child, 1 << 20)
            if not chunk:
                raise Failure("Chromium closed the DevTools pipe (see chromium.log in the output folder)")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise Failure(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, session, timeout=60):
        deadline = time.time() + timeout
        seen = len(self.events)
        while True:
            for e in self.events[seen:]:
                if e.get("method") == method and e.get("sessionId") == session:
                    return e
            seen = len(self.events)
            self.events.append(self._read_message(deadline))

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except (Failure, OSError):
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


class Page:
    def __init__(self, browser, width=1400, height=1000):
        self.b = browser
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Page", "Network"):
            self.cmd(domain + ".enable")
        self.cmd("Emulation.setDeviceMetricsOverride", {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})
        self.first_event = len(browser.events)

    def cmd(self, method, params=None, timeout=60):
        return self.b.send(method, params, self.session, timeout)

    def open(self, path):
        url = "file://" + urllib.parse.quote(os.path.abspath(path))
        self.first_event = len(self.b.events)
        self.cmd("Page.navigate", {"url": url})
        self.b.wait_event("Page.loadEventFired", self.session)
        self.eval("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")

    def eval(self, expression):
        reply = self.cmd("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in reply:
            raise Failure(f"evaluating {expression[:60]!r}: {reply['exceptionDetails'].get('exception', {}).get('description', reply['exceptionDetails'])}")
        return reply["result"].get("value")

    def screenshot(self, file, clip_selector=None):
        params = {"format": "png", "captureBeyondViewport": clip_selector is None}
        if clip_selector:
            r = self.eval(f"(() => {{ const r = document.querySelector({json.dumps(clip_selector)}).getBoundingClientRect();"
                          " return [r.x + scrollX, r.y + scrollY, r.width, r.height]; })()")
            params["clip"] = {"x": r[0], "y": r[1], "width": r[2], "height": r[3], "scale": 1}
        else:
            h = self.eval("document.documentElement.scrollHeight")
            params["clip"] = {"x": 0, "y": 0, "width": 1400, "height": h, "scale": 1}
        data = base64.b64decode(self.cmd("Page.captureScreenshot", params)["data"])
        with open(file, "wb") as f:
            f.write(data)
        return data

    def problems(self):
        """Console errors, uncaught exceptions and network requests since open()."""
        out = []
        for e in self.b.events[self.first_event:]:
            if e.get("sessionId") != self.session:
                continue
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                out.append("exception: " + d.get("exception", {}).get("description", d.get("text", "?")))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.error: " + " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("log error: " + p["entry"].get("text", ""))
            elif m == "Network.requestWillBeSent":
                url = p.get("request", {}).get("url", "")
                if not url.startswith(("file:", "data:", "blob:", "about:")):
                    out.append("network request: " + url)
        return out


# Pixels of the 3D canvas unlike the background, and a fingerprint of the picture.
CANVAS_STATS = """(() => {
  const src = document.querySelector('#viewer canvas');
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height;
  const g = c.getContext('2d');
  g.drawImage(src, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  const bg = [0xe9, 0xed, 0xf3];
  let differ = 0;
  const cells = new Array(64 * 64).fill(0);
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 24) differ++;
    const p = i / 4, x = p % c.width, y = Math.floor(p / c.width);
    cells[Math.floor(y * 64 / c.height) * 64 + Math.floor(x * 64 / c.width)] += d[i] + 3 * d[i + 1] + 7 * d[i + 2];
  }
  return {width: c.width, height: c.height, differ: differ, total: d.length / 4, cells: cells};
})()"""


def changed_cells(a, b):
    return sum(1 for x, y in zip(a["cells"], b["cells"]) if x != y)


class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = []

    def expect(self, ok, what):
        if ok:
            self.passed += 1
            print(f"  ok   {what}")
        else:
            self.failed.append(what)
            print(f"  FAIL {what}")


def run(cmd, expect_codes):
    print("$ " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode not in expect_codes:
        print(r.stdout)
        raise Failure(f"exit status {r.returncode}, expected {expect_codes}")
    return r


def check_report(page, folder, out, tag, checks, planned):
    print(f"report.html of {tag}")
    page.open(os.path.join(folder, "report.html"))
    checks.expect(page.eval("typeof THREE === 'object' && THREE.REVISION") is not None, f"{tag}: three.js is inlined")
    checks.expect(page.eval("!!window.narrowgapReport"), f"{tag}: the page's script ran to its end")
    first = page.eval(CANVAS_STATS)
    checks.expect(first["width"] > 300 and first["height"] > 300, f"{tag}: the 3D canvas has a size ({first['width']}x{first['height']})")
    checks.expect(first["differ"] > 0.05 * first["total"], f"{tag}: the 3D canvas draws ({first['differ']} of {first['total']} pixels unlike the background)")
    frames = page.eval("Number(document.getElementById('scrubber').max) + 1")
    charts = page.eval("""(() => ({
      clearance: document.querySelectorAll('#clearance-chart svg path').length,
      clearanceData: Array.from(document.querySelectorAll('#clearance-chart svg path')).some(p => (p.getAttribute('d') || '').split('L').length > 2),
      angleBars: document.querySelectorAll('#angles-chart svg rect').length,
      angleSvgs: document.querySelectorAll('#angles-chart svg').length,
      summary: document.querySelectorAll('#summary tr').length,
      summaryText: document.getElementById('summary').textContent,
      alternatives: document.querySelectorAll('#alternatives tr[data-index]').length,
      status: document.getElementById('status-badge').textContent
    }))()""")
    checks.expect(charts["summary"] >= 5, f"{tag}: the summary table is filled ({charts['summary']} rows)")
    result_json = json.load(open(os.path.join(folder, "result.json")))
    if result_json.get("status") == "success":
        rula = result_json["ergonomics"]["rula"]
        checks.expect("RULA" in charts["summaryText"] and f"action level {rula['action_level']}" in charts["summaryText"],
                      f"{tag}: the summary shows RULA and its action level")
        checks.expect("inside the feet" in charts["summaryText"], f"{tag}: the summary shows the balance")
    reach = page.eval("""(() => { const b = window.narrowgapReport.viewer.reachBall;
      return b ? { r: b.geometry.boundingSphere ? b.geometry.boundingSphere.radius : (b.geometry.computeBoundingSphere(), b.geometry.boundingSphere.radius),
                   x: b.position.x, y: b.position.y, z: b.position.z } : null; })()""")
    result = json.load(open(os.path.join(folder, "result.json")))
    bound = result.get("sphere_path", {}).get("reach_bound")
    if bound:
        checks.expect(reach is not None and abs(reach["r"] - bound["radius"]) < 1e-3 * bound["radius"]
                      and abs(reach["x"] - bound["center"][0]) < 1e-6,
                      f"{tag}: the viewer draws the hand's reach ({reach} against {bound['radius']} mm at {bound['center']})")
    page.screenshot(os.path.join(out, f"{tag}-page.png"))
    if planned:
        checks.expect(frames >= 2, f"{tag}: the motion has {frames} configurations")
        checks.expect(charts["clearanceData"], f"{tag}: the clearance chart draws a line")
        checks.expect(charts["angleSvgs"] == 2 and charts["angleBars"] > 2, f"{tag}: the per-angle charts draw bars ({charts['angleBars']})")
        checks.expect(charts["alternatives"] >= 1, f"{tag}: alternatives listed ({charts['alternatives']})")
        checks.expect(charts["status"] == "success", f"{tag}: status badge reads success")
        page.eval("(() => { const s = document.getElementById('scrubber'); s.value = 0; s.dispatchEvent(new Event('input')); })()")
        start = page.eval(CANVAS_STATS)
        shot_start = page.screenshot(os.path.join(out, f"{tag}-viewer-start.png"), ".viewer-panel")
        page.eval("(() => { const s = document.getElementById('scrubber'); s.value = s.max; s.dispatchEvent(new Event('input')); })()")
        end = page.eval(CANVAS_STATS)
        shot_end = page.screenshot(os.path.join(out, f"{tag}-viewer-end.png"), ".viewer-panel")
        checks.expect(changed_cells(start, end) >= 3, f"{tag}: moving the scrubber moves the manikin ({changed_cells(start, end)} of 4096 cells changed)")
        checks.expect(shot_start != shot_end, f"{tag}: the two viewer screenshots differ")
        checks.expect(page.eval("document.getElementById('frame-label').textContent").startswith(f"configuration {frames} of"),
                      f"{tag}: the frame label follows the scrubber")
        page.eval("(() => { const s = document.getElementById('scrubber'); s.value = 0; s.dispatchEvent(new Event('input'));"
                  " document.getElementById('play').click(); })()")
        played = page.eval("new Promise(r => setTimeout(() => { const v = Number(document.getElementById('scrubber').value);"
                           " document.getElementById('play').click(); r(v); }, 400))")
        checks.expect(played > 0, f"{tag}: Play advances along the motion (at configuration {played + 1} after 0.4 s)")
        page.eval("(() => { const s = document.getElementById('scrubber'); s.value = s.max; s.dispatchEvent(new Event('input')); })()")
        page.eval("document.getElementById('frame-gap').click()")
        gap = page.eval(CANVAS_STATS)
        page.screenshot(os.path.join(out, f"{tag}-viewer-gap.png"), ".viewer-panel")
        checks.expect(changed_cells(end, gap) >= 100, f"{tag}: 'Frame the gap' moves the camera")
        if charts["alternatives"] >= 2:
            page.eval("document.querySelector('#alternatives tr[data-index=\"1\"]').click()")
            checks.expect(page.eval("document.getElementById('motion-select').value") == "1", f"{tag}: clicking an alternative shows it")
            page.eval("document.querySelector('#alternatives tr[data-index=\"0\"]').click()")
        page.eval("document.getElementById('frame-all').click()")
        page.screenshot(os.path.join(out, f"{tag}-page.png"))
    else:
        checks.expect(charts["status"] == "no plan", f"{tag}: status badge reads no plan")
        checks.expect(page.eval("document.getElementById('status-reason').textContent.length > 0"), f"{tag}: the reason is shown")
        page.screenshot(os.path.join(out, f"{tag}-viewer.png"), ".viewer-panel")
    problems = page.problems()
    for p in problems:
        print("    " + p)
    checks.expect(not problems, f"{tag}: no console errors, exceptions or network requests")


def screenshot_only(binary, report, png):
    profile = tempfile.mkdtemp(prefix="narrowgap-chromium-")
    browser = Browser(binary, profile)
    try:
        page = Page(browser, 1400, 1000)
        page.open(report)
        page.eval("document.getElementById('frame-gap').click()")
        # The top of the page: the header, the 3D view with the summary, and the two charts.
        bottom = page.eval("document.querySelector('.chart-panel').getBoundingClientRect().bottom + scrollY + 14")
        data = base64.b64decode(page.cmd("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": {"x": 0, "y": 0, "width": 1400, "height": bottom, "scale": 1}})["data"])
        with open(png, "wb") as f:
            f.write(data)
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    print(f"wrote {png}")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--narrowgap")
    ap.add_argument("--source", help="the source tree, for the shipped studies")
    ap.add_argument("--out", help="result folders and screenshots go here")
    ap.add_argument("--chromium", default=os.environ.get("NARROWGAP_CHROMIUM", ""))
    ap.add_argument("--screenshot", nargs=2, metavar=("REPORT_HTML", "PNG"),
                    help="only take a screenshot of a report, as for the README, and check nothing")
    args = ap.parse_args()
    binary = args.chromium or next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome") if shutil.which(n)), None)
    if not binary:
        print("SKIPPED: no Chromium found (install Debian's chromium: scripts/packages.txt), the browser checks did not run")
        return SKIP
    if args.screenshot:
        return screenshot_only(binary, *args.screenshot)
    if not (args.narrowgap and args.source and args.out):
        ap.error("--narrowgap, --source and --out are required")
    out = os.path.abspath(args.out)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    studies = os.path.join(args.source, "configs", "studies")
    sets = [a for s in REDUCED for a in ("--set", s)]
    run([args.narrowgap, "run", os.path.join(studies, "engine_bay_pipes.yaml"), "--out", os.path.join(out, "engine_bay_pipes"), "--quiet"] + sets, [0])
    run([args.narrowgap, "run", os.path.join(args.source, "tests", "data", "planner", "narrow_slot.yaml"), "--out",
         os.path.join(out, "narrow_slot"), "--quiet"] + sets, [3])
    run([args.narrowgap, "compare", os.path.join(studies, "engine_bay_pipes.yaml"), "--stacks", "fcl/ceres/ompl", "--runs", "2",
         "--out", os.path.join(out, "compare"), "--quiet"] + sets, [0])
    run([args.narrowgap, "batch", os.path.join(studies, "engine_bay_pipes.yaml"),
         os.path.join(args.source, "tests", "data", "planner", "narrow_slot.yaml"), "--seeds", "2",
         "--out", os.path.join(out, "batch"), "--quiet"] + sets, [0])

    checks = Checks()
    profile = tempfile.mkdtemp(prefix="narrowgap-chromium-")
    browser = Browser(binary, profile)
    try:
        version = browser.send("Browser.getVersion")
        print("browser: " + version.get("product", "?"))
        page = Page(browser)
        check_report(page, os.path.join(out, "engine_bay_pipes"), out, "engine_bay_pipes", checks, planned=True)
        check_report(page, os.path.join(out, "narrow_slot"), out, "narrow_slot", checks, planned=False)
        print("comparison.html")
        page.open(os.path.join(out, "compare", "comparison.html"))
        cmp = page.eval("""(() => ({
          rows: document.querySelectorAll('#stacks tr').length,
          runs: document.querySelectorAll('#runs tr').length,
          charts: document.querySelectorAll('.chart svg').length,
          points: document.querySelectorAll('#time-chart svg circle').length,
          links: Array.from(document.querySelectorAll('#runs a')).map(a => a.href)
        }))()""")
        checks.expect(cmp["rows"] == 2 and cmp["runs"] == 3, f"comparison: table of 1 stack and 2 runs ({cmp['rows'] - 1}, {cmp['runs'] - 1})")
        checks.expect(cmp["charts"] == 4 and cmp["points"] == 2, f"comparison: 4 charts, 2 timing points ({cmp['charts']}, {cmp['points']})")
        checks.expect(len(cmp["links"]) == 2 and all(os.path.exists(urllib.parse.unquote(u[len("file://"):])) for u in cmp["links"]),
                      "comparison: each run links to its report.html")
        page.screenshot(os.path.join(out, "comparison-page.png"))
        problems = page.problems()
        for p in problems:
            print("    " + p)
        checks.expect(not problems, "comparison: no console errors, exceptions or network requests")
        print("batch.html")
        page.open(os.path.join(out, "batch", "batch.html"))
        bat = page.eval("""(() => ({
          sections: document.querySelectorAll('#studies section').length,
          bars: document.querySelectorAll('#coverage-chart svg rect.bar, #coverage-chart svg rect[data-bar]').length +
                document.querySelectorAll('#coverage-chart svg rect').length,
          cases: document.querySelectorAll('#studies table:nth-of-type(2) tr').length,
          links: Array.from(document.querySelectorAll('#studies a')).map(a => a.href),
          summary: document.getElementById('batch-summary').textContent
        }))()""")
        checks.expect(bat["sections"] == 2, f"batch: a table per study ({bat['sections']})")
        checks.expect(bat["bars"] > 0, "batch: the coverage chart has bars")
        checks.expect(bat["cases"] == 6, f"batch: each study's 2 cases listed ({bat['cases'] - 2})")
        checks.expect(len(bat["links"]) == 4 and all(os.path.exists(urllib.parse.unquote(u[len("file://"):])) for u in bat["links"]),
                      f"batch: each case links to its report.html ({len(bat['links'])})")
        checks.expect("2 of 4 cases succeed" in bat["summary"], f"batch: the summary line ({bat['summary']})")
        page.screenshot(os.path.join(out, "batch-page.png"))
        problems = page.problems()
        for p in problems:
            print("    " + p)
        checks.expect(not problems, "batch: no console errors, exceptions or network requests")
    except Failure as e:
        checks.expect(False, str(e))
    finally:
        browser.close()
        shutil.copy(os.path.join(profile, "chromium.log"), os.path.join(out, "chromium.log"))
        shutil.rmtree(profile, ignore_errors=True)
    print(f"screenshots in {out}")
    print(f"{checks.passed} passed, {len(checks.failed)} failed")
    return 1 if checks.failed else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Failure as e:
        print("FAIL " + str(e))
        sys.exit(1)
