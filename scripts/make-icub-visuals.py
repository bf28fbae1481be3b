#!/usr/bin/python3
"""Makes the iCub models' visual meshes from the iCubGazeboV2_5 URDF of robotology/icub-models.

Usage: scripts/make-icub-visuals.py URDF [--keep FRACTION]

URDF is iCub/robots/iCubGazeboV2_5/model.urdf of an icub-models checkout (its meshes are looked
up in ../../meshes/simmechanics/ beside it, or in meshes/ beside the URDF). For every link with a
<visual> mesh the script
  * decimates the mesh with VTK's quadric decimation (vtkQuadricDecimation, Garland-Heckbert),
    keeping FRACTION of its triangles (default 0.25), and writes it as binary STL to
    models/meshes/icub/ (same file name, same millimetre units);
  * composes the URDF's fixed joints down to the link, so the mesh is placed in the frame of the
    moving body that carries it in models/icub_body.xml (whose bodies are the URDF's moving
    links, with the fixed links fused in);
  * writes one <geom class="visual" .../> line into that body of models/icub_body.xml, between
    the markers "visual meshes: begin/end", replacing what an earlier run wrote there, and the
    mesh assets into models/icub_meshes.xml.
Needs Debian's python3-vtk9 (only to regenerate the meshes; the build does not run this).
The meshes are CC BY-SA 4.0, like the URDF they come from (models/LICENSE).
"""
import argparse
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MESH_DIR = os.path.join(ROOT, "models", "meshes", "icub")
BODY_FILE = os.path.join(ROOT, "models", "icub_body.xml")
ASSET_FILE = os.path.join(ROOT, "models", "icub_meshes.xml")
BEGIN = "<!-- visual meshes: begin (scripts/make-icub-visuals.py) -->"
END = "<!-- visual meshes: end -->"


def rotation_rpy(r, p, y):
    """URDF rpy: R = Rz(y) Ry(p) Rx(r), as a 3x3 row-major list."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def origin_of(element):
    """(R, t) of an element's <origin>, identity when absent."""
    o = element.find("origin") if element is not None else None
    xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
    rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
    return rotation_rpy(*rpy), xyz


