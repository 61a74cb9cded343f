"""Renders a parity scene with Blender's own Cycles (the `bpy` module, CPU), as an artist would
set it up: the GLB through Blender's bundled glTF importer, a Diffuse BSDF of the file's base
colour fed by its Normal Map node, a sun, a camera, linear EXR out, no denoising.

A scene with a stage uses the camera and the sun the importer made from the file; otherwise
the camera and the sun are placed as the tool places them (`placement.py`). The importer
turns glTF's y up into Blender's z up, (x, y, z) → (x, −z, y); the camera and the sun are
turned the same way.
"""

import math
import os
import sys
import time

import bpy
import numpy as np

from placement import FOV_Y_DEG, bounding_sphere, light_direction, orbit_camera


def to_blender(v):
    """A glTF (y up) vector in Blender's z-up world."""
    return np.array([v[0], -v[2], v[1]], dtype=np.float64)


def _matrix(x, y, z, origin):
    from mathutils import Matrix

    m = Matrix.Identity(4)
    for row in range(3):
        m[row][0], m[row][1], m[row][2], m[row][3] = x[row], y[row], z[row], origin[row]
    return m


def _diffuse_material(material, albedo, bump_map_correction):
    """Replaces the importer's Principled BSDF with a Diffuse BSDF (roughness 0: Lambert) of
    base colour `albedo` (grey), or the file's own where `albedo` is None (its factor, or the
    Image Texture and Mix nodes the importer wired to it), and the same Normal Map node."""
    tree = material.node_tree
    principled = next(n for n in tree.nodes if n.type == "BSDF_PRINCIPLED")
    output = next(n for n in tree.nodes if n.type == "OUTPUT_MATERIAL")
    diffuse = tree.nodes.new("ShaderNodeBsdfDiffuse")
    if albedo is None:
        # The file's base colour: the factor, or what the importer wired to it (its texture,
        # multiplied by the factor).
        diffuse.inputs["Color"].default_value = tuple(principled.inputs["Base Color"].default_value)
        for link in [l for l in tree.links if l.to_socket == principled.inputs["Base Color"]]:
            tree.links.new(link.from_socket, diffuse.inputs["Color"])
    else:
        diffuse.inputs["Color"].default_value = (albedo, albedo, albedo, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    normal_links = [l for l in tree.links if l.to_socket == principled.inputs["Normal"]]
    for link in normal_links:
        tree.links.new(link.from_socket, diffuse.inputs["Normal"])
    tree.links.new(diffuse.outputs["BSDF"], output.inputs["Surface"])
    tree.nodes.remove(principled)
    material.cycles.use_bump_map_correction = bump_map_correction
    return bool(normal_links)


class _Quiet:
    """Blender's own logging (the importer's, the render's) sent to a file while it lasts,
    at the level of the process's file descriptors, where Blender's C code writes."""

    def __init__(self, log):
        self.log = log

    def __enter__(self):
        sys.stdout.flush()
        sys.stderr.flush()
        self.saved = (os.dup(1), os.dup(2))
        self.file = open(self.log, "ab")
        os.dup2(self.file.fileno(), 1)
        os.dup2(self.file.fileno(), 2)

    def __exit__(self, *_):
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(self.saved[0], 1)
        os.dup2(self.saved[1], 2)
        for fd in self.saved:
            os.close(fd)
        self.file.close()


def render(glb, scene, out_exr, size, spp, seed=0, albedo=0.8, exposure=0.0):
    """Renders `scene` (a `scenes.Scene`) from `glb` into `out_exr`, Blender's log beside it;
    returns the seconds the render took (the import and set-up excluded) and whether a Normal
    Map node was wired."""
    with _Quiet(out_exr + ".log"):
        return _render(glb, scene, out_exr, size, spp, seed, albedo, exposure)


def _render(glb, scene, out_exr, size, spp, seed, albedo, exposure):

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=glb, merge_vertices=False)
    objects = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    positions = []
    mapped = False
    staged = scene.stage is not None
    for o in objects:
        o.shadow_terminator_geometry_offset = scene.geometry_offset
        o.shadow_terminator_shading_offset = scene.shading_offset
        for slot in o.material_slots:
            mapped |= _diffuse_material(slot.material, None if staged else albedo,
                                        scene.bump_map_correction)
        world = o.matrix_world
        for v in o.data.vertices:
            p = world @ v.co
            positions.append((p.x, p.z, -p.y))  # back to glTF's y up
    s = bpy.context.scene
    if staged:
        _file_stage(s)
    else:
        _orbit_stage(s, scene, positions, exposure)
    _settings(s, size, spp, seed, out_exr)
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    return time.perf_counter() - start, mapped


