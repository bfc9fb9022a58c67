#!/usr/bin/env python3
"""Writes tests/corpus/bad/: the malformed and hostile inputs of issue 14 and design/bad-input.md,
one small file each, and tests/corpus/bad-inputs.tsv, what SpiralCool must do with each.

Run it from anywhere: python3 tests/corpus/make_corpus.py. The files are checked in; the script
says how each was made. The test Corpus.EveryBadInputGetsItsTreatment (tests/cli/corpus_test.cpp)
runs every row.

Columns of bad-inputs.tsv (tab-separated):
  file     under tests/corpus/bad/
  command  spiral (a mesh as a working surface, --pitch 20), run (a part or a STEP file), job (run
           --job FILE over the embedded helmet)
  status   the exit status: 2 refused, 1 written with a check failed or no channel, 0 written
  expect   a piece of the one error line (status 2) or of stderr (0, 1)
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
BAD = os.path.join(HERE, "bad")

rows = []

# Inputs the fuzzers found (tests/fuzz), kept byte for byte as bad/fuzz_*: file, command, status,
# a piece of the line.
FOUND = [
    # An ASCII PLY whose vertex line has a fourth value: OpenMesh reads the body token by token, so
    # every later record shifts, a coordinate becomes a face's list count, and the read grew to
    # 9 GB (fuzz_ply, seed 1, in its first 30 s).
    ("fuzz_ply_shifted_record.ply", "spiral", 2, "more than its header declares"),
    # The box of step_box() with one entity reference mutated: OpenCASCADE's face translator
    # dereferences a null handle (SIGSEGV in StepToTopoDS_TranslateFace::Init; fuzz_step, seed 1,
    # its 36th input). Read in a child process, it is one line.
    ("fuzz_step_translator_crash.step", "run", 2, "OpenCASCADE crashed reading it"),
]


def put(name, data, command, status, expect):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(BAD, name), "wb") as f:
        f.write(data)
    rows.append((name, command, str(status), expect))


def garbage(n, seed):
    # A fixed byte stream (an LCG), not os.urandom: the corpus is the same on every run.
    out, x = bytearray(), seed
    for _ in range(n):
        x = (1103515245 * x + 12345) & 0x7FFFFFFF
        out.append((x >> 16) & 0xFF)
    return bytes(out)


def plate(n=10, size=200.0):
    """An n × n grid of squares (two triangles each), size mm across: an open working surface."""
    pts = [(size * i / n, size * j / n, 0.0) for j in range(n + 1) for i in range(n + 1)]
    tris = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            tris += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return pts, tris


def ring_triangles(rings):
    """The triangles of a disk of `rings` rings round a centre vertex 0, ring k holding 6k vertices
    in order of angle (vertex numbers run ring by ring): strips walked by angle between
    neighbouring rings. Also tests/bench/hemisphere_obj.py's."""
    start = [0] + [1 + 3 * (k - 1) * k for k in range(1, rings + 1)]
    tris = []
    for k in range(1, rings + 1):
        inner = [0] if k == 1 else [start[k - 1] + i for i in range(6 * (k - 1))]
        outer = [start[k] + i for i in range(6 * k)]
        ni, no = len(inner), len(outer)
        i = o = 0
        # Walk both rings by angle, always advancing the one whose next vertex comes first.
        while i < ni or o < no:
            ai = (i + 1) / ni if ni > 1 else 2.0
            ao = (o + 1) / no
            if o < no and (i >= ni or ni == 1 or ao <= ai):
                tris.append((inner[i % ni], outer[o], outer[(o + 1) % no]))
                o += 1
            else:
                tris.append((inner[i % ni], outer[o % no], inner[(i + 1) % ni]))
                i += 1
    return tris


def disk(rings=10, radius=100.0):
    """A disk of radius mm: a centre and rings of 6k vertices. A working surface on which the
    spiral passes every check, for the inputs that are read with repairs."""
    pts = [(0.0, 0.0, 0.0)]
    for k in range(1, rings + 1):
        for i in range(6 * k):
            a = 2 * math.pi * i / (6 * k)
            pts.append((radius * k / rings * math.cos(a), radius * k / rings * math.sin(a), 0.0))
    return pts, ring_triangles(rings)


