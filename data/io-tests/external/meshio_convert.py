"""Rewrites gmsh_box_22.msh with meshio (Debian python3-meshio 5.0) in the formats io/ reads.

removed_at: step t on every fifth tet (t = its index), -1 elsewhere; 99 on the triangles.
"""
import meshio, numpy as np
m = meshio.read("gmsh_box_22.msh")
for c in m.cells: print(c.type, len(c.data))
print("points", len(m.points))
tets = [c for c in m.cells if c.type == "tetra"][0]
tri = [c for c in m.cells if c.type == "triangle"][0]
mm = meshio.Mesh(m.points, [("triangle", tri.data), ("tetra", tets.data)],
                 cell_data={"removed_at": [np.full(len(tri.data), 99, dtype=np.int32),
                                           np.where(np.arange(len(tets.data)) % 5 == 0, np.arange(len(tets.data)), -1).astype(np.int32)]})
meshio.write("meshio_box_binary.vtk", mm, binary=True)
meshio.write("meshio_box_ascii.vtk", mm, binary=False)
meshio.write("meshio_box_binary.vtu", mm, binary=True, compression=None)
meshio.write("meshio_box_zlib.vtu", mm, binary=True)
meshio.write("meshio_box_ascii.vtu", mm, binary=False)
meshio.write("meshio_box.mesh", mm)
only = meshio.Mesh(m.points, [("tetra", tets.data)])
meshio.write("meshio_box.node", only)
ra = np.where(np.arange(len(tets.data)) % 5 == 0, np.arange(len(tets.data)), -1)
print("removed_at first tets", list(ra[:12]))
print("first tet", tets.data[0], "last tet", tets.data[-1])
print("point 44", m.points[44].tolist())