def _file_stage(s):
    """The camera and the light the importer made from the file: the camera made the scene's
    (the importer leaves none active), a sun's angular diameter set to 0 (glTF's directional
    light is a direction; the importer leaves Blender's default 0.526°), a point or spot
    light's radius to 0."""
    cameras = [o for o in s.objects if o.type == "CAMERA"]
    lights = [o for o in s.objects if o.type == "LIGHT"]
    if len(cameras) != 1 or len(lights) != 1:
        raise SystemExit("the importer made %d cameras and %d lights from the file, not one each"
                         % (len(cameras), len(lights)))
    s.camera = cameras[0]
    light = lights[0].data
    if light.type == "SUN":
        light.angle = 0.0
    else:
        # glTF's point and spot lights are points.
        light.shadow_soft_size = 0.0


def _orbit_stage(s, scene, positions, exposure):
    """The tool's orbit camera and camera-space light, placed as the tool places them."""
    centre, radius = bounding_sphere(positions)
    eye, right, up, back = orbit_camera(scene.camera, centre, radius)
    cam = bpy.data.cameras.new("camera")
    cam.sensor_fit = "VERTICAL"
    cam.angle_y = math.radians(FOV_Y_DEG)
    cam.clip_start = 1e-3
    cam.clip_end = 1e4
    cam_obj = bpy.data.objects.new("camera", cam)
    s.collection.objects.link(cam_obj)
    cam_obj.matrix_world = _matrix(to_blender(right), to_blender(up), to_blender(back),
                                   to_blender(eye))
    s.camera = cam_obj

    d = light_direction(scene.light)
    wi = right * d[0] + up * d[1] + back * d[2]
    z = to_blender(wi)
    helper = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    sun = bpy.data.lights.new("sun", type="SUN")
    # The tool's irradiance E = π · 2^exposure, so radiance = albedo · 2^exposure · cos.
    sun.energy = math.pi * 2.0**exposure
    sun.angle = 0.0
    sun_obj = bpy.data.objects.new("sun", sun)
    s.collection.objects.link(sun_obj)
    sun_obj.matrix_world = _matrix(x, y, z, (0.0, 0.0, 0.0))


def _settings(s, size, spp, seed, out_exr):
    """A black world, direct light only, no denoising, a box filter, linear float EXR."""
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    s.world = world

    s.render.engine = "CYCLES"
    s.cycles.device = "CPU"
    s.cycles.samples = spp
    s.cycles.use_adaptive_sampling = False
    s.cycles.use_denoising = False
    s.cycles.seed = seed
    s.cycles.max_bounces = 0
    s.cycles.pixel_filter_type = "BOX"
    s.cycles.filter_width = 1.0
    s.cycles.sample_clamp_direct = 0.0
    s.cycles.sample_clamp_indirect = 0.0
    s.render.film_transparent = True
    s.render.resolution_x = size
    s.render.resolution_y = size
    s.render.resolution_percentage = 100
    s.render.image_settings.file_format = "OPEN_EXR"
    s.render.image_settings.color_depth = "32"
    s.render.image_settings.exr_codec = "ZIP"
    s.render.filepath = out_exr