def obj(pts, faces, one_based=True):
    s = "".join("v %r %r %r\n" % p for p in pts)
    k = 1 if one_based else 0
    s += "".join("f " + " ".join(str(i + k) for i in f) + "\n" for f in faces)
    return s


def stl_binary(tris, header=b"binary STL from make_corpus.py", count=None):
    h = header.ljust(80, b" ")[:80]
    body = b"".join(
        struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0"
        for t in tris)
    return h + struct.pack("<I", len(tris) if count is None else count) + body


def stl_ascii(tris):
    s = "solid corpus\n"
    for t in tris:
        s += " facet normal 0 0 1\n  outer loop\n"
        s += "".join("   vertex %s %s %s\n" % tuple(p) for p in t)
        s += "  endloop\n endfacet\n"
    return s + "endsolid corpus\n"


def ply_ascii(pts, faces, vertex_count=None, face_count=None):
    s = "ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n" \
        "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n" % (
            len(pts) if vertex_count is None else vertex_count,
            len(faces) if face_count is None else face_count)
    s += "".join("%s %s %s\n" % p for p in pts)
    s += "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)
    return s


def off(pts, faces, counts=None):
    s = "OFF\n%d %d 0\n" % ((len(pts), len(faces)) if counts is None else counts)
    s += "".join("%s %s %s\n" % p for p in pts)
    s += "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)
    return s


TRI = [(0.0, 0.0, 0.0), (50.0, 0.0, 0.0), (0.0, 50.0, 0.0)]


