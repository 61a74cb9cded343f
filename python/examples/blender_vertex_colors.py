"""Inside Blender: colour the active object's face corners by G for the scene's sun, into a
colour attribute named "shadow_terminator_g", to see where a fix would act before rendering.

Ng is each face's normal and Ns its corner's normal (smooth or split, as the object shades), so
G shows where the smooth shading meets the facets' horizon: the shadow terminator. Runs in
Blender's own Python (Scripting workspace, or `blender --background file.blend --python
blender_vertex_colors.py`) with shadow_terminator installed into it, or with the `bpy` module
from PyPI, which loads Blender's default scene:

    python3 blender_vertex_colors.py --add-sphere --out coloured.blend
"""

import argparse
import json
import sys

import bpy
import numpy as np
from mathutils import Vector

import shadow_terminator as st


def scene_sun(scene):
    """The direction toward the scene's first sun, in world space; a sun is added at a
    grazing angle where the scene has none."""
    for obj in scene.objects:
        if obj.type == "LIGHT" and obj.data.type == "SUN":
            break
    else:
        data = bpy.data.lights.new("Sun", "SUN")
        obj = bpy.data.objects.new("Sun", data)
        scene.collection.objects.link(obj)
        obj.rotation_euler = (1.2, 0.0, 0.9)
        bpy.context.view_layer.update()
    # A sun shines along its local -Z; the light comes from +Z.
    return np.array(obj.matrix_world.to_quaternion() @ Vector((0.0, 0.0, 1.0)))


def active_mesh(add_sphere: bool):
    """The active object, or (asked for, or with no mesh active) a new smooth-shaded
    low-poly sphere, whose terminator shows the facets."""
    obj = bpy.context.view_layer.objects.active
    if add_sphere or obj is None or obj.type != "MESH":
        bpy.ops.mesh.primitive_uv_sphere_add(segments=16, ring_count=8)
        obj = bpy.context.view_layer.objects.active
        bpy.ops.object.shade_smooth()
    return obj


def main(argv) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--technique", default="dreamworks")
    parser.add_argument("--add-sphere", action="store_true",
                        help="colour a new smooth low-poly sphere instead of the active object")
    parser.add_argument("--out", help="save the .blend here (and a .json of what was done)")
    args = parser.parse_args(argv)
    scene = bpy.context.scene
    obj = active_mesh(args.add_sphere)
    mesh = obj.data
    corners, faces = len(mesh.loops), len(mesh.polygons)
    ns = np.empty(corners * 3)
    mesh.corner_normals.foreach_get("vector", ns)
    face_n = np.empty(faces * 3)
    mesh.polygons.foreach_get("normal", face_n)
    loop_total = np.empty(faces, np.int64)
    mesh.polygons.foreach_get("loop_total", loop_total)
    ng = np.repeat(face_n.reshape(-1, 3), loop_total, axis=0)
    # Normals to world space (the inverse transpose of the object's matrix), the sun is there.
    to_world = np.array(obj.matrix_world.to_3x3().inverted().transposed())
    ng, ns = ng @ to_world.T, ns.reshape(-1, 3) @ to_world.T
    g = st.g(args.technique, ng, ns, scene_sun(scene))
    attribute = mesh.color_attributes.get("shadow_terminator_g") or mesh.color_attributes.new(
        "shadow_terminator_g", "FLOAT_COLOR", "CORNER")
    rgba = np.repeat(g[:, None], 4, axis=1)
    rgba[:, 3] = 1.0
    attribute.data.foreach_set("color", rgba.ravel())
    mesh.color_attributes.active_color = attribute
    summary = {"object": obj.name, "corners": corners, "technique": args.technique,
               "dimmed": int(np.sum(g < 0.999)), "min": float(g.min()), "mean": float(g.mean())}
    print(f"{obj.name}: G of {args.technique} at {corners} corners, below 1 at "
          f"{summary['dimmed']}, mean {summary['mean']:.3f}")
    if args.out:
        bpy.ops.wm.save_as_mainfile(filepath=args.out)
        with open(args.out + ".json", "w") as f:
            json.dump(summary, f)


if __name__ == "__main__":
    # Blender passes its own arguments; a script's follow "--".
    main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:])
