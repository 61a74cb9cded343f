"""G at every vertex of a mesh, for a sun: read an OBJ's vertices and normals, lean each
vertex's shading normal by a procedural bump, and write the mesh as PLY with G as each
vertex's grey, to open in any viewer (Blender, MeshLab).

    python3 mesh_vertex_g.py ../../assets/icosphere-2.obj --out icosphere-g.ply
"""

import argparse

import numpy as np

import shadow_terminator as st


def read_obj(path: str):
    """Vertex positions and the smooth normal at each vertex (faces' normals summed, area
    weighted), and the triangles, from a Wavefront OBJ."""
    positions: list[list[float]] = []
    faces: list[list[int]] = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                positions.append([float(v) for v in parts[1:4]])
            elif parts[0] == "f":
                corners = [int(p.split("/")[0]) - 1 for p in parts[1:]]
                faces.extend([corners[0], corners[k], corners[k + 1]] for k in range(1, len(corners) - 1))
    p = np.array(positions)
    tri = np.array(faces)
    face_n = np.cross(p[tri[:, 1]] - p[tri[:, 0]], p[tri[:, 2]] - p[tri[:, 0]])
    normals = np.zeros_like(p)
    for k in range(3):
        np.add.at(normals, tri[:, k], face_n)
    return p, normals, tri


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh")
    parser.add_argument("--technique", default="dreamworks")
    parser.add_argument("--sun", type=float, nargs=3, default=[1.0, 0.3, 0.2], help="toward the sun")
    parser.add_argument("--bump", type=float, default=0.35, help="how far the bump leans Ns")
    parser.add_argument("--out", default="mesh-g.ply")
    args = parser.parse_args()
    p, ng, tri = read_obj(args.mesh)
    # A bump: the shading normal leans along a wave over the surface.
    wave = np.stack([np.sin(9 * p[:, 1]), np.cos(7 * p[:, 2]), np.sin(8 * p[:, 0])], axis=1)
    ns = ng / np.linalg.norm(ng, axis=1, keepdims=True) + args.bump * wave
    g = st.g(args.technique, ng, ns, np.array(args.sun))
    lit = np.einsum("ij,j->i", ns / np.linalg.norm(ns, axis=1, keepdims=True),
                    np.array(args.sun) / np.linalg.norm(args.sun))
    shade = np.clip(lit, 0, 1) * g
    grey = np.round(shade * 255).astype(np.uint8)
    with open(args.out, "w") as f:
        f.write("ply\nformat ascii 1.0\n")
        f.write(f"element vertex {len(p)}\nproperty float x\nproperty float y\nproperty float z\n")
        f.write("property uchar red\nproperty uchar green\nproperty uchar blue\n")
        f.write(f"element face {len(tri)}\nproperty list uchar int vertex_indices\nend_header\n")
        for (x, y, z), c in zip(p, grey):
            f.write(f"{x} {y} {z} {c} {c} {c}\n")
        for a, b, c in tri:
            f.write(f"3 {a} {b} {c}\n")
    dimmed = int(np.sum(g < 0.999))
    print(f"wrote {args.out}: {len(p)} vertices, G of {args.technique} below 1 at {dimmed}, "
          f"mean {float(g.mean()):.3f}")


if __name__ == "__main__":
    main()
