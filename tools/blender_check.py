# Opens a strider .glb in Blender, headless, and checks what a user sees:
# one mesh skinned to a 24-bone armature, an action, and a body that stands
# on the ground (Blender is Z up) and moves over the timeline.
#   blender -b --factory-startup --python tools/blender_check.py -- FILE.glb
import sys

import numpy as np

if not hasattr(np, "bool"):
    np.bool = bool  # Debian 12's Blender 3.4 glTF importer uses the alias numpy 1.24 removed

import bpy

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
arms = [o for o in bpy.data.objects if o.type == "ARMATURE"]
ok = len(meshes) == 1 and len(arms) == 1 and len(arms[0].data.bones) == 24 and len(bpy.data.actions) == 1
mesh = meshes[0] if meshes else None
centres = []
if ok:
    start, end = bpy.data.actions[0].frame_range
    for f in (int(start), int(end)):
        bpy.context.scene.frame_set(f)
        ev = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
        pts = [mesh.matrix_world @ v.co for v in ev.data.vertices]
        lo, hi = min(p.z for p in pts), max(p.z for p in pts)
        centres.append((sum(p.x for p in pts) / len(pts), sum(p.y for p in pts) / len(pts)))
        print(f"frame {f}: height {hi - lo:.3f} m, lowest point {lo:.3f} m")
        ok = ok and 1.2 < hi - lo < 2.2 and abs(lo) < 0.1
    moved = ((centres[0][0] - centres[1][0]) ** 2 + (centres[0][1] - centres[1][1]) ** 2) ** 0.5
    print(f"moved {moved:.2f} m over the action")
    ok = ok and moved > 0.3
print("blender_check:", "ok" if ok else "FAILED", path)
sys.exit(0 if ok else 1)
