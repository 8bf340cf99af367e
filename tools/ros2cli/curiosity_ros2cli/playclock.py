# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The player's time: bag time as a function of wall time, scaled by the rate, pausable.

Plain Python (no rclpy), so its arithmetic is tested on its own.
"""

import time


class PlayClock:
    """Maps the monotonic wall clock onto bag nanoseconds; frozen while paused."""

    def __init__(self, bag_start_ns, rate=1.0, paused=False, now=time.monotonic):
        """Start at `bag_start_ns`; `rate` > 0 scales the spacing (2.0 plays twice as fast)."""
        if rate <= 0:
            raise ValueError('rate must be greater than zero')
        self.rate = rate
        self._now = now
        self._anchor_wall = now()
        self._anchor_bag = bag_start_ns
        self.paused = paused

    def bag_now(self):
        """Return the bag time (ns) the playback has reached."""
        if self.paused:
            return self._anchor_bag
        return self._anchor_bag + int((self._now() - self._anchor_wall) * 1e9 * self.rate)

    def jump(self, bag_ns):
        """Set the playback time to `bag_ns` (a loop's restart, a play_next)."""
        self._anchor_wall, self._anchor_bag = self._now(), bag_ns

    def pause(self):
        """Freeze bag time where it is; return False when already paused."""
        if self.paused:
            return False
        self.jump(self.bag_now())
        self.paused = True
        return True

    def resume(self):
        """Let bag time run again from where it froze; return False when not paused."""
        if not self.paused:
            return False
        self._anchor_wall = self._now()
        self.paused = False
        return True

    def toggle(self):
        """Pause when playing, resume when paused; return whether it is paused now."""
        if not self.pause():
            self.resume()
        return self.paused

    def wall_until(self, bag_ns):
        """Wall seconds until bag time reaches `bag_ns` (None while paused, 0 when reached)."""
        if self.paused:
            return None
        return max(0.0, (bag_ns - self.bag_now()) / 1e9 / self.rate)
