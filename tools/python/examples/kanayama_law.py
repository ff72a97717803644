import math

import wmrsim


class Kanayama:
    """v = v_r cos e_th + kx e_x,  w = w_r + v_r (ky e_y + ktheta sin e_th)"""

    def __init__(self, kx=1.0, ky=1.0, ktheta=2.0):
        self.kx, self.ky, self.ktheta = kx, ky, ktheta

    def update(self, r, q):  # r: reference (x, y, theta, u_r, w_r, u_r_dot); q: pose
        dx, dy = r.x - q.x, r.y - q.y
        e_x = math.cos(q.theta) * dx + math.sin(q.theta) * dy
        e_y = -math.sin(q.theta) * dx + math.cos(q.theta) * dy
        e_th = math.remainder(r.theta - q.theta, 2 * math.pi)
        return (r.u_r * math.cos(e_th) + self.kx * e_x,
                r.w_r + r.u_r * (self.ky * e_y + self.ktheta * math.sin(e_th)))


sc = wmrsim.load_scenario("scenarios/paper_circle.yaml", overrides={"duration": 10.0})
res = wmrsim.run(sc, controller=Kanayama())
print(res.status, res.metrics["rms_position_error_m"], res.log["x"][-1])

sim = wmrsim.Simulation(sc)  # or drive the loop yourself
law = Kanayama()
while sim.advance():
    sim.command(*law.update(sim.reference, sim.pose))
print(sim.result().metrics == res.metrics)
