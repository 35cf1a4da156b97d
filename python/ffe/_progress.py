# SPDX-License-Identifier: MIT
"""A progress line on standard error, only when it is a terminal (so logs,
pipes and CI output stay clean): `with Progress("report", total) as p: ...
p.step(label)` redraws "report: 12/154 (8%) sweep-distance, 0:41 elapsed,
about 4:30 left" in place."""
import sys
import time


class Progress:
    def __init__(self, what, total, stream=None, force=None):
        self.what, self.total, self.done = what, max(1, int(total)), 0
        self.stream = stream if stream is not None else sys.stderr
        isatty = getattr(self.stream, "isatty", None)
        self.enabled = force if force is not None else bool(isatty and isatty())
        self.t0 = time.monotonic()

    def __enter__(self):
        return self

    def step(self, label="", n=1):
        self.done += n
        if not self.enabled:
            return
        el = time.monotonic() - self.t0
        left = el / self.done * (self.total - self.done) if self.done else 0.0
        fmt = lambda t: "%d:%02d" % divmod(int(t), 60)
        self.stream.write("\r\033[K%s: %d/%d (%d%%) %s, %s elapsed, about %s left" % (
            self.what, self.done, self.total, 100 * self.done // self.total, label, fmt(el), fmt(left)))
        self.stream.flush()

    def __exit__(self, *exc):
        if self.enabled:
            self.stream.write("\r\033[K%s: done in %.1f s\n" % (self.what, time.monotonic() - self.t0))
            self.stream.flush()
        return False
