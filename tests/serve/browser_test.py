#!/usr/bin/env python3
"""A person finishes an episode from the page of `workcell serve`, in headless Chromium.

Starts `workcell serve JOB --human WORKER` on a free port, opens the page in Chromium (driven over the
DevTools protocol on a pipe, so nothing beyond Python's standard library is needed), checks that the
Gantt chart is drawn, presses the page's "done" button for each task the person is given until the
episode ends, checks that the episode succeeded and wrote its outputs, and that a screenshot of the page
is not blank.

usage: browser_test.py WORKCELL CHROMIUM JOB WORKER SCREENSHOT.png
CHROMIUM is a path or a name looked up on PATH.
"""
import base64
import json
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time
import zlib


class Browser:
    """Chromium with --remote-debugging-pipe: requests on fd 3, answers on fd 4, each ending in NUL."""

    def __init__(self, chromium, profile):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        os.set_inheritable(to_child_r, True)
        os.set_inheritable(from_child_w, True)

        def fds():
            # copied out of the way first, since either end may itself be 3 or 4
            r, w = os.dup(to_child_r), os.dup(from_child_w)
            os.dup2(r, 3)
            os.dup2(w, 4)

        self.proc = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
             "--no-first-run", "--no-default-browser-check", "--disable-extensions", "--disable-dev-shm-usage",
             "--user-data-dir=" + profile, "--window-size=1280,900", "about:blank"],
            preexec_fn=fds, pass_fds=(3, 4, to_child_r, from_child_w),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.session = None

    def send(self, method, params=None, session=True):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self.to_child, json.dumps(msg).encode() + b"\0")
        while True:
            while b"\0" not in self.buffer:
                if not select.select([self.from_child], [], [], 30)[0]:
                    raise RuntimeError("chromium did not answer %s within 30 s" % method)
                chunk = os.read(self.from_child, 1 << 16)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe")
                self.buffer += chunk
            raw, self.buffer = self.buffer.split(b"\0", 1)
            answer = json.loads(raw)
            if answer.get("id") == self.next_id:
                if "error" in answer:
                    raise RuntimeError(method + ": " + json.dumps(answer["error"]))
                return answer.get("result", {})

    def open(self, url):
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True},
                                 session=False)["sessionId"]
        self.send("Page.enable")
        self.send("Runtime.enable")
        self.send("Page.navigate", {"url": url})

    def eval(self, expression):
        result = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True})
        if "exceptionDetails" in result:
            raise RuntimeError("page script failed: " + json.dumps(result["exceptionDetails"]))
        return result["result"].get("value")

    def screenshot(self):
        return base64.b64decode(self.send("Page.captureScreenshot", {"format": "png"})["data"])

    def close(self):
        try:
            self.send("Browser.close", session=False)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def png_pixels(data):
    """(width, height, rows of RGB(A) bytes) of an 8-bit PNG without interlacing."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        n = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, color = (int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big"),
                                           body[8], body[9])
            assert depth == 8 and color in (2, 6), "expected 8-bit RGB or RGBA"
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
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


def not_blank(data):
    """A screenshot shows something: many colours, and a good share of pixels unlike the background."""
    width, height, channels, rows = png_pixels(data)
    colours, background, differing = set(), rows[0][:3], 0
    for y in range(0, height, 3):
        row = rows[y]
        for x in range(0, width, 3):
            px = row[x * channels:x * channels + 3]
            colours.add(px)
            differing += px != background
    share = differing / ((height // 3 + 1) * (width // 3 + 1))
    return len(colours) > 50 and share > 0.05, len(colours), share


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    workcell, chromium, job, worker, shot_path = sys.argv[1:6]
    found = shutil.which(chromium)
    if not found:
        sys.exit("browser test: no '%s' on PATH; install Debian's chromium (scripts/test.sh does)" % chromium)
    chromium = found
    work = tempfile.mkdtemp(prefix="workcell-browser-")
    out = os.path.join(work, "out")
    server = subprocess.Popen([workcell, "serve", job, "--executor", "nominal", "--human", worker, "--port", "0",
                               "--speed", "25", "--out", out, "--linger", "60"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    browser = None
    try:
        if not select.select([server.stdout], [], [], 30)[0]:
            raise RuntimeError("serve printed no address within 30 s")
        first = server.stdout.readline()
        if "http://" not in first:
            raise RuntimeError("serve did not start: " + first + server.stdout.read())
        url = first[first.index("http://"):].split()[0]
        browser = Browser(chromium, os.path.join(work, "profile"))
        browser.open(url)

        def wait_for(expression, what, seconds=60):
            deadline = time.time() + seconds
            while time.time() < deadline:
                value = browser.eval(expression)
                if value:
                    return value
                time.sleep(0.1)
            raise RuntimeError("timed out waiting for " + what)

        wait_for("document.querySelector('#gantt svg') !== null", "the Gantt chart", 40)
        pressed = []
        deadline = time.time() + 150  # with the waits above, inside ctest's 300 s
        while time.time() < deadline:
            status = browser.eval("document.body.dataset.status || ''")
            if status and status != "running":
                break
            task = browser.eval(
                "(() => { const b = document.querySelector(`.person[data-worker='%s'] button[data-action=done]`);"
                " if (!b || b.dataset.pressed) return null; b.dataset.pressed = '1'; b.click();"
                " return b.dataset.task; })()" % worker)
            if task:
                pressed.append(task)
            time.sleep(0.1)
        status = browser.eval("document.body.dataset.status || ''")
        if status != "success":
            raise RuntimeError("the episode did not succeed at the page: status '%s'" % status)
        if not pressed:
            raise RuntimeError("the page never offered %s a task to report" % worker)
        bars = browser.eval("document.querySelectorAll('#gantt svg [data-task]').length")
        if not bars:
            raise RuntimeError("the Gantt chart has no bars")
        # the events list holds each event once
        shown = browser.eval("document.querySelectorAll('#events li').length")
        total = browser.eval("fetch('/api/state').then(r => r.json()).then(s => s.events)")
        if shown != min(total, 400):
            raise RuntimeError("the page lists %d events, the server has %d" % (shown, total))
        time.sleep(0.6)  # the last poll has drawn the end
        shot = browser.screenshot()
        ok, colours, share = not_blank(shot)
        if not ok:
            raise RuntimeError("the screenshot looks blank: %d colours, %.1f%% unlike the background"
                               % (colours, 100 * share))
        with open(shot_path, "wb") as f:
            f.write(shot)
        # the episode's outputs, written as `run` writes them
        deadline = time.time() + 20
        while not os.path.exists(os.path.join(out, "summary.json")) and time.time() < deadline:
            time.sleep(0.1)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        if summary.get("status") != "success" and summary.get("success") is not True:
            raise RuntimeError("summary.json does not say success: " + json.dumps(summary)[:300])
        for name in ("events.jsonl", "gantt.svg"):
            if not os.path.exists(os.path.join(out, name)):
                raise RuntimeError("serve did not write " + name)
        with open(os.path.join(out, "events.jsonl")) as f:
            finishes = [json.loads(l) for l in f if '"finish"' in l]
        mine = sorted(e["task"] for e in finishes if e.get("worker") == worker)
        if sorted(pressed) != mine:
            raise RuntimeError("pressed %s, but %s finished %s" % (pressed, worker, mine))
        print("browser test: %s reported %s done through the page; episode success; screenshot %d colours, "
              "%.0f%% drawn" % (worker, ",".join(pressed), colours, 100 * share))
        return 0
    finally:
        if browser:
            browser.close()
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