def step_box(x=60.0, y=40.0, z=20.0, nan_at=None):
    """A minimal AP214 box: 8 points, 12 edges, 6 faces, one closed shell, one solid."""
    p = [(0, 0, 0), (x, 0, 0), (x, y, 0), (0, y, 0), (0, 0, z), (x, 0, z), (x, y, z), (0, y, z)]
    lines, n = [], [0]

    def e(text):
        n[0] += 1
        lines.append("#%d=%s;" % (n[0], text))
        return n[0]

    def num(v):
        return "%r" % float(v)

    pts = []
    for k, q in enumerate(p):
        c = [num(v) for v in q]
        if nan_at == k:
            c[2] = "NAN"  # not a STEP real: OpenCASCADE's reader takes it as NaN
        pts.append(e("CARTESIAN_POINT('',(%s))" % ",".join(c)))
    verts = [e("VERTEX_POINT('',#%d)" % q) for q in pts]

    def d(v):
        return e("DIRECTION('',(%s))" % ",".join(num(a) for a in v))

    edges = {}

    def edge(a, b):
        if (a, b) in edges:
            return edges[(a, b)], True
        if (b, a) in edges:
            return edges[(b, a)], False
        v = [p[b][i] - p[a][i] for i in range(3)]
        ln = math.sqrt(sum(t * t for t in v))
        vec = e("VECTOR('',#%d,%s)" % (d([t / ln for t in v]), num(ln)))
        line = e("LINE('',#%d,#%d)" % (pts[a], vec))
        ec = e("EDGE_CURVE('',#%d,#%d,#%d,.T.)" % (verts[a], verts[b], line))
        edges[(a, b)] = ec
        return ec, True

    faces = []
    quads = [((0, 3, 2, 1), (0, 0, -1)), ((4, 5, 6, 7), (0, 0, 1)), ((0, 1, 5, 4), (0, -1, 0)),
             ((1, 2, 6, 5), (1, 0, 0)), ((2, 3, 7, 6), (0, 1, 0)), ((3, 0, 4, 7), (-1, 0, 0))]
    for q, normal in quads:
        oes = []
        for i in range(4):
            ec, same = edge(q[i], q[(i + 1) % 4])
            oes.append(e("ORIENTED_EDGE('',*,*,#%d,%s)" % (ec, ".T." if same else ".F.")))
        loop = e("EDGE_LOOP('',(%s))" % ",".join("#%d" % o for o in oes))
        bound = e("FACE_OUTER_BOUND('',#%d,.T.)" % loop)
        ref = [1, 0, 0] if abs(normal[0]) < 0.5 else [0, 1, 0]
        axis = e("AXIS2_PLACEMENT_3D('',#%d,#%d,#%d)" % (pts[q[0]], d(normal), d(ref)))
        plane = e("PLANE('',#%d)" % axis)
        faces.append(e("ADVANCED_FACE('',(#%d),#%d,.T.)" % (bound, plane)))
    shell = e("CLOSED_SHELL('',(%s))" % ",".join("#%d" % f for f in faces))
    solid = e("MANIFOLD_SOLID_BREP('box',#%d)" % shell)
    origin = e("CARTESIAN_POINT('',(0.,0.,0.))")
    world = e("AXIS2_PLACEMENT_3D('',#%d,#%d,#%d)" % (origin, d((0, 0, 1)), d((1, 0, 0))))
    ctx = e("( GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#%d)) "
            "GLOBAL_UNIT_ASSIGNED_CONTEXT((#%d,#%d,#%d)) REPRESENTATION_CONTEXT('',''))" %
            (n[0] + 2, n[0] + 3, n[0] + 4, n[0] + 5))
    e("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),#%d,'','')" % (n[0] + 2))
    e("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.) )")
    e("( NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.) )")
    e("( NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT() )")
    app = e("APPLICATION_CONTEXT('automotive design')")
    pc = e("PRODUCT_CONTEXT('',#%d,'mechanical')" % app)
    prod = e("PRODUCT('box','box','',(#%d))" % pc)
    form = e("PRODUCT_DEFINITION_FORMATION('','',#%d)" % prod)
    pdc = e("PRODUCT_DEFINITION_CONTEXT('part definition',#%d,'design')" % app)
    pd = e("PRODUCT_DEFINITION('design','',#%d,#%d)" % (form, pdc))
    pds = e("PRODUCT_DEFINITION_SHAPE('','',#%d)" % pd)
    rep = e("ADVANCED_BREP_SHAPE_REPRESENTATION('',(#%d,#%d),#%d)" % (world, solid, ctx))
    e("SHAPE_DEFINITION_REPRESENTATION(#%d,#%d)" % (pds, rep))
    head = ("ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('corpus'),'2;1');\n"
            "FILE_NAME('box.step','',(''),(''),'','','');\n"
            "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n")
    return head + "\n".join(lines) + "\nENDSEC;\nEND-ISO-10303-21;\n"


