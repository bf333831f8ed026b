# Opens a strider export in Blender, headless, through tools/blender_import.py
# (the route the docs give) and checks what a user sees:
#   .glb: one mesh skinned to a 24-bone armature and one action;
#   .bvh: one armature of the 21 joints;
# both: the scene at 60 fps over exactly the clip's frames, a body 1.2-2.2 m
# tall that stands on the ground (Blender is Z up) and moves over the range.
#   blender -b --factory-startup --python tools/blender_check.py -- FILE [--frames N]
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_import  # noqa: E402  (needs bpy, which Blender provides)

import bpy  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
path = args[0]
frames = int(args[args.index("--frames") + 1]) if "--frames" in args else None
bpy.ops.wm.read_factory_settings(use_empty=True)
blender_import.import_file(path, 60)
scene = bpy.context.scene
is_bvh = path.lower().endswith(".bvh")
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
arms = [o for o in bpy.data.objects if o.type == "ARMATURE"]
problems = []
if len(arms) != 1:
    problems.append(f"{len(arms)} armatures, expected 1")
if is_bvh:
    if arms and len(arms[0].data.bones) < 21:
        problems.append(f"{len(arms[0].data.bones)} bones, expected the 21 joints")
else:
    if len(meshes) != 1 or (arms and len(arms[0].data.bones) != 24) or len(bpy.data.actions) != 1:
        problems.append(f"{len(meshes)} meshes, {len(bpy.data.actions)} actions, expected one skinned mesh and one action")
fps = scene.render.fps / scene.render.fps_base
if abs(fps - 60) > 1e-6:
    problems.append(f"scene at {fps:g} fps, expected 60")
span = scene.frame_end - scene.frame_start + 1
if frames is not None and abs(span - frames) > 1:
    problems.append(f"scene frames {scene.frame_start}-{scene.frame_end} ({span}), expected {frames}")


def points():
    """World positions of what the user sees: mesh vertices, or the BVH's joints."""
    if is_bvh:
        arm = arms[0]
        return [arm.matrix_world @ b.head for b in arm.pose.bones]
    mesh = meshes[0]
    ev = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
    return [mesh.matrix_world @ v.co for v in ev.data.vertices]


centres = []
if not problems:
    for f in (scene.frame_start, scene.frame_end):
        scene.frame_set(f)
        pts = points()
        lo, hi = min(p.z for p in pts), max(p.z for p in pts)
        centres.append((sum(p.x for p in pts) / len(pts), sum(p.y for p in pts) / len(pts)))
        print(f"frame {f}: height {hi - lo:.3f} m, lowest point {lo:.3f} m")
        if not 1.2 < hi - lo < 2.2:
            problems.append(f"frame {f}: {hi - lo:.2f} m tall")
        if abs(lo) > (0.15 if is_bvh else 0.1):  # joints (ankles, toes) sit a little above the floor
            problems.append(f"frame {f}: lowest point at {lo:.2f} m, expected the floor")
    moved = ((centres[0][0] - centres[1][0]) ** 2 + (centres[0][1] - centres[1][1]) ** 2) ** 0.5
    print(f"moved {moved:.2f} m over the range")
    if moved <= 0.3:
        problems.append(f"moved {moved:.2f} m, expected a walk")
for p in problems:
    print("blender_check:", p)
print("blender_check:", "FAILED" if problems else "ok", path)
sys.exit(1 if problems else 0)