def compose(a, b):
    """(Ra, ta) * (Rb, tb)."""
    (ra, ta), (rb, tb) = a, b
    r = [[sum(ra[i][k] * rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    t = [sum(ra[i][k] * tb[k] for k in range(3)) + ta[i] for i in range(3)]
    return r, t


def quaternion(r):
    """Unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method)."""
    trace = r[0][0] + r[1][1] + r[2][2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = [0.25 * s, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s]
    else:
        i = max(range(3), key=lambda k: r[k][k])
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + r[i][i] - r[j][j] - r[k][k])
        q = [0.0] * 4
        q[0] = (r[k][j] - r[j][k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j][i] + r[i][j]) / s
        q[1 + k] = (r[k][i] + r[i][k]) / s
    if q[0] < 0:
        q = [-v for v in q]
    return q


def visuals(urdf_file):
    """[(body, mesh file name, scale, rgba, (R, t) in the body frame)] for every visual mesh."""
    robot = ET.parse(urdf_file).getroot()
    parent_joint = {j.find("child").get("link"): j for j in robot.findall("joint")}
    found = []
    for link in robot.findall("link"):
        for visual in link.findall("visual"):
            mesh = visual.find("geometry/mesh")
            if mesh is None:
                continue
            pose, name = origin_of(visual), link.get("name")
            while name in parent_joint and parent_joint[name].get("type") == "fixed":
                pose = compose(origin_of(parent_joint[name]), pose)
                name = parent_joint[name].find("parent").get("link")
            color = visual.find("material/color")
            rgba = color.get("rgba") if color is not None else "0.9 0.9 0.9 1"
            scale = mesh.get("scale", "1 1 1")
            found.append((name, os.path.basename(mesh.get("filename")), scale, rgba, pose))
    return found


def find_mesh(urdf_file, mesh_name):
    here = os.path.dirname(os.path.abspath(urdf_file))
    for candidate in (os.path.join(here, "..", "..", "meshes", "simmechanics", mesh_name),
                      os.path.join(here, "meshes", mesh_name)):
        if os.path.isfile(candidate):
            return candidate
    sys.exit(f"make-icub-visuals: mesh {mesh_name} not found beside {urdf_file}")


def decimate(source, target, keep):
    import vtk  # python3-vtk9
    reader = vtk.vtkSTLReader()
    reader.SetFileName(source)
    clean = vtk.vtkCleanPolyData()  # STL repeats each vertex per triangle: weld them first
    clean.SetInputConnection(reader.GetOutputPort())
    reduce = vtk.vtkQuadricDecimation()
    reduce.SetInputConnection(clean.GetOutputPort())
    reduce.SetTargetReduction(1.0 - keep)
    reduce.VolumePreservationOn()
    writer = vtk.vtkSTLWriter()
    writer.SetInputConnection(reduce.GetOutputPort())
    writer.SetFileTypeToBinary()
    writer.SetFileName(target)
    writer.Write()
    reader.Update()
    reduce.Update()
    return reader.GetOutput().GetNumberOfCells(), reduce.GetOutput().GetNumberOfCells()


def number(v):
    return f"{v:.6g}" if abs(v) > 1e-12 else "0"


def splice_geoms(lines_by_body):
    text = open(BODY_FILE).read()
    text = re.sub(r"\n[ \t]*" + re.escape(BEGIN) + r".*?" + re.escape(END), "", text, flags=re.S)
    for body, lines in lines_by_body.items():
        opening = re.search(r'([ \t]*)<body name="' + re.escape(body) + r'"[^>]*>\n', text)
        if body == "root_link":  # the including file opens root_link: its geoms come first
            indent, at = "  ", text.index("\n", text.index("<mujoco>")) + 1
        elif opening:
            indent, at = opening.group(1) + "  ", opening.end()
        else:
            sys.exit(f"make-icub-visuals: body '{body}' is not in {BODY_FILE}")
        block = indent + BEGIN + "\n" + "".join(indent + line + "\n" for line in lines) + indent + END + "\n"
        text = text[:at] + block + text[at:]
    open(BODY_FILE, "w").write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("urdf")
    parser.add_argument("--keep", type=float, default=0.25, help="fraction of triangles kept (0, 1]")
    args = parser.parse_args()
    if not 0.0 < args.keep <= 1.0:
        sys.exit(f"make-icub-visuals: --keep must be in (0, 1], got {args.keep}")
    os.makedirs(MESH_DIR, exist_ok=True)
    lines_by_body, assets, before, after = {}, [], 0, 0
    for body, mesh_name, scale, rgba, (r, t) in visuals(args.urdf):
        asset = os.path.splitext(mesh_name)[0].replace("sim_sea_2-5_", "").replace("_prt-binary", "")
        n_before, n_after = decimate(find_mesh(args.urdf, mesh_name), os.path.join(MESH_DIR, mesh_name), args.keep)
        before, after = before + n_before, after + n_after
        assets.append(f'    <mesh name="{asset}" file="meshes/icub/{mesh_name}" scale="{scale}"/>')
        pos = " ".join(number(v) for v in t)
        quat = " ".join(number(v) for v in quaternion(r))
        lines_by_body.setdefault(body, []).append(
            f'<geom class="visual" mesh="{asset}" pos="{pos}" quat="{quat}" rgba="{rgba}"/>')
    with open(ASSET_FILE, "w") as out:
        out.write("<!-- Visual meshes of the iCub V2.5 (robotology/icub-models, CC BY-SA 4.0), decimated to\n"
                  f"     {args.keep:g} of their triangles ({before} -> {after}) by scripts/make-icub-visuals.py. -->\n"
                  "<mujoco>\n  <asset>\n" + "\n".join(assets) + "\n  </asset>\n</mujoco>\n")
    splice_geoms(lines_by_body)
    print(f"make-icub-visuals: {len(assets)} meshes, {before} -> {after} triangles, geoms in {BODY_FILE}")


if __name__ == "__main__":
    main()
