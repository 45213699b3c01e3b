"""Round trips between io/ and the programs users bring meshes from: meshio, Gmsh and VTK.

Run with Debian's python (/usr/bin/python3, which sees python3-meshio, python3-vtk9 and
python3-gmsh): real_clients.py TOOL DATA_DIR [--write-test-data DIR]
TOOL is io_mesh_file_tool (dump / write). Each client that is installed writes the two-region
Gmsh mesh in its formats, which io/ must read back with the same points, tets and labels; and
reads what io/ writes, which must give the same. Clients that are missing are skipped; exit 77
(ctest's skip) when none is there, 1 on any mismatch.
With --write-test-data, the files the clients wrote are copied to DIR (the committed ones in
data/io-tests/external/ came from here).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

TOOL, DATA = sys.argv[1], sys.argv[2]
KEEP = sys.argv[4] if len(sys.argv) > 4 and sys.argv[3] == "--write-test-data" else None
failures = []
checks = 0


def run(*args):
    p = subprocess.run(list(args), capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(" ".join(args) + ": " + p.stderr.strip())
    return p.stdout


def dump(path):
    return json.loads(run(TOOL, "dump", path))


def ours(src, out, *options):
    run(TOOL, "write", src, out, *options)
    return out


def same(what, want, got, tol=0.0):
    """want/got: dicts with points, tets, labels (lists); labels [] means none."""
    global checks
    checks += 1
    problems = []
    if len(want["points"]) != len(got["points"]):
        problems.append("%d points, expected %d" % (len(got["points"]), len(want["points"])))
    else:
        for i, (p, q) in enumerate(zip(want["points"], got["points"])):
            if any(abs(a - b) > tol * max(1.0, abs(a)) for a, b in zip(p, q)):
                problems.append("point %d is %s, expected %s" % (i, q, p))
                break
    if [list(t) for t in want["tets"]] != [list(t) for t in got["tets"]]:
        problems.append("tets differ (%d vs %d)" % (len(got["tets"]), len(want["tets"])))
    if list(want["labels"]) != list(got["labels"]):
        problems.append("labels differ: %s... vs %s..." % (list(got["labels"])[:6],
                                                           list(want["labels"])[:6]))
    print(("ok   " if not problems else "FAIL ") + what)
    for p in problems:
        print("     " + p)
    if problems:
        failures.append(what)


def canonical(mesh):
    """The mesh without its numbering: each tet as its sorted corner coordinates, with its
    label, sorted (for a client that renumbers nodes and elements, as Gmsh does)."""
    pts = [tuple(p) for p in mesh["points"]]
    labels = list(mesh["labels"]) or [0] * len(mesh["tets"])
    tets = sorted((tuple(sorted(pts[v] for v in t)), labels[i])
                  for i, t in enumerate(mesh["tets"]))
    return {"points": sorted(pts), "tets": [list(x) for x in tets], "labels": []}


def keep(path, name):
    if KEEP:
        shutil.copy(path, os.path.join(KEEP, name))


def available(module):
    try:
        __import__(module)
        return True
    except Exception:
        return False


tmp = tempfile.mkdtemp(prefix="cautery-clients-")
reference_msh = os.path.join(DATA, "io-tests", "external", "gmsh_two_22.msh")
ref = dump(reference_msh)
assert len(ref["tets"]) == 200 and sorted(set(ref["labels"])) == [5, 7], "reference mesh"
clients = []

# --- Gmsh -----------------------------------------------------------------------------
gmsh_cmd = shutil.which("gmsh")
if gmsh_cmd:
    version = subprocess.run([gmsh_cmd, "--version"], capture_output=True, text=True)
    clients.append("gmsh " + (version.stdout + version.stderr).strip())
    geo = os.path.join(DATA, "io-tests", "external", "two_regions.geo")
    for fmt, binary in (("msh22", True), ("msh41", True), ("msh41", False)):
        out = os.path.join(tmp, "gmsh_%s%s.msh" % (fmt, "_bin" if binary else ""))
        run(gmsh_cmd, geo, "-3", "-format", fmt, *(["-bin"] if binary else []), "-o", out)
        keep(out, "gmsh_two_%s%s.msh" % (fmt[3:], "_binary" if binary else ""))
        # The reference is Gmsh's ascii, which keeps 16 digits.
        same("gmsh writes %s%s, io/ reads it" % (fmt, " -bin" if binary else ""), ref,
             dump(out), 1e-15)
    # Gmsh reads ours and saves it again as 2.2 (elements of physical groups, both tags).
    for options, name in ((["--msh", "22"], "2.2"), (["--msh", "22", "--binary"], "2.2 binary"),
                          (["--msh", "41"], "4.1"), (["--msh", "41", "--binary"], "4.1 binary"),
                          (["--msh", "41", "--binary", "--big-endian"], "4.1 big-endian")):
        mine = ours(reference_msh, os.path.join(tmp, "ours.msh"), *options)
        back = os.path.join(tmp, "gmsh_back.msh")
        run(gmsh_cmd, mine, "-0", "-format", "msh22", "-o", back)
        # Gmsh numbers the nodes of a 2.2 file by entity when it saves it again.
        same("io/ writes .msh %s, gmsh reads it" % name, canonical(ref), canonical(dump(back)))

# --- VTK ------------------------------------------------------------------------------
if available("vtk"):
    import vtk

    clients.append("VTK " + vtk.vtkVersion.GetVTKVersion())

    def vtk_grid(mesh):
        g = vtk.vtkUnstructuredGrid()
        pts = vtk.vtkPoints()
        pts.SetDataTypeToDouble()
        for p in mesh["points"]:
            pts.InsertNextPoint(*p)
        g.SetPoints(pts)
        for t in mesh["tets"]:
            ids = vtk.vtkIdList()
            for v in t:
                ids.InsertNextId(v)
            g.InsertNextCell(vtk.VTK_TETRA, ids)
        labels = vtk.vtkIntArray()
        labels.SetName("gmsh:physical")
        for x in mesh["labels"]:
            labels.InsertNextValue(x)
        g.GetCellData().AddArray(labels)
        return g

    def from_vtk(g):
        tets = []
        for i in range(g.GetNumberOfCells()):
            c = g.GetCell(i)  # VTK hands out one cell object again and again: copy its ids now
            if c.GetCellType() == vtk.VTK_TETRA:
                tets.append([c.GetPointId(k) for k in range(4)])
        arr = g.GetCellData().GetArray("gmsh:physical")
        labels = [int(arr.GetValue(i)) for i in range(arr.GetNumberOfTuples())] if arr else []
        return {"points": [list(g.GetPoint(i)) for i in range(g.GetNumberOfPoints())],
                "tets": tets, "labels": labels}

    grid = vtk_grid(ref)
    modes = [("ascii", "Ascii", None, 64, "Little"), ("binary", "Binary", None, 64, "Little"),
             ("appended", "Appended", None, 64, "Little"),
             ("appended-base64", "Appended", None, 32, "Little"),
             ("zlib", "Binary", "ZLib", 64, "Little"),
             ("appended-zlib-be32", "Appended", "ZLib", 32, "Big")]
    for name, mode, compressor, header, order in modes:
        out = os.path.join(tmp, "vtk9_%s.vtu" % name)
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetFileName(out)
        w.SetInputData(grid)
        getattr(w, "SetDataModeTo" + mode)()
        w.SetEncodeAppendedData(1 if name == "appended-base64" else 0)
        getattr(w, "SetCompressorTypeTo" + (compressor or "None"))()
        getattr(w, "SetHeaderTypeToUInt%d" % header)()
        getattr(w, "SetByteOrderTo%sEndian" % order)()
        assert w.Write() == 1, out
        keep(out, "vtk9_two_%s.vtu" % name)
        # VTK's ascii writer keeps 17 digits for doubles.
        same("VTK writes .vtu %s, io/ reads it" % name, ref, dump(out))
    for name in ("ascii", "binary"):
        out = os.path.join(tmp, "vtk9_%s.vtk" % name)
        w = vtk.vtkUnstructuredGridWriter()
        w.SetFileName(out)
        w.SetInputData(grid)
        w.SetFileTypeToASCII() if name == "ascii" else w.SetFileTypeToBinary()
        assert w.Write() == 1, out
        keep(out, "vtk9_two_%s.vtk" % name)
        # VTK's legacy ascii writer keeps 11 significant digits.
        same("VTK writes legacy .vtk %s, io/ reads it" % name, ref, dump(out),
             1e-9 if name == "ascii" else 0.0)
    for options in (["--vtu", "ascii"], ["--vtu", "binary"], ["--vtu", "appended"],
                    ["--vtu", "appended-base64"], ["--vtu", "binary", "--zlib"],
                    ["--vtu", "appended", "--zlib", "--header32", "--big-endian",
                     "--block-size", "1000"]):
        mine = ours(reference_msh, os.path.join(tmp, "ours.vtu"), *options)
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(mine)
        r.Update()
        same("io/ writes .vtu %s, VTK reads it" % " ".join(options[1:]), ref,
             from_vtk(r.GetOutput()))
    for options in ([], ["--vtk-binary"]):
        mine = ours(reference_msh, os.path.join(tmp, "ours.vtk"), *options)
        r = vtk.vtkUnstructuredGridReader()
        r.SetFileName(mine)
        r.ReadAllScalarsOn()
        r.Update()
        same("io/ writes legacy .vtk%s, VTK reads it" % (" binary" if options else ""), ref,
             from_vtk(r.GetOutput()))

# --- meshio ---------------------------------------------------------------------------
if available("meshio"):
    import meshio
    import numpy as np

    clients.append("meshio " + getattr(meshio, "__version__", "?"))
    tets = np.array(ref["tets"], dtype=np.int64)
    labels = np.array(ref["labels"], dtype=np.int32)
    entities = np.array(ref["entities"], dtype=np.int32)
    points = np.array(ref["points"], dtype=np.float64)
    # (format, options, where the labels go, file name); meshio's 4.1 writer writes no
    # $Entities, so its files carry no physical groups (and one entity for all tets).
    cases = [("vtu", {"binary": False}, "gmsh:physical", "meshio_two_ascii.vtu"),
             ("vtu", {}, "gmsh:physical", "meshio_two_zlib.vtu"),  # meshio's default: zlib
             ("vtk", {"binary": True}, "gmsh:physical", "meshio_two_binary.vtk"),
             ("gmsh22", {}, "gmsh", "meshio_two_22_binary.msh"),  # binary by default
             ("gmsh", {"binary": True}, "gmsh", "meshio_two_41_binary.msh"),
             ("gmsh", {"binary": False}, "gmsh", "meshio_two_41.msh"),
             ("medit", {}, "medit:ref", "meshio_two.mesh")]
    for fmt, kw, key, name in cases:
        data = {"gmsh:physical": [labels], "gmsh:geometrical": [entities]} if key == "gmsh" \
            else {key: [labels]}
        out = os.path.join(tmp, name)
        meshio.write(out, meshio.Mesh(points, [("tetra", tets)], cell_data=data),
                     file_format=fmt, **kw)
        keep(out, name)
        tol = 1e-11 if fmt in ("medit", "vtu") or kw.get("binary") is False else 0.0
        want = dict(ref, labels=[]) if fmt == "gmsh" else ref
        same("meshio writes %s %s, io/ reads it" % (fmt, kw or "default"), want, dump(out), tol)

    def from_meshio(path, key):
        m = meshio.read(path)
        tets, labels = [], []
        for block, cells in enumerate(m.cells):
            if cells.type != "tetra":
                continue
            tets += cells.data.tolist()
            if key in m.cell_data:
                labels += [int(x) for x in m.cell_data[key][block]]
        return {"points": m.points.tolist(), "tets": tets, "labels": labels}

    for ext, key, options in (("vtu", "gmsh:physical", ["--vtu", "binary", "--zlib"]),
                              ("vtu", "gmsh:physical", ["--vtu", "appended"]),
                              ("vtk", "gmsh:physical", ["--vtk-binary"]),
                              ("msh", "gmsh:physical", ["--msh", "22", "--binary"]),
                              ("msh", "gmsh:physical", ["--msh", "41"]),
                              ("mesh", "medit:ref", []), ("node", "tetgen:ref", [])):
        mine = ours(reference_msh, os.path.join(tmp, "ours." + ext), *options)
        same("io/ writes .%s %s, meshio reads it" % (ext, " ".join(options)), ref,
             from_meshio(mine, key))

shutil.rmtree(tmp)
if not clients:
    print("no client installed (meshio, gmsh, VTK's python module): skipped")
    sys.exit(77)
print("%d checks with %s: %d failed" % (checks, ", ".join(clients), len(failures)))
sys.exit(1 if failures else 0)
