#!/usr/bin/env python3
# prismesh — the hostile-input sweep (not part of the suite: about half an hour on two cores).
# Tries prismesh as a careless user or an attacker would: mutated and random surface, mesh and
# pipeline files, every parameter at and past its limits, outputs that collide with each other
# or with the inputs, and signals during runs. Each case is judged:
#   crash     killed by a signal it was not sent, or an exit code other than 0 and 1
#   hang      past the time limit (or past the memory limit, which ends it)
#   changed   a failed run changed a file that was there before, or left a temporary
#   unmet     exit 0 with a mesh meshcheck rejects, or a report that is not what was asked
#   unclear   exit 1 without exactly one `prismesh: error:` line as its last line
# and prints one table row per category of cases. `--only ranges` tries values inside every
# numeric parameter's range on catalog bodies instead (about an hour on two cores).
#
#   python3 tests/hostile/sweep.py [--bin build/bin/prismesh] [--meshcheck build/bin/meshcheck]
#                                  [--only readers,parameters,outputs,signals|ranges] [-v]
import argparse
import json
import math
import os
import random
import re
import resource
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LIMIT_S = 120
MEMORY = 12 << 30  # address space per run: past it the run fails, as on a smaller machine

results = {}  # category -> {outcome: count}
defects = []
verbose = False


def record(category, outcome, detail=""):
    results.setdefault(category, {}).setdefault(outcome, 0)
    results[category][outcome] += 1
    if verbose:
        print(f"  {category}: {outcome}: {detail}", flush=True)
    if outcome in ("crash", "hang", "changed", "unmet", "unclear"):
        defects.append((category, outcome, detail))
        print(f"  DEFECT {category} {outcome}: {detail}", flush=True)


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def run(args, cwd, timeout=LIMIT_S):
    t0 = time.time()
    try:
        p = subprocess.run(args, cwd=cwd, capture_output=True, timeout=timeout, preexec_fn=limit)
        return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace"), time.time() - t0
    except subprocess.TimeoutExpired as e:
        return None, "", (e.stderr or b"").decode(errors="replace"), time.time() - t0


def snapshot(d):
    out = {}
    for name in sorted(os.listdir(d)):
        p = os.path.join(d, name)
        if os.path.isfile(p):
            with open(p, "rb") as f:
                out[name] = f.read()
        else:
            out[name] = None
    return out


def judge(category, rc, out, err, before, after, detail, allow_exit0=True, check_mesh=None):
    """The common judgement of one run; returns the outcome recorded."""
    if rc is None:
        record(category, "hang", detail)
        return "hang"
    if rc < 0 or rc not in (0, 1):
        record(category, "crash", f"{detail}: exit {rc}: {err.strip().splitlines()[-1:] }")
        return "crash"
    temps = [n for n in after if n.startswith(".prismesh-")]
    if temps:
        record(category, "changed", f"{detail}: temporaries left {temps}")
        return "changed"
    if rc == 1:
        changed = [n for n in before if after.get(n) != before[n]]
        if changed:
            record(category, "changed", f"{detail}: failed run changed {changed}")
            return "changed"
        new = [n for n in after if n not in before]
        if new:
            record(category, "changed", f"{detail}: failed run wrote {new}")
            return "changed"
        lines = [l for l in err.strip().splitlines()]
        errors = [l for l in lines if "error" in l.lower()]
        if not lines or not lines[-1].startswith("prismesh: error: ") or len(errors) != 1:
            record(category, "unclear", f"{detail}: {lines[-3:]}")
            return "unclear"
        record(category, "clean error", f"{detail}: {lines[-1]}")
        return "clean error"
    if not allow_exit0:
        record(category, "unmet", f"{detail}: exit 0")
        return "unmet"
    if check_mesh:
        bad = check_mesh()
        if bad:
            record(category, "unmet", f"{detail}: {bad}")
            return "unmet"
    record(category, "exit 0, valid", detail)
    return "exit 0, valid"


# ---------------------------------------------------------------- seed files
def sphere(n=6, r=0.5):
    pts = [(0, 0, r)]
    for i in range(1, n):
        th = math.pi * i / n
        for j in range(2 * n):
            ph = math.pi * j / n
            pts.append((r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph),
                        r * math.cos(th)))
    pts.append((0, 0, -r))
    seg, last = 2 * n, len(pts) - 1
    tris = [(0, 1 + j, 1 + (j + 1) % seg) for j in range(seg)]
    for i in range(n - 2):
        for j in range(seg):
            a, b = 1 + i * seg + j, 1 + i * seg + (j + 1) % seg
            tris += [(a, a + seg, b + seg), (a, b + seg, b)]
    base = 1 + (n - 2) * seg
    tris += [(base + j, last, base + (j + 1) % seg) for j in range(seg)]
    return pts, tris