def main():
    os.makedirs(BAD, exist_ok=True)
    for f in os.listdir(BAD):
        if not f.startswith("fuzz_"):  # the fuzzers' findings are kept as they were found
            os.remove(os.path.join(BAD, f))
    for name, command, status, expect in FOUND:
        rows.append((name, command, str(status), expect))
    pts, tris = plate()
    soup = [[pts[i] for i in t] for t in tris]

    # --- OBJ ---------------------------------------------------------------------------------
    put("obj_empty.obj", "", "spiral", 2, "obj_empty.obj: ")
    put("obj_no_faces.obj", "".join("v %r %r %r\n" % p for p in pts), "spiral", 2, "no faces")
    put("obj_nan.obj", obj([(float("nan"), 0.0, 0.0)] + pts[1:], tris),
        "spiral", 2, "non-finite")
    put("obj_inf.obj", obj(pts[:5] + [(0.0, float("inf"), 0.0)] + pts[6:], tris), "spiral", 2,
        "non-finite")
    put("obj_absurd.obj", obj(pts[:3] + [(1e300, 0.0, 0.0)] + pts[4:], tris), "spiral", 2,
        "absurd")
    put("obj_index_zero.obj", obj(pts, tris, one_based=False), "spiral", 2, "index")
    put("obj_index_out_of_range.obj", obj(pts, tris) + "f 1 2 999\n", "spiral", 2, "index")
    put("obj_bad_negative_index.obj", obj(pts, tris) + "f -1 -2 -500\n", "spiral", 2, "index")
    # A third face on the edge between the plate's vertices 2 and 13 (a fin).
    fin = obj(pts, tris) + "f 2 13 %d\n" % (len(pts) // 2)
    put("obj_nonmanifold_edge.obj", fin, "spiral", 2, "non-manifold")
    # A face folded back over its two neighbours at the plate's corner: manifold, and flipped
    # to agree with them, but it lies over them.
    put("obj_folded_face.obj", obj(pts, tris) + "f 1 2 12\n", "spiral", 1, "flipped 1 face")
    # Two plates sharing one corner vertex only (a bow tie): the second starts at the first's
    # last corner.
    n0, corner = len(pts), pts[-1]
    p2 = pts + [(corner[0] + x, corner[1] + y, z) for (x, y, z) in pts[1:]]

    def idx2(k):
        return n0 - 1 if k == 0 else n0 + k - 1

    tris2 = tris + [tuple(idx2(k) for k in t) for t in tris]
    put("obj_nonmanifold_vertex.obj", obj(p2, tris2), "spiral", 2, "non-manifold")
    put("obj_binary_garbage.obj", garbage(4096, 1), "spiral", 2, "obj_binary_garbage.obj: ")
    put("obj_short_vertex.obj", "v 1 2\nv 3 4 5\nv 6 7 8\nf 1 2 3\n", "spiral", 2,
        "obj_short_vertex.obj: ")
    put("obj_zero_area_only.obj", obj([(0.0, 0, 0), (10.0, 0, 0), (20.0, 0, 0), (30.0, 0, 0)],
                                      [(0, 1, 2), (1, 2, 3)]), "spiral", 2, "no face is left")
    put("obj_single_triangle.obj", obj(TRI, [(0, 1, 2)]), "spiral", 1, "no channel fits")
    dp, dt = disk()
    dsoup = [[dp[i] for i in t] for t in dt]
    put("obj_disk.obj", obj(dp, dt), "spiral", 0, "")
    flipped = [t if k % 3 else (t[0], t[2], t[1]) for k, t in enumerate(dt)]
    put("obj_flipped_faces.obj", obj(dp, flipped), "spiral", 0, "flipped")
    put("obj_duplicated_faces.obj", obj(dp, dt + dt[:10]), "spiral", 0, "duplicate")
    put("obj_zero_area_faces.obj", obj(dp, dt + [(1, 2, 2), (3, 3, 3)]), "spiral", 0,
        "zero-area")

    # --- STL ---------------------------------------------------------------------------------
    put("stl_empty.stl", "", "spiral", 2, "stl_empty.stl: ")
    put("stl_binary_truncated.stl", stl_binary(soup)[:84 + 50 * 20 + 17], "spiral", 2,
        "header says")
    put("stl_binary_count_huge.stl", stl_binary(soup[:3], count=0xFFFFFFFF), "spiral", 2,
        "header says")
    put("stl_binary_zero_faces.stl", stl_binary([]), "spiral", 2, "no vertices")
    put("stl_binary_header_solid.stl", stl_binary(dsoup, header=b"solid exported by a CAD system"),
        "spiral", 0, "")
    put("stl_binary_repeated_triangle.stl", stl_binary([TRI] * 5), "spiral", 1, "no channel fits")
    put("stl_binary_nan.stl", stl_binary(soup[:7] + [[(0.0, float("nan"), 0.0)] + soup[7][1:]] +
                                         soup[8:]), "spiral", 2, "non-finite")
    put("stl_binary_longer.stl", stl_binary(dsoup) + b"\0" * 50 * 3, "spiral", 0, "header says")
    put("stl_binary_garbage.stl", garbage(3001, 2), "spiral", 2, "stl_binary_garbage.stl: ")
    put("stl_ascii_nan.stl", stl_ascii([[(float("nan"), 0.0, 0.0)] + soup[0][1:]] + soup[1:]),
        "spiral", 2, "non-finite")
    asc = stl_ascii(soup)
    put("stl_ascii_truncated.stl", asc[:len(asc) // 2], "spiral", 2, "stl_ascii_truncated.stl: ")
    put("stl_ascii_words.stl", "solid words\n facet normal a b c\n  outer loop\n   vertex one two "
        "three\n   vertex 1 2 3\n   vertex 4 5 6\n  endloop\n endfacet\nendsolid words\n", "spiral", 2,
        "stl_ascii_words.stl: ")

    # --- PLY ---------------------------------------------------------------------------------
    put("ply_empty.ply", "", "spiral", 2, "ply_empty.ply: ")
    put("ply_vertex_count_huge.ply", ply_ascii(pts, tris, vertex_count=4000000000), "spiral", 2,
        "ply_vertex_count_huge.ply: ")
    hdr = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
           "property float y\nproperty float z\nelement face 1\n"
           "property list uint16 int vertex_indices\nend_header\n").encode()
    put("ply_list_length_huge.ply",
        hdr + b"".join(struct.pack("<3f", *p) for p in TRI) + struct.pack("<H", 0xFFFF) +
        struct.pack("<3i", 0, 1, 2), "spiral", 2, "says 65535 items")
    put("ply_list_count_uint.ply", hdr.replace(b"list uint16 int", b"list uint int") +
        b"".join(struct.pack("<3f", *p) for p in TRI) + struct.pack("<I", 3) +
        struct.pack("<3i", 0, 1, 2), "spiral", 2, "a list count of type 'uint' cannot be read")
    put("ply_counts_beyond_file.ply", ply_ascii(pts[:10], [], vertex_count=100, face_count=50),
        "spiral", 2, "ply_counts_beyond_file.ply: ")
    put("ply_bad_index.ply", ply_ascii(pts, tris + [(0, 1, 5000)]), "spiral", 2, "index")
    put("ply_nan.ply", ply_ascii([(float("nan"), 0.0, 0.0)] + pts[1:], tris), "spiral", 2,
        "non-finite")
    put("ply_no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n",
        "spiral", 2, "ply_no_end_header.ply: ")
    put("ply_binary_garbage.ply", b"ply\n" + garbage(2000, 3), "spiral", 2,
        "ply_binary_garbage.ply: ")
    put("ply_crlf.ply", ply_ascii(dp, dt).replace("\n", "\r\n"), "spiral", 0, "")

    # --- OFF ---------------------------------------------------------------------------------
    put("off_empty.off", "", "spiral", 2, "off_empty.off: ")
    put("off_counts_huge.off", "OFF\n999999999 999999999 0\n0 0 0\n", "spiral", 2,
        "off_counts_huge.off: ")
    put("off_bad_index.off", off(pts, tris + [(0, 1, -7)]), "spiral", 2, "index")
    put("off_nan.off", off(pts[:4] + [(0.0, 0.0, float("nan"))] + pts[5:], tris), "spiral", 2,
        "non-finite")
    put("off_garbage.off", b"OFF\n" + garbage(1500, 4), "spiral", 2, "off_garbage.off: ")

    # --- STEP --------------------------------------------------------------------------------
    put("step_empty.step", "", "run", 2, "step_empty.step: ")
    put("step_no_solids.step", "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('x'),'2;1');\n"
        "FILE_NAME('x','',(''),(''),'','','');\nFILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\n"
        "DATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\nENDSEC;\nEND-ISO-10303-21;\n", "run", 2,
        "step_no_solids.step: ")
    put("step_nan_point.step", step_box(nan_at=6), "run", 2, "step_nan_point.step: ")
    put("step_garbage.step", garbage(5000, 5), "run", 2, "step_garbage.step: ")
    box = step_box()
    put("step_truncated.step", box[:len(box) // 2], "run", 2, "step_truncated.step: ")

    # --- job files (run --job, over the helmet) ----------------------------------------------
    jobs = [
        ("job_syntax.toml", "[channel\nbore = 10\n", "line 1"),
        ("job_unknown_section.toml", "[chanel]\nbore = 10\n", "[chanel]: unknown section"),
        ("job_unknown_key.toml", "[tube]\nouter = 12\n", "[tube] outer: unknown key"),
        ("job_wrong_type.toml", "[tube]\nod = \"twelve\"\n", "[tube] od"),
        ("job_negative_diameter.toml", "[tube]\nod = -12\n", "[tube] od"),
        ("job_nan.toml", "[channel]\npitch = nan\n", "[channel] pitch"),
        ("job_pitch_below_bore.toml", "[channel]\npitch = 6\n", "is less than the bore"),
        ("job_tube_wider_than_pitch.toml", "[tube]\nod = 16\n[channel]\npitch = 14\n",
         "is less than the tube's OD"),
        ("job_depth_below_tube_and_steel.toml", "[channel]\ndepth = 8\n", "[channel] depth: 8 mm"),
        ("job_dies_below_min_clr.toml", "[bender]\nprocess = \"rotary-draw\"\ndies = [20, 24]\n"
         "min_clr = 36\n", "is larger than every die"),
        ("job_bore_not_tube.toml", "[channel]\nbore = 10\n[tube]\nod = 0.5\nwall = 0.1\n",
         "is not the tube's inner diameter"),
        ("job_wall_too_thick.toml", "[tube]\nod = 12\nwall = 6\n", "[tube] wall"),
        ("job_tolerance_too_fine.toml", "[bender]\ntolerance = 1e-6\n", "is finer than"),
        ("job_missing_part_file.toml", "[part]\nfile = \"no_such_part.stl\"\n", "no such file"),
    ]
    for name, text, expect in jobs:
        put(name, text, "job", 2, expect)
    put("job_binary_garbage.toml", garbage(700, 6), "job", 2, "job_binary_garbage.toml: ")

    # --- good seeds for the fuzzers (tests/fuzz): well-formed files of each format ----------------
    seeds = os.path.join(HERE, "seeds")
    os.makedirs(seeds, exist_ok=True)
    for f in os.listdir(seeds):
        os.remove(os.path.join(seeds, f))

    def seed(name, data):
        with open(os.path.join(seeds, name), "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)

    seed("disk.obj", obj(dp, dt))
    seed("plate_quads.obj", "v 0 0 0\nv 50 0 0\nv 0 50 0\nv 50 50 0\nv 100 0 0\nv 100 50 0\n"
         "f 1 2 4 3\nf 2 5 6 4\n")
    seed("disk_ascii.stl", stl_ascii(dsoup[:40]))
    seed("disk_binary.stl", stl_binary(dsoup))
    seed("disk.ply", ply_ascii(dp, dt))
    seed("disk_binary.ply", hdr.replace(b"list uint16 int", b"list uchar int") +
         b"".join(struct.pack("<3f", *p) for p in TRI) + struct.pack("<B", 3) +
         struct.pack("<3i", 0, 1, 2))
    seed("disk.off", off(dp, dt))
    seed("box.step", step_box())
    seed("job_full.toml", "[part]\nbuiltin = \"phone-cover\"\nthickness = 2\n[material]\n"
         "plastic = \"PP\"\n[process]\ncycle_time = 15\n[channel]\nbore = 8\ndepth = 11\n"
         "[tube]\nod = 10\nwall = 1\n[bender]\nprocess = \"rotary-draw\"\ndies = [30, 45]\n"
         "[[ejector_pin]]\nat = [0, 0, 0]\ndiameter = 6\n[[keep_out]]\nbox = [0, 0, 0, 1, 1, 1]\n"
         "[output]\nstep = false\n")

    with open(os.path.join(HERE, "bad-inputs.tsv"), "w") as f:
        f.write("file\tcommand\tstatus\texpect\n")
        for r in sorted(rows):
            f.write("\t".join(r) + "\n")
    print("%d files in %s" % (len(rows), BAD))


if __name__ == "__main__":
    main()
