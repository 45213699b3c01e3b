#!/usr/bin/env python3
"""Writes the binary test files of this folder with an encoder independent of io/.

Run from this folder: python3 make_binary_files.py. The files are committed; rerun only to
change them. Every file holds the same little mesh: 5 points, a triangle and two tets
({0,1,2,3} and {1,2,3,4}), removed_at -1 and 7 on the tets.
"""
import base64
import struct

POINTS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]
CELLS = [[0, 1, 2], [0, 1, 2, 3], [1, 2, 3, 4]]
TYPES = [5, 10, 10]
REMOVED = [99, -1, 7]


def legacy_binary_vtk():
    out = b"# vtk DataFile Version 3.0\nbinary, float points\nBINARY\n"
    out += b"DATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n"
    out += b"".join(struct.pack(">3f", *p) for p in POINTS) + b"\n"
    size = sum(len(c) + 1 for c in CELLS)
    out += b"CELLS %d %d\n" % (len(CELLS), size)
    out += b"".join(struct.pack(">%di" % (len(c) + 1), len(c), *c) for c in CELLS) + b"\n"
    out += b"CELL_TYPES %d\n" % len(TYPES)
    out += struct.pack(">%di" % len(TYPES), *TYPES) + b"\n"
    out += b"POINT_DATA 5\nSCALARS t double 1\nLOOKUP_TABLE default\n"
    out += struct.pack(">5d", 1, 2, 3, 4, 5) + b"\n"
    out += b"CELL_DATA 3\nSCALARS removed_at int 1\nLOOKUP_TABLE default\n"
    out += struct.pack(">3i", *REMOVED) + b"\n"
    return out


def vtu(endian, header, mode):
    """mode: 'inline' (one base64 stream per array, but the header of the points coded
    separately, as VTK's compressed writer does), 'raw' or 'base64' appended."""
    e = "<" if endian == "LittleEndian" else ">"
    h = "I" if header == "UInt32" else "Q"
    arrays = [
        ("Points", "Float32", 3, struct.pack(e + "15f", *[c for p in POINTS for c in p])),
        ("connectivity", "Int32", 1, struct.pack(e + "11i", *[v for c in CELLS for v in c])),
        ("offsets", "Int64", 1, struct.pack(e + "3q", 3, 7, 11)),
        ("types", "UInt8", 1, bytes(TYPES)),
        ("removed_at", "Int32", 1, struct.pack(e + "3i", *REMOVED)),
    ]
    appended = b""
    tags = {}
    for name, typ, comps, data in arrays:
        head = struct.pack(e + h, len(data))
        comp = ' NumberOfComponents="3"' if comps == 3 else ""
        if mode == "inline":
            if name == "Points":
                text = base64.b64encode(head) + base64.b64encode(data)
            else:
                text = base64.b64encode(head + data)
            tags[name] = ('<DataArray type="%s" Name="%s"%s format="binary">\n          %s\n'
                          '        </DataArray>' % (typ, name, comp, text.decode()))
        else:
            chunk = head + data if mode == "raw" else base64.b64encode(head + data)
            tags[name] = ('<DataArray type="%s" Name="%s"%s format="appended" offset="%d"/>'
                          % (typ, name, comp, len(appended)))
            appended += chunk
    doc = ('<?xml version="1.0"?>\n'
           '<!-- written by make_binary_files.py -->\n'
           '<VTKFile type="UnstructuredGrid" version="1.0" byte_order="%s" header_type="%s">\n'
           '  <UnstructuredGrid>\n'
           '    <Piece NumberOfPoints="5" NumberOfCells="3">\n'
           '      <PointData Scalars="t">\n'
           '        <DataArray type="Float64" Name="t" format="ascii">1 2 3 4 5</DataArray>\n'
           '      </PointData>\n'
           '      <CellData Scalars="removed_at">\n        %s\n      </CellData>\n'
           '      <Points>\n        %s\n      </Points>\n'
           '      <Cells>\n        %s\n        %s\n        %s\n      </Cells>\n'
           '    </Piece>\n'
           '  </UnstructuredGrid>\n'
           % (endian, header, tags["removed_at"], tags["Points"], tags["connectivity"],
              tags["offsets"], tags["types"])).encode()
    if mode != "inline":
        doc += ('  <AppendedData encoding="%s">\n   _' % ("raw" if mode == "raw" else "base64")
                ).encode() + appended + b"\n  </AppendedData>\n"
    return doc + b"</VTKFile>\n"


def main():
    with open("mixed_cells_binary.vtk", "wb") as f:
        f.write(legacy_binary_vtk())
    with open("inline_be_uint32.vtu", "wb") as f:
        f.write(vtu("BigEndian", "UInt32", "inline"))
    with open("inline_le_uint64.vtu", "wb") as f:
        f.write(vtu("LittleEndian", "UInt64", "inline"))
    with open("appended_raw.vtu", "wb") as f:
        f.write(vtu("LittleEndian", "UInt64", "raw"))
    with open("appended_base64.vtu", "wb") as f:
        f.write(vtu("BigEndian", "UInt32", "base64"))


if __name__ == "__main__":
    main()
