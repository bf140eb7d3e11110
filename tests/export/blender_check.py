# tests/export/blender_check.py - import an iface-export .glb into Blender
# (headless, with Blender's own glTF importer) and check what an animator
# gets: one mesh whose shape keys are the key stream's shapes, an action
# that drives them, and at every frame (the scene's 24 fps) shape-key values
# equal to the key stream's linearly interpolated weights.
#   blender -b --factory-startup --python blender_check.py -- FILE.glb KEYS
# Prints a summary line; exits 1 on a difference of 1e-3 or more.
import sys

import bpy
import numpy

if not hasattr(numpy, "bool"):      # Debian's Blender 3.4 importer uses np.bool
    numpy.bool = bool

glb, keys_path = sys.argv[sys.argv.index("--") + 1:][:2]
shapes, keys = [], []
for line in open(keys_path, encoding="utf-8"):
    f = line.split()
    if f[:2] == ["#", "shapes"]:
        shapes = f[2:]
    elif f and f[0] != "#":
        keys.append((float(f[0]), [float(x) for x in f[1:1 + len(shapes)]]))


def keys_at(t):
    if t <= keys[0][0]:
        return keys[0][1]
    if t >= keys[-1][0]:
        return keys[-1][1]
    i = max(j for j in range(len(keys)) if keys[j][0] <= t)
    (ta, wa), (tb, wb) = keys[i], keys[i + 1]
    u = (t - ta) / (tb - ta)
    return [a + u * (b - a) for a, b in zip(wa, wb)]


bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
scene = bpy.context.scene
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
ob = meshes[0]
blocks = ob.data.shape_keys.key_blocks
names = [b.name for b in blocks[1:]]
action = ob.data.shape_keys.animation_data.action
end = keys[-1][0]
worst = 0.0
frames = int(end * scene.render.fps) + 1
for frame in range(frames):
    scene.frame_set(frame)
    want = keys_at(frame / scene.render.fps)
    for b in blocks[1:]:
        worst = max(worst, abs(b.value - want[shapes.index(b.name)]))
ok = worst < 1e-3 and names == shapes and len(meshes) == 1
print("blender %s: mesh %s (%d vertices), shape keys %s, action %s (%d fcurves), %d frames at %d fps, "
      "largest difference from the keys %s%s" % (
          bpy.app.version_string, ob.name, len(ob.data.vertices), ",".join(names), action.name,
          len(action.fcurves), frames, scene.render.fps, "< 1e-6" if worst < 1e-6 else "%.2e" % worst,
          "" if ok else " FAIL"))
sys.exit(0 if ok else 1)
