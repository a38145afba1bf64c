"""Reference solutions and measures shared by the flow validation tests (VALIDATION.md F1-F3)."""
import numpy as np


def elliptical_drop_exact(t_end, steps=20000):
    """a(t) of Monaghan's elliptical drop: dA/dt = A^2 (a^4 - 1)/(a^4 + 1), da/dt = -a A,
    A(0) = 100, a(0) = 1 (classical RK4). Returns (t, a) arrays."""
    def f(y):
        A, a = y
        return np.array([A * A * (a ** 4 - 1) / (a ** 4 + 1), -a * A])

    y = np.array([100.0, 1.0])
    h = t_end / steps
    t, a = [0.0], [1.0]
    for i in range(steps):
        k1 = f(y)
        k2 = f(y + h / 2 * k1)
        k3 = f(y + h / 2 * k2)
        k4 = f(y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t.append((i + 1) * h)
        a.append(y[1])
    return np.array(t), np.array(a)


def second_moment_axes(points):
    """Semi-axes 2 sqrt(<(x - xbar)^2>), 2 sqrt(<(y - ybar)^2>) (VALIDATION.md F1)."""
    c = points[:, :2] - points[:, :2].mean(axis=0)
    return 2 * np.sqrt((c[:, 0] ** 2).mean()), 2 * np.sqrt((c[:, 1] ** 2).mean())


def convex_hull(points):
    """Andrew's monotone chain: hull vertices counter-clockwise (no scipy needed)."""
    pts = sorted(set(map(tuple, np.asarray(points)[:, :2])))
    if len(pts) < 3:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def polygon_area(vertices):
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def hull_area(points):
    return polygon_area(convex_hull(points))


def log_slope(t, y):
    """Least-squares slope of log(y) against t."""
    return np.polyfit(np.asarray(t), np.log(np.asarray(y)), 1)[0]
