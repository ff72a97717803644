"""Kanayama et al. (1990) as a Python law for `controller: {type: python}` scenarios
(tools/python/README.md): python_kanayama.yaml names it. The same equations as the
built-in `kanayama` (controller/kanayama_controller.h), so both give the same run."""

import math


class Kanayama:
    """v = v_r cos e_th + kx e_x,  w = w_r + v_r (ky e_y + ktheta sin e_th), with the
    error (e_x, e_y, e_th) of the reference in the robot frame."""

    def __init__(self, kx=1.0, ky=1.0, ktheta=2.0):
        if min(kx, ky, ktheta) < 0:
            raise ValueError(f"gains must be >= 0 (kx={kx}, ky={ky}, ktheta={ktheta})")
        self.kx, self.ky, self.ktheta = kx, ky, ktheta

    def update(self, r, q):  # r: reference (x, y, theta, u_r, w_r, u_r_dot); q: pose
        dx, dy = r.x - q.x, r.y - q.y
        c, s = math.cos(q.theta), math.sin(q.theta)
        e_x = c * dx + s * dy
        e_y = -s * dx + c * dy
        e_th = math.remainder(r.theta - q.theta, 2 * math.pi)
        return (r.u_r * math.cos(e_th) + self.kx * e_x,
                r.w_r + r.u_r * (self.ky * e_y + self.ktheta * math.sin(e_th)))
