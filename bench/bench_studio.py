"""The studio, measured (issue 17): live playback, slider-to-scene latency, page ready.

    .venv/bin/python bench/bench_studio.py [--quick] [--rate 1] [--busy N] [--viewport WxH]

* live playback of examples/val/palletise.val at x1 on the PUMA 560 with its cell, served
  on viser with a headless chromium page watching: scene updates per second of wall time
  (target >= 30), the server's work per update (the machine's advance plus moving the
  scene's nodes and the panels; target < 5 ms), and the run's wall time against its
  simulated duration (target within 1 %);
* slider to scene: from the keydown on a joint slider in the page (Date.now() in a keydown
  listener) to the page having the server's scene update for it, with three end points,
  all taken in the page on the same clock: **received**, the WebSocket message that
  carries the update arriving in the page (viser's client receives and decodes its
  messages in a web worker; the bench starts that worker with a few lines in front that
  note each message's arrival); **main thread**, the decoded batch reaching the page's main
  thread; **applied**, the update's marker ("update N" in the readout, sent by the server
  in the same batch right after the scene's messages) changing the page's document (a
  MutationObserver). viser applies a batch that touches the scene in the page's next
  animation frame, so "applied" waits for a frame; target < 50 ms, reported against both
  "received" (the issue's words: "the page receiving the server's scene update") and
  "applied". The split rows use the server's clock (time.time(), same machine);
* page ready: from navigation to the page connected, drawn and answering a click (target
  < 10 s) in headless chromium with software rendering.

``--quick`` plays the first pallet row only (a shorter program); ``--busy N`` runs N
competing spin loops while measuring; ``--browser-arg FLAG`` passes a chromium flag (for
experiments such as ``--disable-features=DeferRendererTasksAfterInput``); ``--close-notice``
closes viser's "Software WebGL rendering detected" notice, which otherwise stays over the
scene (and makes each frame dearer), before the slider is measured. Needs viser, playwright
and a chromium on PATH (the figures that need the page are skipped without them).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

CHROMIUM_ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run"]

#: in the page's WebSocket worker (viser receives and decodes its messages in a dedicated
#: worker, then posts each decoded batch to the main thread, transferring the message's
#: own ArrayBuffer with it): the time each WebSocket message arrives (Date.now()), noted
#: on its ArrayBuffer and copied onto the batch that posts that same buffer
WORKER_PRELUDE = r"""
(() => {
  const OWS = self.WebSocket;
  self.WebSocket = function (url, protocols) {
    const ws = new OWS(url, protocols);
    ws.addEventListener('message', (ev) => {
      if (ev.data && typeof ev.data === 'object') ev.data.__armkit_t = Date.now();
    });
    return ws;
  };
  self.WebSocket.prototype = OWS.prototype;
  Object.assign(self.WebSocket, {CONNECTING: 0, OPEN: 1, CLOSING: 2, CLOSED: 3});
  const post = self.postMessage.bind(self);
  self.postMessage = (data, transfer) => {
    if (data && data.type === 'message_batch' && transfer && transfer[0])
      data.__armkit_arrived = transfer[0].__armkit_t;
    return post(data, transfer);
  };
})();
"""

#: in the page (all times Date.now(), ms: the same clock as the server's time.time(), so a
#: delay splits into page to server, the server's work and server to page):
#: ``keys``: every keydown / pointerdown; ``batches``: each decoded batch of messages the
#: worker posts to the main thread that carries a readout marker "update N" (the server
#: sends the marker with each scene update, in the same batch after the scene's
#: messages): [time the main thread got it, N, time its WebSocket message arrived in the
#: worker]; ``msgs``: the time a marker changes the page's document (a MutationObserver:
#: viser applies a batch that touches the scene in its next animation frame, and the
#: marker with it, so this is "the update applied", after React's render).
#: The worker is wrapped by reading its (same-origin blob) script and starting it with
#: WORKER_PRELUDE in front; if that fails the page runs unwrapped (no "received" figures).
PAGE_PROBE = r"""
window.__studio = {msgs: [], keys: [], batches: []};
(() => {
  const OW = window.Worker;
  const PRELUDE = __PRELUDE__;
  window.Worker = function (url, opts) {
    let src = url;
    try {
      const x = new XMLHttpRequest();
      x.open('GET', url, false);
      x.send();
      src = URL.createObjectURL(new Blob([PRELUDE + '\n' + x.responseText],
                                          {type: 'text/javascript'}));
    } catch (e) { window.__studio.workerError = String(e); }
    const w = new OW(src, opts);
    w.addEventListener('message', (ev) => {
      const d = ev.data;
      if (!d || d.type !== 'message_batch') return;
      const t = Date.now();
      for (const m of d.messages) {
        const c = m.updates && m.updates.content;
        if (typeof c !== 'string') continue;
        const k = c.lastIndexOf('update ');
        if (k >= 0) { window.__studio.batches.push([t, parseInt(c.slice(k + 7)), d.__armkit_arrived ?? null]); break; }
      }
    });
    return w;
  };
  window.Worker.prototype = OW.prototype;
})();
document.addEventListener('keydown', () => window.__studio.keys.push(Date.now()), true);
document.addEventListener('pointerdown', () => window.__studio.keys.push(Date.now()), true);
new MutationObserver((muts) => {
  const t = Date.now();
  for (const m of muts) {
    const el = m.target.nodeType === 3 ? m.target.parentElement : m.target;
    const text = el && el.textContent ? el.textContent : '';
    const k = text.lastIndexOf('update ');
    if (k >= 0) { window.__studio.msgs.push([t, 1, text.slice(k, k + 16)]); break; }
    const j = text.lastIndexOf('probe ');
    if (j >= 0) { window.__studio.msgs.push([t, 2, text.slice(j, j + 12)]); break; }
  }
}).observe(document, {subtree: true, childList: true, characterData: true});
""".replace("__PRELUDE__", json.dumps(WORKER_PRELUDE))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _quick_program() -> str:
    src = (ROOT / "examples/val/palletise.val").read_text()
    return src.replace("FOR ROW = 0 TO 3", "FOR ROW = 0 TO 0")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one pallet row only")
    ap.add_argument("--rate", type=float, default=1.0, help="playback pace (default x1)")
    ap.add_argument("--busy", type=int, default=0, metavar="N",
                    help="run N competing busy processes (a Python spin loop each) while "
                         "measuring, to see the figures on a loaded machine")
    ap.add_argument("--browser-arg", action="append", default=[], metavar="FLAG",
                    help="one more chromium flag (repeatable), for experiments; the figures "
                         "quoted in docs/studio.md use none")
    ap.add_argument("--close-notice", action="store_true",
                    help="close viser's 'Software WebGL rendering detected' notice (it stays "
                         "over the scene until closed) before measuring the slider")
    ap.add_argument("--viewport", default="1400x900", metavar="WxH",
                    help="the page's size in CSS pixels (default 1400x900, as the tests)")
    args = ap.parse_args(argv)
    args.load0 = os.getloadavg()[0]
    spinners = [subprocess.Popen([sys.executable, "-c", "while 1: pass"])
                for _ in range(max(args.busy, 0))]
    try:
        _main(args)
    finally:
        for sp in spinners:
            sp.kill()
            sp.wait()


def _main(args: argparse.Namespace) -> None:
    try:
        import viser  # noqa: F401
    except ImportError:
        print("bench_studio: skipped (viser is not installed: pip install 'armkit[web]')")
        return

    from armkit.studio.app import StudioApp
    from armkit.studio.session import StudioSession

    program = _quick_program() if args.quick else (ROOT / "examples/val/palletise.val")
    session = StudioSession(cell=str(ROOT / "examples/cells/palletise.yaml"),
                            program=program, rate=args.rate)
    app = StudioApp(session, port=_free_port())
    # a control for the latency: a button whose answer changes text only (no scene)
    probe_md = app.server.gui.add_markdown("probe 0", order=-200)
    probe_btn = app.server.gui.add_button("Probe", order=-199)
    probe_n = [0]

    @probe_btn.on_click
    def _(event):
        probe_n[0] += 1
        probe_md.content = f"probe {probe_n[0]}"
        app.server.flush()          # as the studio does after each scene update

    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    rows: list[tuple[str, str, str, str]] = []
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        sync_playwright = None
    if exe is None or sync_playwright is None:
        print("no chromium or playwright: playback measured without a page")
        _playback(session, app, rows, args)
    else:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=exe, headless=True,
                                        args=CHROMIUM_ARGS + list(args.browser_arg))
            vw, vh = (int(x) for x in args.viewport.lower().split("x"))
            page = browser.new_page(viewport={"width": vw, "height": vh})
            page.add_init_script(PAGE_PROBE)
            t0 = time.monotonic()
            page.goto(app.url)
            page.get_by_text("This tab has control").wait_for(timeout=180_000)
            t_conn = time.monotonic() - t0
            page.get_by_role("tab", name="Pendant").click(timeout=180_000)
            t_ready = time.monotonic() - t0
            rows.append(("page connected", f"{t_conn:.1f} s", "", ""))
            rows.append(("page ready (connected, drawn, answers a click)", f"{t_ready:.1f} s",
                         "< 10 s", "yes" if t_ready < 10 else "NO"))
            if args.close_notice:
                notice = page.get_by_text("Software WebGL rendering detected")
                if notice.is_visible():
                    page.locator(".mantine-Notification-closeButton").first.click()
                    notice.wait_for(state="hidden", timeout=60_000)
            _latency(page, session, app, rows)
            app.show_handle.value = False              # the Pendant's "Tool handle" box
            app._on_change("state")
            _latency(page, session, app, rows, variant="tool handle hidden", warmup=1)
            app.show_handle.value = True
            app._on_change("state")
            _gui_only(page, rows)
            _playback(session, app, rows, args)
            browser.close()
    app.close()
    session.close()
    w = max(len(r[0]) for r in rows)
    load = f"{args.load0:.2f} at start, {os.getloadavg()[0]:.2f} at end"
    print(f"\nstudio benchmark ({'quick: one row' if args.quick else 'palletise.val'}, "
          f"x{args.rate:g}, PUMA 560, {os.cpu_count()} cores, load average {load}"
          f"{f', {args.busy} busy processes' if args.busy else ''}"
          f"{', chromium ' + ' '.join(args.browser_arg) if args.browser_arg else ''}"
          f", page {args.viewport}{', notice closed' if args.close_notice else ''})")
    print(f"{'figure':<{w}}  {'measured':>14}  {'target':>10}  met")
    for name, val, target, met in rows:
        print(f"{name:<{w}}  {val:>14}  {target:>10}  {met}")


def _latency(page, session, app, rows, variant: str = "", warmup: int = 0) -> None:
    """Slider keydown to the server's update for it, in the page: received (its WebSocket
    message in the page's worker), on the page's main thread, applied (in the document).
    With ``variant`` only the received and applied medians, so labelled; ``warmup`` steps
    first, not counted. Each step waits for the marker of the very update the server made
    for that keydown (its number, read on the server), not for any new marker."""
    marks: list[tuple[float, float, int]] = []
    orig = session.set_joint

    def timed(*a, **k):
        t0 = time.time()
        r = orig(*a, **k)
        marks.append((t0 * 1e3, time.time() * 1e3, app.updates))
        return r

    session.set_joint = timed
    slider = page.get_by_role("slider").first
    slider.focus()
    lat, recv, main, up, work, down = [], [], [], [], [], []
    js_mark = ("n => window.__studio.msgs.find(m => m[1] === 1 && "
               "parseInt(m[2].split(' ')[1]) === n) || null")
    for k in range(-warmup, 20):
        n_marks = len(marks)
        before = session.q[0]
        slider.press("ArrowRight" if k % 2 == 0 else "ArrowLeft")
        t_end = time.monotonic() + 60
        while len(marks) == n_marks:               # the server's handler for this key
            if time.monotonic() > t_end:
                raise TimeoutError("the server did not answer the slider's key")
            time.sleep(0.002)
        number = marks[-1][2]
        page.wait_for_function(js_mark, arg=number, timeout=60_000)
        t_key = page.evaluate("window.__studio.keys[window.__studio.keys.length - 1]")
        t_msg = page.evaluate(js_mark, number)[0]
        if k < 0:
            continue
        batch = page.evaluate("n => window.__studio.batches.find(b => b[1] === n) || null",
                              number)
        lat.append(t_msg - t_key)
        if batch is not None:
            main.append(batch[0] - t_key)
            if batch[2] is not None:
                recv.append(batch[2] - t_key)
        a, b, _ = marks[-1]
        up.append(a - t_key)
        work.append(b - a)
        down.append(t_msg - b)
        assert session.q[0] != before
    session.set_joint = orig

    def row(name: str, xs: list[float], target: bool = False) -> None:
        if not xs:
            rows.append((name, "n/a", "< 50 ms" if target else "", ""))
            return
        med = statistics.median(xs)
        rows.append((name, f"{med:.1f} ms", "< 50 ms" if target else "",
                     ("yes" if med < 50 else "NO") if target else ""))

    if variant:
        row(f"slider to scene, {variant}, received, median", recv)
        row(f"slider to scene, {variant}, applied, median", lat)
        return
    row("slider to scene, received: WebSocket message in the page, median (20 steps)",
        recv, True)
    row("slider to scene, decoded batch on the page's main thread, median", main)
    row("slider to scene, applied: its marker in the page's document, median", lat, True)
    rows.append(("slider to scene, applied, worst", f"{max(lat):.1f} ms", "", ""))
    rows.append(("  page to server (keydown to the server's handler), median",
                 f"{statistics.median(up):.1f} ms", "", ""))
    rows.append(("  server's work (controller move, scene, readout), median",
                 f"{statistics.median(work):.1f} ms", "", ""))
    rows.append(("  server to page (work done to the marker in the document), median",
                 f"{statistics.median(down):.1f} ms", "", ""))


def _gui_only(page, rows) -> None:
    """The same round trip for an answer that changes text only: what the page costs
    without a scene to redraw."""
    lat = []
    for i in range(1, 11):
        n = page.evaluate("window.__studio.msgs.length")
        page.get_by_role("button", name="Probe").click()
        want = f"probe {i}"
        js = "([n, w]) => window.__studio.msgs.slice(n).find(m => m[1] === 2 && m[2] === w)"
        page.wait_for_function(js, arg=[n, want], timeout=60_000)
        t_msg = page.evaluate("([n, w]) => window.__studio.msgs.slice(n)"
                              ".find(m => m[1] === 2 && m[2] === w)[0]", [n, want])
        t_click = page.evaluate("window.__studio.keys[window.__studio.keys.length - 1]")
        lat.append(t_msg - t_click)
    rows.append(("  control: click to a text-only answer in the page, median",
                 f"{statistics.median(lat):.1f} ms", "", ""))


def _playback(session, app, rows, args) -> None:
    updates0 = app.updates
    work0 = len(app.update_work)
    rep = session.run(rate=args.rate, paced=True)
    assert rep.ok, rep.message
    run = session.run_obj
    assert run.wait(3600)
    v = session.run_view()
    assert v.fault is None, v.fault
    wall = run.wall_end - run.wall_start
    sim = v.time
    frames = run.frames
    fw = np.asarray(run.frame_work) * 1e3
    sw = np.asarray(app.update_work[work0:]) * 1e3
    ups = (app.updates - updates0) / wall
    rows.append(("playback: simulated duration", f"{sim:.2f} s", "", ""))
    rows.append(("playback: wall time", f"{wall:.2f} s", "", ""))
    err = (wall * args.rate - sim) / sim * 100
    rows.append(("playback: wall x rate vs simulated", f"{err:+.2f} %", "within 1 %",
                 "yes" if abs(err) <= 1 else "NO"))
    rows.append(("scene updates per second", f"{ups:.1f}", ">= 30", "yes" if ups >= 30 else "NO"))
    rows.append(("frames of the run", f"{frames}", "", ""))
    rows.append(("server work per update, median", f"{np.median(fw):.2f} ms", "< 5 ms",
                 "yes" if np.median(fw) < 5 else "NO"))
    rows.append(("server work per update, 95th pct", f"{np.percentile(fw, 95):.2f} ms", "", ""))
    rows.append(("  of which moving the scene, median", f"{np.median(sw):.2f} ms", "", ""))


if __name__ == "__main__":
    main()