def surface_seeds():
    pts, tris = sphere()
    seeds = {}
    s = "solid body\n"
    for t in tris:
        s += " facet normal 0 0 0\n  outer loop\n"
        for v in t:
            s += "   vertex %.9g %.9g %.9g\n" % pts[v]
        s += "  endloop\n endfacet\n"
    seeds["a.stl"] = (s + "endsolid body\n").encode()
    b = b"\0" * 80 + struct.pack("<I", len(tris))
    for t in tris:
        b += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *pts[v]) for v in t) + b"\0\0"
    seeds["b.stl"] = b
    o = "".join("v %.9g %.9g %.9g\n" % p for p in pts) + "g body\n"
    o += "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris)
    seeds["s.obj"] = o.encode()
    off = "OFF\n%d %d 0\n" % (len(pts), len(tris)) + "".join("%.9g %.9g %.9g\n" % p for p in pts)
    off += "".join("3 %d %d %d\n" % t for t in tris)
    seeds["s.off"] = off.encode()
    head = ("ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n")
    ply = head % ("ascii", len(pts), len(tris)) + "".join("%.9g %.9g %.9g\n" % p for p in pts)
    ply += "".join("3 %d %d %d\n" % t for t in tris)
    seeds["a.ply"] = ply.encode()
    for fmt, e in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        d = (head % (fmt, len(pts), len(tris))).encode()
        d += b"".join(struct.pack(e + "3f", *p) for p in pts)
        d += b"".join(struct.pack(e + "B3i", 3, *t) for t in tris)
        seeds["%s.ply" % fmt[7:9]] = d
    return seeds


TOKENS = [b"nan", b"-nan", b"inf", b"-inf", b"-1", b"0", b"1.5", b"4294967296", b"2147483648",
          b"-2147483649", b"1e308", b"1e-320", b"", b"abc", b"99999999999999999999", b"0x10",
          b"\x00", b"\xff\xfe", b"1e9", b"3e10", b"-0"]


def mutate(data, rng, text):
    d = bytearray(data)
    for _ in range(rng.randint(1, 3)):
        k = rng.randrange(7 if text else 6)
        if k == 0 and d:
            for _ in range(rng.randint(1, 8)):
                d[rng.randrange(len(d))] ^= 1 << rng.randrange(8)
        elif k == 1 and d:
            for _ in range(rng.randint(1, 4)):
                d[rng.randrange(len(d))] = rng.choice(b"\0\xff\n -9.\x7f\x01e")
        elif k == 2:
            del d[rng.randrange(len(d) + 1):]
        elif k == 3 and d:
            a = rng.randrange(len(d))
            chunk = d[a:a + rng.randint(1, 64)]
            if rng.random() < 0.5:
                p = rng.randrange(len(d) + 1)
                d[p:p] = chunk
            else:
                del d[a:a + len(chunk)]
        elif k == 4 and len(d) >= 4:
            p = rng.randrange(len(d) - 3) & ~3
            d[p:p + 4] = struct.pack("<I", rng.choice([0x7fffffff, 0xffffffff, 0x80000000, 50000000, 0]))
        elif k == 5:
            d += bytes(rng.randrange(256) for _ in range(rng.randrange(32)))
        else:
            toks = [m.start() for m in re.finditer(rb"(?<![^\s])\S", bytes(d))]
            if toks:
                a = rng.choice(toks)
                b = a
                while b < len(d) and not chr(d[b]).isspace():
                    b += 1
                d[a:b] = rng.choice(TOKENS)
    return bytes(d)


