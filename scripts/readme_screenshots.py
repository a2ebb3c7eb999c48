#!/usr/bin/env python3
"""Takes the README's pictures of `workcell serve` in headless Chromium (run from the repository root,
after scripts/setup.sh):
  docs/images/serve-page.png     paper-table2 with w4 played at the page, while w4 has a task to report
  docs/images/serve-kitting.png  the physics job kitting with its live view, mid-episode
"""
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "serve"))
from browser_test import Browser  # noqa: E402


def shoot(args, ready, out_png, press_done_first=0):
    work = tempfile.mkdtemp(prefix="workcell-shot-")
    server = subprocess.Popen(["./build/workcell", "serve"] + args + ["--port", "0", "--out", work + "/out",
                                                                      "--linger", "5"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    browser = None
    try:
        line = server.stdout.readline()
        url = line[line.index("http://"):].split()[0]
        browser = Browser("chromium", work + "/profile")
        browser.open(url)
        pressed = 0
        deadline = time.time() + 120
        while time.time() < deadline:
            if pressed < press_done_first and browser.eval(
                    "(() => { const b = document.querySelector('button[data-action=done]');"
                    " if (!b) return false; b.click(); return true; })()"):
                pressed += 1
                time.sleep(0.5)
                continue
            if pressed >= press_done_first and browser.eval(ready):
                break
            time.sleep(0.1)
        time.sleep(0.4)
        with open(out_png, "wb") as f:
            f.write(browser.screenshot())
        print("wrote", out_png)
    finally:
        if browser:
            browser.close()
        server.terminate()
        server.wait()


shoot(["jobs/paper-table2", "--executor", "nominal", "--human", "w4", "--speed", "8"],
      "document.querySelector('button[data-action=done]') !== null && Number(document.getElementById('time').textContent) > 100",
      "docs/images/serve-page.png", press_done_first=2)
shoot(["jobs/kitting", "--speed", "2", "--size", "640x480"],
      "Number(document.getElementById('time').textContent) > 18 && document.getElementById('frame').complete",
      "docs/images/serve-kitting.png")
