"""Python laws for tests/tools/python_law_command_test.cc and tests/python: Kanayama's
law (the built-in `kanayama`'s equations, with numpy, so that a run proves Python's
extension modules load in the embedded interpreter), and laws that fail on purpose."""

import math

import numpy as np


class Kanayama:
    """v = v_r cos e_th + kx e_x,  w = w_r + v_r (ky e_y + ktheta sin e_th)."""

    def __init__(self, kx, ky, ktheta):
        if min(kx, ky, ktheta) < 0:
            raise ValueError(f"gains must be >= 0 (got kx={kx})")
        self.kx, self.ky, self.ktheta = kx, ky, ktheta

    def update(self, r, q):
        # The error of the reference in the robot frame: a rotation by -theta, as the
        # built-in computes it term by term (numpy's float64 products round alike).
        c, s = math.cos(q.theta), math.sin(q.theta)
        d = np.array([r.x - q.x, r.y - q.y])
        e_x = float(c * d[0] + s * d[1])
        e_y = float(-s * d[0] + c * d[1])
        e_th = math.remainder(r.theta - q.theta, 2 * math.pi)
        return (r.u_r * math.cos(e_th) + self.kx * e_x,
                r.w_r + r.u_r * (self.ky * e_y + self.ktheta * math.sin(e_th)))


class Raiser:
    """Follows nothing and divides by zero at its third call (t = 0.2 s at 100 ms)."""

    def __init__(self):
        self.calls = 0

    def update(self, r, q):
        self.calls += 1
        if self.calls == 3:
            return 1.0 / 0.0
        return 0.0, 0.0


class Printer:
    """Prints its first command, which must reach the run's stdout."""

    def __init__(self):
        self.printed = False

    def update(self, r, q):
        if not self.printed:
            print("first command from Printer", flush=False)
            self.printed = True
        return r.u_r, r.w_r


class NoUpdate:
    """An object without update()."""

    def follow(self, r, q):
        return 0.0, 0.0


not_a_class = 3