# ---------------------------------------------------------------- categories
def readers(P, work, rng, n_surface, n_mesh, n_yaml):
    seeds = surface_seeds()
    read_only = os.path.join(work, "read.yaml")
    with open(read_only, "w") as f:
        f.write("stages:\n  - read_surface\n  - classify\n")
    names = list(seeds)
    for i in range(n_surface):
        name = names[i % len(names)]
        d = tempfile.mkdtemp(dir=work)
        path = os.path.join(d, name)
        data = mutate(seeds[name], rng, name in ("a.stl", "s.obj", "s.off", "a.ply"))
        with open(path, "wb") as f:
            f.write(data)
        before = snapshot(d)
        rc, out, err, _ = run([P, "run", read_only, "--input", path], d)
        judge("readers: surfaces", rc, out, err, before, snapshot(d), f"{name} #{i}")
        shutil.rmtree(d)
    # Mesh files: a valid mesh of prismesh's own, in every format, then mutated.
    d0 = tempfile.mkdtemp(dir=work)
    with open(os.path.join(d0, "s.stl"), "wb") as f:
        f.write(seeds["b.stl"])
    for outputs in ("[m.ugrid,m.msh]", "m.lb8.ugrid", "m.b8.ugrid"):  # one .mapbc each
        rc, _, err, _ = run([P, "run", os.path.join(ROOT, "pipelines/default.yaml"), "--input",
                             "s.stl", "--set", "write.output=" + outputs], d0)
        assert rc == 0, err
    meshes = {n: open(os.path.join(d0, n), "rb").read() for n in ("m.ugrid", "m.lb8.ugrid", "m.b8.ugrid", "m.msh")}
    mapbc = open(os.path.join(d0, "m.mapbc"), "rb").read()
    for i in range(n_mesh):
        name = list(meshes)[i % 4]
        d = tempfile.mkdtemp(dir=work)
        spoil_mapbc = name != "m.msh" and i % 5 == 4
        with open(os.path.join(d, name), "wb") as f:
            f.write(meshes[name] if spoil_mapbc else mutate(meshes[name], rng, name in ("m.ugrid", "m.msh")))
        with open(os.path.join(d, "m.mapbc"), "wb") as f:
            f.write(mutate(mapbc, rng, True) if spoil_mapbc else mapbc)
        before = snapshot(d)
        rc, out, err, _ = run([P, "check", name], d)
        if rc == 1 and "INVALID" in out:  # read, judged invalid: the check's own verdict
            record("readers: meshes (check)", "invalid, said so")
        else:
            judge("readers: meshes (check)", rc, out, err, before, snapshot(d), f"{name} #{i}")
        shutil.rmtree(d)
    pipeline = open(os.path.join(ROOT, "pipelines/default.yaml"), "rb").read()
    for i in range(n_yaml):
        d = tempfile.mkdtemp(dir=work)
        with open(os.path.join(d, "s.stl"), "wb") as f:
            f.write(seeds["b.stl"])
        with open(os.path.join(d, "p.yaml"), "wb") as f:
            f.write(mutate(pipeline, rng, True))
        before = snapshot(d)
        rc, out, err, _ = run([P, "run", "p.yaml", "--input", "s.stl"], d)
        judge("readers: pipelines", rc, out, err, before, snapshot(d), f"p.yaml #{i}")
        shutil.rmtree(d)
    # Random bytes under every extension, and non-files.
    for i, ext in enumerate([".stl", ".obj", ".off", ".ply", ".ugrid", ".lb8.ugrid", ".msh", ".yaml"] * 4):
        d = tempfile.mkdtemp(dir=work)
        with open(os.path.join(d, "r" + ext), "wb") as f:
            f.write(bytes(rng.randrange(256) for _ in range(rng.choice([0, 1, 84, 300, 5000]))))
        before = snapshot(d)
        if ext in (".ugrid", ".lb8.ugrid", ".msh"):
            args = [P, "check", "r" + ext]
        elif ext == ".yaml":
            args = [P, "run", "r.yaml"]
        else:
            args = [P, "run", read_only, "--input", "r" + ext]
        rc, out, err, _ = run(args, d)
        if rc == 1 and "INVALID" in out:
            record("readers: random bytes", "invalid, said so")
        else:
            judge("readers: random bytes", rc, out, err, before, snapshot(d), "r" + ext)
        shutil.rmtree(d)
    for target, args in (("/dev/zero", ["run", read_only, "--input", "z.stl"]),
                         ("/dev/zero", ["run", "z.yaml"]), ("/dev/zero", ["check", "z.msh"]),
                         ("/dev/urandom", ["check", "z.lb8.ugrid"]), (".", ["run", read_only, "--input", "z.obj"])):
        d = tempfile.mkdtemp(dir=work)
        link = os.path.join(d, [a for a in args if a.startswith("z.")][0])
        os.symlink(target if target != "." else d, link)
        before = snapshot(d)
        rc, out, err, _ = run([P] + args, d, timeout=30)
        judge("readers: devices, directories", rc, out, err, before, snapshot(d), f"{link} -> {target}")
        shutil.rmtree(d)


