# Imports a strider export into Blender at its own frame rate and over its
# own frame range, so a 60 fps clip plays at 60 fps from its first frame to
# its last:
#   blender --python tools/blender_import.py -- FILE.glb [--fps 60]
#   blender --python tools/blender_import.py -- FILE.bvh
# (add -b before --python to import without a window, e.g. to save a .blend).
# - glTF stores seconds; Blender's importer turns them into frames at the
#   scene's rate, 24 fps unless set first, and leaves the scene at frames
#   1-250. The rate is set first (strider writes 60 fps; --fps otherwise)
#   and the scene's range is then the action's.
# - BVH: Debian 12's Blender 3.4 importer opens files with mode 'rU', which
#   its Python 3.11 rejects (ValueError: invalid mode). The importer module
#   gets an `open` that drops the 'U'; the rate and range come from the file
#   (update_scene_fps; the range from the action, as update_scene_duration
#   only lengthens the scene). strider's BVH is metres, Y up.
# - Debian 12's Blender 3.4 glTF importer uses numpy.bool, which numpy 1.24
#   removed; the alias is restored first.
import builtins
import os
import sys

import warnings

import numpy as np

with warnings.catch_warnings():
    warnings.simplefilter("ignore", FutureWarning)  # numpy warns on the very lookup
    if not hasattr(np, "bool"):
        np.bool = bool

import bpy


def fit_scene_to(actions):
    """The scene's frame range becomes the new actions' range."""
    scene = bpy.context.scene
    if actions:
        start = min(a.frame_range[0] for a in actions)
        end = max(a.frame_range[1] for a in actions)
        scene.frame_start, scene.frame_end = int(round(start)), int(round(end))
    scene.frame_set(scene.frame_start)


def import_gltf(path, fps=60):
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = int(fps), 1.0
    before = set(bpy.data.actions)
    bpy.ops.import_scene.gltf(filepath=path)
    fit_scene_to([a for a in bpy.data.actions if a not in before])


def import_bvh(path):
    from io_anim_bvh import import_bvh as bvh_module

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

    bvh_module.open = open_without_u  # shadows the builtin in that module only
    before = set(bpy.data.actions)
    # update_scene_duration only ever lengthens the scene: the range is set after.
    bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                            update_scene_fps=True, update_scene_duration=True, rotate_mode="NATIVE",
                            axis_forward="-Z", axis_up="Y")
    fit_scene_to([a for a in bpy.data.actions if a not in before])


def import_file(path, fps=60):
    ext = os.path.splitext(path)[1].lower()
    if ext in (".glb", ".gltf"):
        import_gltf(path, fps)
    elif ext == ".bvh":
        import_bvh(path)
    else:
        raise SystemExit(f"blender_import: {path}: expected a .glb, .gltf or .bvh file")
    scene = bpy.context.scene
    print(f"blender_import: {path}: {scene.render.fps / scene.render.fps_base:g} fps, "
          f"frames {scene.frame_start}-{scene.frame_end}")


def arguments(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if not args:
        raise SystemExit("usage: blender --python tools/blender_import.py -- FILE.glb|FILE.bvh [--fps N]")
    fps = 60
    if "--fps" in args:
        fps = float(args[args.index("--fps") + 1])
    return args[0], fps


if __name__ == "__main__":
    path, fps = arguments(sys.argv)
    import_file(path, fps)
