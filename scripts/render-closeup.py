# Blender script for scripts/render-closeup: imports a .glb, shades it flat in one
# grey, frames it from above and renders it with Cycles on the CPU.
#   blender -b --python scripts/render-closeup.py -- IN.glb OUT.png
import bpy, sys, math, mathutils
import numpy
# Debian's Blender 3.4 glTF importer still uses numpy.bool, which its numpy dropped.
numpy.bool = bool
argv = sys.argv[sys.argv.index("--") + 1:]
glb, out = argv[0], argv[1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
objs = [o for o in bpy.context.scene.objects if o.type == 'MESH']
for o in objs:
    for p in o.data.polygons: p.use_smooth = False
    if hasattr(o.data, "use_auto_smooth"): o.data.use_auto_smooth = False
    try: o.data.free_normals_split()
    except Exception: pass
lo = mathutils.Vector((1e9,)*3); hi = mathutils.Vector((-1e9,)*3)
for o in objs:
    for c in o.bound_box:
        w = o.matrix_world @ mathutils.Vector(c)
        lo = mathutils.Vector(map(min, lo, w)); hi = mathutils.Vector(map(max, hi, w))
center = (lo + hi) / 2; size = (hi - lo).length
cam = bpy.data.objects.new("cam", bpy.data.cameras.new("cam"))
bpy.context.scene.collection.objects.link(cam)
direction = mathutils.Vector((0.9, -1.3, 1.0)).normalized()
cam.location = center + direction * size * 1.3
cam.rotation_euler = (center - cam.location).to_track_quat('-Z', 'Y').to_euler()
cam.data.lens = 50
bpy.context.scene.camera = cam
scene = bpy.context.scene
scene.render.engine = 'CYCLES'
scene.cycles.samples = 32
scene.cycles.use_denoising = False
scene.cycles.device = 'CPU'
mat = bpy.data.materials.new("grey"); mat.use_nodes = True
mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.6, 0.6, 0.6, 1)
for o in objs:
    o.data.materials.clear(); o.data.materials.append(mat)
world = bpy.data.worlds.new("w"); scene.world = world; world.use_nodes = True
world.node_tree.nodes["Background"].inputs[1].default_value = 0.4
sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", 'SUN')); scene.collection.objects.link(sun)
sun.data.energy = 4.0; sun.rotation_euler = (math.radians(40), math.radians(20), math.radians(30))
scene.render.resolution_x = 640; scene.render.resolution_y = 480
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