# Every parameter: at its limits, past them, and garbage. Each value either meshes (judged by
# meshcheck and by the report saying what was asked) or is refused in one line.
PARAMETERS = {
    "read_surface.chord": ["1e-300", "1e-7", "1e-6", "1e6", "1e300", "0", "-1", "inf", "nan", "abc"],
    "read_surface.weld_tolerance": ["0", "1e-3", "1e-2", "-1", "nan"],
    "read_surface.check_intersections": ["false", "maybe", "1"],
    "farfield.D": ["1e-300", "1e-6", "0.01", "1e6", "1e12", "1e100", "1e308", "0", "-1", "inf"],
    "farfield.L": ["1e-300", "1e-12", "1e-3", "0.05", "1e6", "1e308", "0", "inf", "nan"],
    "classify.ridge_angle": ["1e-9", "1", "179.999", "180", "0", "nan"],
    "classify.concave_angle": ["1e-9", "179", "180", "-5"],
    "normals.visibility": ["1e-9", "0.999999", "1", "0"],
    "normals.improve_below": ["0", "1", "2"],
    "smooth_normals.rings": ["0", "20", "21", "1.5"],
    "smooth_normals.iterations": ["0", "1000", "1001"],
    "smooth_normals.saddle_rings": ["0", "100"],
    "smooth_normals.visibility": ["1e-9", "0.999999"],
    "layers.h1": ["1e-300", "1e-15", "1e-9", "0.01", "0.5", "1e308", "0", "-1e-4", "nan"],
    "layers.r": ["1e-300", "0.5", "0.999", "1", "1.0000001", "10", "100", "101", "0"],
    "layers.N": ["1", "2", "100", "500", "10000", "10001", "0", "-1", "2.5", "1e9"],
    "layers.H": ["1e-300", "1e-4", "0.5", "10", "1e308", "0", "inf"],
    "layers.fan_aspect": ["1", "1e9", "0.5", "1e10"],
    "layers.stretch": ["1", "10", "0.99", "10.1", "nan"],
    "collisions.gap": ["0", "1e3", "1e300", "-1"],
    "collisions.smooth_tries": ["0", "100", "101"],
    "collisions.contiguous_rings": ["0", "100"],
    "collisions.rings": ["0", "20"],
    "collisions.iterations": ["1", "1000"],
    "collisions.factor": ["1e-9", "0.999999", "1", "0"],
    "collisions.grade": ["1e-9", "1", "0"],
    "collisions.min_scale": ["1e-9", "0.999999", "1"],
    "collisions.rounds": ["1", "1000", "0"],
    "tetgen_fill.quality": ["1.0000001", "1.05", "1.1", "1e308", "1"],
    "tetgen_fill.min_dihedral": ["0", "25", "30", "31"],
    "tetgen_fill.size_scale": ["0.2", "10", "0.19", "11"],
    "tetgen_fill.grading": ["0", "1e-300", "1e-4", "0.003", "1", "1.1"],
    "tetgen_fill.split": ["false", "no", "2"],
    "write.output": ["x.stl", "[]", "[a.msh, a.vtu, a.ugrid]", "''", "/"],
    "report.print": ["false", "nope"],
}


def report_meets(report, key, value):
    """The report says what was asked (for the values it records)."""
    stage, k = key.split(".")
    try:
        v = float(value)
    except ValueError:
        return None
    got = {("layers", "h1"): report["layers"]["h1"], ("layers", "N"): report["layers"]["N"],
           ("layers", "H"): report["layers"]["H"], ("farfield", "D"): report["farfield"]["D"],
           ("farfield", "L"): report["farfield"]["L"], ("read_surface", "chord"): report["surface"]["chord"]}.get((stage, k))
    if got is None:
        return None
    if abs(got - v) > 1e-6 * abs(v):
        return f"{key} = {value} asked, report says {got}"
    return None


