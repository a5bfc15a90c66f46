# lecture.py — the lecture's fixed reading of scenes/lecture.scene, computed
# here from the formulas of docs/lecture.md, independently of raystep, for
# tests/check/test_check.sh: `python3 lecture.py values` writes a values
# file of the camera and of pixel (160, 120); `python3 lecture.py first-hit`
# prints the first pixel, in scan order, whose ray meets a sphere at two
# roots in front that differ by more than a millionth (where the larger root
# is wrong beyond any tolerance), and its object (`first-hit N`: the first
# N such pixels, one a line; `first-hit all`: all of them); `first-behind`
# the first pixel whose ray meets the plane behind the observer (s < 0).
import math, sys

Po, Pa, UP, alpha, Tx, Ty = (4, 3, 10), (0, 1, 0), (0, 1, 0), 60.0, 320, 240
objects = [("plane", (0, 0, 0), (0, 1, 0)), ("sphere", (0, 1, 0), 1.0),
           ("sphere", (-2.5, 0.75, -1.5), 0.75), ("sphere", (2, 0.5, 1.5), 0.5)]

def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def add(a, b): return tuple(x + y for x, y in zip(a, b))
def mul(a, k): return tuple(x * k for x in a)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2], a[0]*b[1] - a[1]*b[0])
def unit(a): return mul(a, 1 / math.sqrt(dot(a, a)))

VV = sub(Pa, Po)
DXTV = unit(cross(VV, UP))
DYTV = unit(cross(VV, DXTV))
W = 2 * math.sqrt(dot(VV, VV)) * math.tan(math.radians(alpha / 2))
H = W * Ty / Tx
RX, RY = W / Tx, H / Ty
DXTF, DYTF = mul(DXTV, RX), mul(DYTV, RY)
VV1 = sub(VV, mul(DXTF, Tx / 2))
VV0 = sub(VV1, mul(DYTF, Ty / 2))

def ray(x, y): return add(VV0, add(mul(DXTF, x + 0.5), mul(DYTF, y + 0.5)))

def sphere(V, C, r):
    f = sub(Po, C)
    a, b, c = dot(V, V), 2 * dot(V, f), dot(f, f) - r * r
    d = b * b - 4 * a * c
    roots = [] if d < 0 else [(-b - math.sqrt(d)) / (2 * a), (-b + math.sqrt(d)) / (2 * a)]
    return a, b, c, d, roots

def g(v): return " ".join(repr(x) for x in v) if isinstance(v, tuple) else repr(v)

if sys.argv[1] == "values":
    for name, v in [("VV", VV), ("DXTV", DXTV), ("DYTV", DYTV), ("W", W), ("H", H), ("RX", RX),
                    ("RY", RY), ("DXTF", DXTF), ("DYTF", DYTF), ("VV1", VV1), ("VV0", VV0)]:
        print(name, g(v))
    x, y = 160, 120
    V = ray(x, y)
    print("pixel", x, y, "V", g(V))
    a, b, c, d, roots = sphere(V, objects[1][1], objects[1][2])
    print("pixel", x, y, "object 1 a", g(a))
    print("pixel", x, y, "object 1 b", g(b))
    print("pixel", x, y, "object 1 c", g(c))
    print("pixel", x, y, "object 1 delta", g(d))
    print("pixel", x, y, "object 1 roots", len(roots), " ".join(repr(s) for s in roots))
    print("pixel", x, y, "object 1 s", g(roots[0]))
    print("pixel", x, y, "object 1 point", g(add(Po, mul(V, roots[0]))))
elif sys.argv[1] == "first-hit":
    left = 1 if len(sys.argv) < 3 else -1 if sys.argv[2] == "all" else int(sys.argv[2])
    for y in range(Ty):
        for x in range(Tx):
            for k, o in enumerate(objects):
                if o[0] == "sphere":
                    roots = sphere(ray(x, y), o[1], o[2])[4]
                    if roots and roots[0] > 0 and roots[1] - roots[0] > 1e-6 * roots[1]:
                        print(x, y, k, "%.6g" % roots[1], "%.6g" % roots[0])
                        left -= 1
                        if left == 0:
                            sys.exit(0)
                        break
elif sys.argv[1] == "first-behind":
    for y in range(Ty):
        for x in range(Tx):
            V = ray(x, y)
            N, Q = objects[0][2], objects[0][1]
            if dot(N, V) != 0 and -dot(N, sub(Po, Q)) / dot(N, V) < 0:
                print(x, y); sys.exit(0)
