"""The progress display of :meth:`disph.Job.wait`: tqdm when it is importable, else a text bar on stderr."""

import math
import sys

WIDTH = 30  # characters of the text bar


def describe(job):
    """One line of a job's state, as disphctl's status line: state, simulation time, step, time step, ETA;
    the reason and message of a job that failed or was dismissed."""
    state = job.get("state", "?")
    parts = [state]
    p = job.get("progress") or {}
    t, t_end = p.get("time"), p.get("t_end")
    if isinstance(t, (int, float)):
        parts.append(f"t={t:.4g}/{t_end:.4g} s" if t_end else f"t={t:.4g} s")
    if p.get("step") is not None:
        parts.append(f"step {p['step']}")
    if p.get("dt"):
        parts.append(f"dt={p['dt']:.2e} s" + (f" ({p['limiter']})" if p.get("limiter") else ""))
    eta = p.get("eta_seconds")
    if state == "running" and isinstance(eta, (int, float)) and math.isfinite(eta) and eta > 0:
        parts.append(f"ETA {eta:.0f} s")
    line = " ".join(parts)
    if state in ("failed", "dismissed"):
        line += "".join(f"{sep}{job[key]}" for key, sep in (("reason", ": "), ("message", " — ")) if job.get(key))
    return line


def fraction_of(job):
    f = (job.get("progress") or {}).get("fraction")
    return min(1.0, max(0.0, f)) if isinstance(f, (int, float)) else 0.0


class TextBar:
    """``[#######.......]  42.0%  running t=...`` on a stream: redrawn in place on a terminal, else a line
    whenever the text changes."""

    def __init__(self, label, stream=None):
        self.label = label
        self.stream = stream or sys.stderr
        self.redraw = self.stream.isatty()
        self.previous = None

    def update(self, job):
        filled = round(WIDTH * fraction_of(job))
        line = f"{self.label} [{'#' * filled}{'.' * (WIDTH - filled)}] {100 * fraction_of(job):5.1f}%  {describe(job)}"
        if self.redraw:
            self.stream.write("\r" + line + "\x1b[K")
        elif line != self.previous:
            self.stream.write(line + "\n")
        self.stream.flush()
        self.previous = line

    def close(self):
        if self.redraw and self.previous is not None:
            self.stream.write("\n")
            self.stream.flush()


class TqdmBar:
    """The same with tqdm: percent of the run (time or steps, as the API's progress.fraction), the state line
    as its postfix."""

    def __init__(self, label, tqdm):
        self.bar = tqdm(total=100, desc=label, unit="%", bar_format="{desc} {percentage:5.1f}%|{bar}| {elapsed}{postfix}")

    def update(self, job):
        self.bar.n = round(100 * fraction_of(job), 1)
        self.bar.set_postfix_str(describe(job), refresh=False)
        self.bar.refresh()

    def close(self):
        self.bar.close()


def progress_bar(label):
    """A TqdmBar if tqdm is installed, else a TextBar on stderr."""
    try:
        from tqdm import tqdm
    except ImportError:
        return TextBar(label)
    return TqdmBar(label, tqdm)