def parameters(P, MC, work, bodies):
    for key, values in PARAMETERS.items():
        for value, body in ((v, b) for v in values for b in bodies):
            d = tempfile.mkdtemp(dir=work)
            shutil.copy(body, os.path.join(d, "s.stl"))
            before = snapshot(d)
            rc, out, err, dt = run([P, "run", os.path.join(ROOT, "pipelines/default.yaml"), "--input", "s.stl",
                                    "--output", "m.lb8.ugrid", "--report", "r.json", "--set", f"{key}={value}"], d)

            def check():
                if key in ("write.output",):
                    return None
                if not os.path.exists(os.path.join(d, "m.lb8.ugrid")):
                    return "exit 0 but no mesh"
                c = subprocess.run([MC, "--surface", "s.stl", "m.lb8.ugrid"], cwd=d, capture_output=True)
                if c.returncode != 0:
                    return "meshcheck: " + c.stdout.decode(errors="replace")[-300:]
                return report_meets(json.load(open(os.path.join(d, "r.json"))), key, value)
            judge("parameters", rc, out, err, before, snapshot(d),
                  f"{os.path.basename(body)} {key}={value} ({dt:.1f} s)", check_mesh=check)
            shutil.rmtree(d)


# Values inside every numeric parameter's range, on catalog bodies (the wing also at y+ ~ 1, as
# a CFD user runs it): each must mesh valid or be refused before meshing (issue 18 item 5). A run
# that meshes and then fails its own final check, or runs out of mending, is a late refusal.
IN_RANGE = {
    "classify.ridge_angle": ["5", "15", "45", "60", "90", "150"],
    "classify.concave_angle": ["0.5", "2", "10", "30"],
    "normals.visibility": ["0.01", "0.3", "0.6"],
    "normals.improve_below": ["0.1", "0.9"],
    "smooth_normals.rings": ["1", "5", "20"],
    "smooth_normals.iterations": ["1", "100"],
    "layers.fan_aspect": ["2", "50", "2000", "5000", "1e5", "1e9"],
    "layers.stretch": ["1", "1.2", "4", "10"],
    "layers.N": ["3", "60"],
    "layers.r": ["1.05", "1.5", "2"],
    "collisions.gap": ["0.1", "5"],
    "collisions.factor": ["0.3", "0.95"],
    "collisions.grade": ["0.05", "0.9"],
    "collisions.min_scale": ["0.001", "0.5"],
    "tetgen_fill.grading": ["0.05", "0.5"],
    "tetgen_fill.size_scale": ["0.3", "5"],
    "tetgen_fill.min_dihedral": ["5", "25"],
}
CFD_WING = ["read_surface.chord=1", "layers.h1=8.5e-6", "layers.r=1.2", "layers.N=35"]
LATE = ("failed validation", "still collide", "template", "no second dividing edge", "TetGen failed")


def ranges(P, MC, work, catalog):
    cases = [(os.path.join(catalog, "11_naca0012_wing.stl"), CFD_WING)]
    cases += [(os.path.join(catalog, n), []) for n in
              ("11_naca0012_wing.stl", "10a_payload_sharp_rim.stl", "03_cube_missing_octant.stl",
               "06_two_cubes_saddle.stl", "10b_double_cone.stl")]
    for key, values in IN_RANGE.items():
        for value in values:
            for body, base in cases:
                if key == "layers.r" and base:
                    continue  # the CFD wing fixes r
                d = tempfile.mkdtemp(dir=work)
                shutil.copy(body, os.path.join(d, "s.stl"))
                sets = [a for kv in base + [f"{key}={value}"] for a in ("--set", kv)]
                before = snapshot(d)
                rc, out, err, dt = run([P, "run", os.path.join(ROOT, "pipelines/default.yaml"), "--input",
                                        "s.stl", "--output", "m.lb8.ugrid", "--report", "r.json"] + sets, d)
                detail = f"{os.path.basename(body)}{' (y+ 1)' if base else ''} {key}={value} ({dt:.1f} s)"
                last = err.strip().splitlines()[-1:] or [""]
                if rc == 1 and any(w in last[0] for w in LATE):
                    record("in-range values", "unmet", f"{detail}: late refusal: {last[0][:200]}")
                    shutil.rmtree(d)
                    continue

                def check():
                    c = subprocess.run([MC, "--surface", "s.stl", "m.lb8.ugrid"], cwd=d, capture_output=True)
                    return None if c.returncode == 0 else "meshcheck: " + c.stdout.decode(errors="replace")[-300:]
                judge("in-range values", rc, out, err, before, snapshot(d), detail, check_mesh=check)
                shutil.rmtree(d)


