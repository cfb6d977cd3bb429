"""The web page in Debian's headless Chromium against a live disphd (CTest label browser).

usage: web_browser.py DISPHD SOURCE_DIR WORK_DIR GROUP
GROUP page: a short Rayleigh-Taylor job submitted with the Python client; the job list and the job's page
            (--dump-dom after the job ended: listed, successful, 100 %, plots, one loaded preview <img> per
            snapshot, log, spec) and a screenshot of the job's page (a PNG that is not blank); then, on a server
            with tokens, the page asks for one instead of showing jobs.
Exit status 77 (skipped) when chromium (or $DISPH_CHROMIUM) is not installed or cannot start here.
"""
import os
import re
import shutil
import subprocess
import sys

from harness import SOURCE, Server, check, fresh, run

sys.path.insert(0, os.path.join(SOURCE, "client/python"))
import disph  # noqa: E402

SKIP = 77
CHROMIUM = os.environ.get("DISPH_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"


def chromium(*args, timeout=120):
    """Runs headless Chromium with its own profile and no traffic beyond the URL it is given."""
    profile = fresh("chromium-profile")
    os.makedirs(profile)
    command = [CHROMIUM, "--headless", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--disable-extensions", f"--user-data-dir={profile}", *args]
    if os.geteuid() == 0:
        command.insert(2, "--no-sandbox")  # Chromium's sandbox refuses to run as root
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout)


def skip_unless_chromium_runs():
    if not os.access(CHROMIUM, os.X_OK):
        print(f"SKIP: {CHROMIUM} not found (scripts/install-deps installs Debian's chromium)")
        sys.exit(SKIP)
    probe = chromium("--dump-dom", "data:text/html,<p id=probe>ok</p>", timeout=60)
    if probe.returncode != 0 or 'id="probe"' not in probe.stdout:
        tail = "\n".join(probe.stderr.strip().splitlines()[-5:])
        print(f"SKIP: headless chromium cannot run here (exit {probe.returncode}):\n{tail}")
        sys.exit(SKIP)


def dump_dom(url):
    # Virtual time runs only while the page has nothing to wait for, so the fetches and the previews the server
    # renders meanwhile all arrive within the budget.
    r = chromium("--virtual-time-budget=30000", "--dump-dom", url)
    check(r.returncode == 0 and "</html>" in r.stdout, f"chromium dumped the DOM of {url} ({len(r.stdout)} bytes)")
    return r.stdout


def check_screenshot(png):
    """The screenshot decoded with matplotlib: the page's size, and far from one flat colour."""
    script = ("import sys, numpy, matplotlib.image as m; a = m.imread(sys.argv[1])[..., :3]; "
              "grey = a.mean(axis=2); colours = len(numpy.unique((a * 255).astype(int).reshape(-1, 3), axis=0)); "
              "print(a.shape[1], a.shape[0], round(float(grey.std()), 4), colours, "
              "round(float((abs(grey - numpy.median(grey)) > 0.1).mean()), 4))")
    out = subprocess.run(["/usr/bin/python3", "-c", script, png], capture_output=True, text=True, check=True).stdout
    width, height, std, colours, ink = out.split()
    check((int(width), int(height)) == (1280, 1800), f"the screenshot is 1280 x 1800 ({width} x {height})")
    check(float(std) > 0.05 and float(ink) > 0.05,
          f"the screenshot is not blank: grey std {std}, {float(ink):.0%} of pixels away from the background")
    check(int(colours) > 500, f"the screenshot has {colours} colours (colour maps, plots and text, not a flat page)")


def page():
    skip_unless_chromium_runs()
    srv = Server(fresh("browser"))
    url = f"http://127.0.0.1:{srv.port}"
    client = disph.Client(url)
    # The Rayleigh-Taylor scene to 10 s (3680 particles, about 70 steps): snapshots at 0 and 10 s.
    job = client.submit(os.path.join(SOURCE, "schemas/examples/rti-iron-silicate-2d.json"), sets={"/stop/time": 10},
                        name="browser-rti")
    state = job.wait(progress=False, timeout=180)
    check(state["state"] == "successful", f"job {job.id} ran: {state['message']}")
    snapshots = job.snapshots()
    check(len(snapshots) >= 2, f"{len(snapshots)} snapshots")

    dom = dump_dom(url + "/")
    row = re.search(rf'<tr data-job="{job.id}" data-state="(\w+)">(.*?)</tr>', dom, re.S)
    check(row is not None, "the job list has a row for the job")
    check(row.group(1) == "successful" and ">successful<" in row.group(2), "the row says successful")
    check('<progress max="1" value="1">' in row.group(2) and "100 %" in row.group(2), "its progress bar is full: 100 %")
    check("browser-rti" in row.group(2), "the row names the job")

    dom = dump_dom(f"{url}/#/jobs/{job.id}")
    summary = re.search(r'<dl id="summary">(.*?)</dl>', dom, re.S)
    check(summary and ">successful<" in summary.group(1) and "100 %" in summary.group(1),
          "the job's page: successful, 100 %")
    plots = re.findall(r'<svg [^>]*class="plot"[^>]*aria-label="([^"]+)"', dom)
    check(plots == ["total energy [J]", "kinetic energy [J]", "max |v| [m/s]", "time step dt [s]"],
          f"four diagnostics plots: {plots}")
    check(dom.count('<path d="M') == 4, "each plot has its line")
    images = re.findall(r'<img [^>]*class="preview"[^>]*>', dom)
    check(len(images) == len(snapshots), f"one preview <img> per snapshot ({len(images)})")
    for img, snap in zip(images, snapshots):
        check(f'data-snapshot="{snap["name"]}"' in img and 'src="blob:' in img and 'data-loaded="true"' in img,
              f"the preview of {snap['name']} loaded in the browser")
    check('class="loading"' not in dom and "no preview" not in dom, "no preview is missing or still loading")
    log = re.search(r'<pre id="log">(.*?)</pre>', dom, re.S)
    check(log and "successful (time)" in log.group(1), "the log tail ends with the job's success")
    spec = re.search(r'<pre id="spec">(.*?)</pre>', dom, re.S)
    check(spec and '"name": "rti-iron-silicate-2d"' in spec.group(1) and '"scheme":' in spec.group(1),
          "the normalised spec is shown, with its defaults")

    shot = os.path.join(fresh("browser-shot"), "job.png")
    os.makedirs(os.path.dirname(shot))
    r = chromium("--virtual-time-budget=30000", "--hide-scrollbars", "--window-size=1280,1800",
                 f"--screenshot={shot}", f"{url}/#/jobs/{job.id}")
    check(r.returncode == 0 and os.path.exists(shot), f"chromium wrote a screenshot ({shot})")
    check_screenshot(shot)
    asks_for_token()


def asks_for_token():
    data = fresh("browser-auth")
    os.makedirs(data)
    added = subprocess.run([sys.argv[1], "token", "add", "--scopes", "read", "--data", data],
                           capture_output=True, text=True, check=True)
    check(len(added.stdout.strip()) > 16, "a read token was added")
    srv = Server(data)
    dom = dump_dom(f"http://127.0.0.1:{srv.port}/")
    form = re.search(r'<form id="token-form"([^>]*)>', dom)
    check(form is not None and "hidden" not in form.group(1), "the page asks for a token (the API answered 401)")
    check(re.search(r'<main id="main">\s*</main>', dom) is not None, "and shows no jobs")


run({"page": page})
