# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Rate-limiting of identical log lines only: every distinct line passes, repeats are counted.

A line identical to one passed less than ``window_s`` ago is held back and counted; the first
line after the window closes (any line) brings a summary saying how many repeats were held
back. No ROS here: the caller gives the time and logs what comes back.
"""


class RepeatFilter:
    """Pass each line unless it repeats a line passed within window_s; count what it holds."""

    def __init__(self, window_s=5.0, max_lines=1024):
        """Hold at most max_lines distinct recent lines (the oldest are summarised first)."""
        self.window_s = float(window_s)
        self.max_lines = int(max_lines)
        self.suppressed = 0                 # repeats held back over the whole run
        self._recent = {}                   # line -> [time passed, repeats held back]

    def lines(self, line, now):
        """Return the lines to log now for line at time now (seconds, monotonic)."""
        out = self._expire(now)
        entry = self._recent.get(line)
        if entry is not None:
            entry[1] += 1
            self.suppressed += 1
            return out
        self._recent[line] = [now, 0]
        out.append(line)
        while len(self._recent) > self.max_lines:
            out.extend(self._summary(*self._pop_oldest()))
        return out

    def flush(self):
        """Return the summaries of every repeat still held back, forgetting the lines."""
        out = []
        while self._recent:
            out.extend(self._summary(*self._pop_oldest()))
        return out

    def _expire(self, now):
        # Lines enter in time order (a line re-enters only after it left), so the oldest is
        # first: expiring costs one look per line that expires, plus one.
        out = []
        while self._recent:
            line, (passed, _) = next(iter(self._recent.items()))
            if now - passed < self.window_s:
                break
            out.extend(self._summary(*self._pop_oldest()))
        return out

    def _pop_oldest(self):
        line = next(iter(self._recent))
        return line, self._recent.pop(line)[1]

    def _summary(self, line, repeats):
        if not repeats:
            return []
        return [f'{line} [repeated {repeats} more time(s) within {self.window_s:g} s after '
                'this line was logged; those repeats were not logged]']