def outputs(P, work, body):
    cases = [
        ("--set", "write.output=[keep.msh,a_dir.vtu]"), ("--set", "write.output=[t.msh,t.msh]"),
        ("--set", "write.output=[s.ugrid,s.lb8.ugrid]"), ("--set", "write.output=[s.ugrid,./s.ugrid]"),
        ("--report", "missing/r.json"), ("--report", "s.stl"), ("--report", "./s.stl"),
        ("--report", "p.yaml"), ("--report", "keep.msh"), ("--output", "missing/m.msh"),
        ("--output", "a_dir.vtu"), ("--output", "/proc/m.msh"), ("--report", "/dev/null"),
        ("--output", "ro/m.msh"), ("--report", "ro/r.json"), ("--output", "link.msh"),
        ("--report", "hard.json"), ("--output", "x" * 300 + ".msh"), ("--output", "m.stl"),
        ("--output", ""), ("--report", ""), ("--output", "a_dir.vtu/"), ("--report", "sub/../keep.msh"),
        ("--set", "tetgen_fill.save_input=s"), ("--set", "tetgen_fill.save_input=keep"),
    ]
    for opt, value in cases:
        d = tempfile.mkdtemp(dir=work)
        shutil.copy(body, os.path.join(d, "s.stl"))
        shutil.copy(os.path.join(ROOT, "pipelines/default.yaml"), os.path.join(d, "p.yaml"))
        with open(os.path.join(d, "keep.msh"), "w") as f:
            f.write("keep")
        with open(os.path.join(d, "keep.node"), "w") as f:
            f.write("keep")
        os.mkdir(os.path.join(d, "a_dir.vtu"))
        os.mkdir(os.path.join(d, "sub"))
        os.mkdir(os.path.join(d, "ro"))
        os.chmod(os.path.join(d, "ro"), 0o555)
        os.symlink("s.stl", os.path.join(d, "link.msh"))
        os.link(os.path.join(d, "s.stl"), os.path.join(d, "hard.json"))
        before = snapshot(d)
        args = [P, "run", "p.yaml", "--input", "s.stl"]
        args += [opt, value] if opt != "--set" else ["--set", value]
        rc, out, err, _ = run(args, d)
        after = snapshot(d)
        if rc == 0:  # written: nothing the run reads changed, nothing else that existed either
            lost = [n for n in before if n not in ("keep.msh", "keep.node") and before[n] != after.get(n)]
            if lost or after.get("s.stl") != before["s.stl"]:
                record("outputs", "changed", f"{opt} {value}: exit 0 changed {lost}")
                os.chmod(os.path.join(d, "ro"), 0o755)
                shutil.rmtree(d)
                continue
        judge("outputs", rc, out, err, before, after, f"{opt} {value}")
        os.chmod(os.path.join(d, "ro"), 0o755)
        shutil.rmtree(d)
    # Two runs at once on one output: both succeed, and the files left are one run's, whole.
    for i in range(4):
        d = tempfile.mkdtemp(dir=work)
        shutil.copy(body, os.path.join(d, "s.stl"))
        args = [P, "run", os.path.join(ROOT, "pipelines/default.yaml"), "--input", "s.stl", "--output", "m.ugrid",
                "--report", "r.json"]
        a = subprocess.Popen(args, cwd=d, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        b = subprocess.Popen(args + ["--set", "layers.N=%d" % (5 + i)], cwd=d, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        ra, rb = a.wait(timeout=LIMIT_S), b.wait(timeout=LIMIT_S)
        c = subprocess.run([P, "check", "m.ugrid", "--surface", "s.stl"], cwd=d, capture_output=True)
        temps = [n for n in os.listdir(d) if n.startswith(".prismesh-")]
        if ra != 0 or rb != 0 or c.returncode != 0 or temps:
            record("outputs: two runs, one output", "changed", f"exits {ra} {rb}, check {c.returncode}, {temps}")
        else:
            record("outputs: two runs, one output", "exit 0, valid")
        shutil.rmtree(d)


def signals(P, work, rng, n):
    from_pipeline = os.path.join(ROOT, "pipelines/default.yaml")
    big = os.path.join(work, "big.stl")
    subprocess.run([P, "shape", "sphere", "spacing=0.03", "--output", big], check=True, capture_output=True)
    d = tempfile.mkdtemp(dir=work)
    _, _, _, duration = run([P, "run", from_pipeline, "--input", big, "--set", "write.output=[m.ugrid,m.vtu]",
                             "--report", "r.json"], d)
    shutil.rmtree(d)
    for i in range(n):
        d = tempfile.mkdtemp(dir=work)
        shutil.copy(big, os.path.join(d, "s.stl"))
        for name in ("m.ugrid", "m.mapbc", "m.vtu", "r.json"):
            with open(os.path.join(d, name), "w") as f:
                f.write("previous " + name)
        before = snapshot(d)
        sig = rng.choice([signal.SIGINT, signal.SIGTERM, signal.SIGHUP])
        delay = rng.uniform(0.02, 1.1 * duration)  # some while reading, some at the renames
        p = subprocess.Popen([P, "run", from_pipeline, "--input", "s.stl", "--set", "write.output=[m.ugrid,m.vtu]",
                              "--report", "r.json"], cwd=d, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        time.sleep(delay)
        p.send_signal(sig)
        try:
            p.wait(timeout=LIMIT_S)
        except subprocess.TimeoutExpired:
            p.kill()
            record("signals", "hang", f"{sig.name} at {delay:.2f} s")
            shutil.rmtree(d)
            continue
        time.sleep(0.2)
        after = snapshot(d)
        workers = subprocess.run(["pgrep", "-f", "prismesh-tetgen " + str(p.pid)], capture_output=True).stdout
        temps = [n for n in after if n.startswith(".prismesh-")]
        outputs = ("m.ugrid", "m.mapbc", "m.vtu", "r.json")
        old = all(after.get(n) == before[n] for n in outputs)
        new = all(after.get(n) != before[n] for n in outputs)
        detail = f"{sig.name} at {delay:.2f} s, exit {p.returncode}"
        if temps or workers or not (old or new) or set(after) != set(before):
            record("signals", "changed", f"{detail}: temporaries {temps}, workers {workers}, "
                                         f"mixed outputs {not (old or new)}")
        elif new:
            record("signals", "finished first")
        else:
            record("signals", "stopped, nothing changed")
        shutil.rmtree(d)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=os.path.join(ROOT, "build/bin/prismesh"))
    ap.add_argument("--meshcheck", default=os.path.join(ROOT, "build/bin/meshcheck"))
    ap.add_argument("--seed", type=int, default=17)
    ap.add_argument("--only", default="readers,parameters,outputs,signals")
    ap.add_argument("--catalog", default=os.path.join(ROOT, "../shared/geometry/catalog"),
                    help="catalog surfaces for the in-range values (--only ranges)")
    ap.add_argument("-v", action="store_true", help="print every case")
    a = ap.parse_args()
    global verbose
    verbose = a.v
    P, MC = os.path.abspath(a.bin), os.path.abspath(a.meshcheck)
    rng = random.Random(a.seed)
    work = tempfile.mkdtemp(prefix="prismesh_hostile_")
    body = os.path.join(work, "body.stl")
    subprocess.run([P, "shape", "sphere", "spacing=0.12", "--output", body], check=True, capture_output=True)
    rims = os.path.join(work, "rims.stl")  # sharp convex rims: fans, blends, corners
    subprocess.run([P, "shape", "cylinder", "spacing=0.1", "--output", rims], check=True, capture_output=True)
    t0 = time.time()
    only = a.only.split(",")
    if "readers" in only:
        print("readers ...", flush=True)
        readers(P, work, rng, 240, 100, 60)
    if "parameters" in only:
        print("parameters ...", flush=True)
        parameters(P, MC, work, [body, rims])
    if "ranges" in only:
        print("in-range values ...", flush=True)
        ranges(P, MC, work, a.catalog)
    if "outputs" in only:
        print("outputs ...", flush=True)
        outputs(P, work, body)
    if "signals" in only:
        print("signals ...", flush=True)
        signals(P, work, rng, 30)
    shutil.rmtree(work, ignore_errors=True)
    total = sum(sum(v.values()) for v in results.values())
    print(f"\n{total} cases in {time.time() - t0:.0f} s, {len(defects)} defects\n")
    print("| category | cases | outcomes |\n|---|---|---|")
    for cat, v in results.items():
        print(f"| {cat} | {sum(v.values())} | " + ", ".join(f"{k} {n}" for k, n in sorted(v.items())) + " |")
    return 1 if defects else 0


if __name__ == "__main__":
    sys.exit(main())
