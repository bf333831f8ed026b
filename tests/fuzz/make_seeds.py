#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora into tests/fuzz/seeds/TARGET/.

Every seed is synthetic or strider's own output: a CMU-named skeleton with
made-up bone lengths, motion synthesized by the shipped models, tiny networks
trained for one epoch, the shipped scenes. No capture data is copied into the
project. Run from the repository root after a release build:
    python3 tests/fuzz/make_seeds.py build/strider
"""
import json, os, shutil, struct, subprocess, sys, tempfile, zipfile

strider = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/strider")
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
seeds = os.path.join(root, "tests", "fuzz", "seeds")
tmp = tempfile.mkdtemp(prefix="strider-seeds-")


def put(target, name, data):
    os.makedirs(os.path.join(seeds, target), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(seeds, target, name), mode) as f:
        f.write(data)


def run(*args):
    subprocess.run([strider, "-q", *args], check=True, cwd=root)


# --- ASF / AMC: the CMU bone names and hierarchy, lengths made up ---
bones = [  # name, parent, direction, length, dof
    ("lhipjoint", "root", "0.6 -0.6 0.3", 2.4, ""), ("lfemur", "lhipjoint", "0.3 -0.9 0", 7.1, "rx ry rz"),
    ("ltibia", "lfemur", "0.3 -0.9 0", 7.3, "rx"), ("lfoot", "ltibia", "0 -0.3 0.9", 2.2, "rx rz"),
    ("ltoes", "lfoot", "0 0 1", 1.1, "rx"),
    ("rhipjoint", "root", "-0.6 -0.6 0.3", 2.4, ""), ("rfemur", "rhipjoint", "-0.3 -0.9 0", 7.1, "rx ry rz"),
    ("rtibia", "rfemur", "-0.3 -0.9 0", 7.3, "rx"), ("rfoot", "rtibia", "0 -0.3 0.9", 2.2, "rx rz"),
    ("rtoes", "rfoot", "0 0 1", 1.1, "rx"),
    ("lowerback", "root", "0 1 0", 2.0, "rx ry rz"), ("upperback", "lowerback", "0 1 0", 2.0, "rx ry rz"),
    ("thorax", "upperback", "0 1 0", 2.0, "rx ry rz"), ("lowerneck", "thorax", "0 1 0", 1.5, "rx ry rz"),
    ("upperneck", "lowerneck", "0 1 0", 1.5, "rx ry rz"), ("head", "upperneck", "0 1 0", 1.5, "rx ry rz"),
    ("lclavicle", "thorax", "1 0.2 0", 3.5, "ry rz"), ("lhumerus", "lclavicle", "1 0 0", 5.0, "rx ry rz"),
    ("lradius", "lhumerus", "1 0 0", 3.5, "rx"), ("lwrist", "lradius", "1 0 0", 1.7, "ry"),
    ("lhand", "lwrist", "1 0 0", 0.7, "rx rz"), ("lfingers", "lhand", "1 0 0", 0.6, "rx"),
    ("lthumb", "lwrist", "1 0 0.5", 0.8, "rx rz"),
    ("rclavicle", "thorax", "-1 0.2 0", 3.5, "ry rz"), ("rhumerus", "rclavicle", "-1 0 0", 5.0, "rx ry rz"),
    ("rradius", "rhumerus", "-1 0 0", 3.5, "rx"), ("rwrist", "rradius", "-1 0 0", 1.7, "ry"),
    ("rhand", "rwrist", "-1 0 0", 0.7, "rx rz"), ("rfingers", "rhand", "-1 0 0", 0.6, "rx"),
    ("rthumb", "rwrist", "-1 0 0.5", 0.8, "rx rz"),
]
asf = [":version 1.10", ":name synthetic", ":units", "  mass 1.0", "  length 0.45", "  angle deg",
       ":documentation", "   a made-up skeleton with CMU's bone names", ":root", "   order TX TY TZ RX RY RZ",
       "   axis XYZ", "   position 0 0 0", "   orientation 0 0 0", ":bonedata"]
for i, (name, _, direction, length, dof) in enumerate(bones):
    asf += ["  begin", f"     id {i + 1}", f"     name {name}", f"     direction {direction}", f"     length {length}",
            "     axis 0 0 0 XYZ"]
    if dof:
        asf += [f"    dof {dof}", "    limits " + "\n           ".join("(-180.0 180.0)" for _ in dof.split())]
    asf += ["  end"]
asf += [":hierarchy", "  begin"]
children = {}
for name, parent, *_ in bones:
    children.setdefault(parent, []).append(name)
asf += [f"    {p} {' '.join(c)}" for p, c in children.items()] + ["  end", ""]
asf_text = "\n".join(asf)
put("asf", "synthetic.asf", asf_text)
shutil.copy(os.path.join(seeds, "asf", "synthetic.asf"), os.path.join(root, "tests", "fuzz", "skeleton.asf"))
amc = [":FULLY-SPECIFIED", ":DEGREES"]
for frame in range(1, 5):
    amc.append(str(frame))
    amc.append(f"root 0 17 {frame * 0.5} 0 0 0")
    for name, _, _, _, dof in bones:
        if dof:
            amc.append(name + " " + " ".join(str(5 * frame) if k == 0 else "0" for k in range(len(dof.split()))))
put("amc", "synthetic.amc", "\n".join(amc) + "\n")

# --- control scripts, gamepad traces, shots, manifests, joint maps: the shipped scenes ---
for name in ["control_keyframes.toml", "control_path.toml", "control_trace.toml", "control_replay.toml"]:
    put("control", name, open(os.path.join(root, "scenes", name)).read())
put("gamepad", "control_trace.csv", open(os.path.join(root, "scenes", "control_trace.csv")).read())
for name in ["demo.toml", "replay_16_15.toml", "ablation_ffae.toml"]:
    put("shot", name, open(os.path.join(root, "scenes", name)).read())
put("manifest", "shipped.toml", open(os.path.join(root, "scenes", "batches", "shipped.toml")).read())
doc = open(os.path.join(root, "docs", "joint-maps.md")).read()
put("joint_map", "my_rig.toml", doc.split("```toml\n")[1].split("```")[0])

# --- motion files: strider's own synthesis, a fraction of a second ---
short = os.path.join(tmp, "short.toml")
open(short, "w").write("[[segment]]\nduration = 0.1\nforward = 1.2\n")
run("synth", short, "--no-constrain", "-o", os.path.join(tmp, "short.bvh"))
run("synth", short, "--no-constrain", "-o", os.path.join(tmp, "short.npz"))
run("convert", os.path.join(tmp, "short.bvh"), "-o", os.path.join(tmp, "short.npy"))
put("bvh", "synthesized.bvh", open(os.path.join(tmp, "short.bvh")).read())
put("motion_npz", "synthesized.npz", open(os.path.join(tmp, "short.npz"), "rb").read())
put("npz", "synthesized.npz", open(os.path.join(tmp, "short.npz"), "rb").read())
put("joint_array", "synthesized.npy", open(os.path.join(tmp, "short.npy"), "rb").read())
with zipfile.ZipFile(os.path.join(tmp, "short.npz")) as z:
    put("npy", "joints.npy", z.read("joints.npy"))

# --- AMASS .npz: three frames of an SMPL-H-layout motion, made up ---
def npy(dtype, shape, values):
    header = "{'descr': '%s', 'fortran_order': False, 'shape': (%s), }" % (
        dtype, ", ".join(map(str, shape)) + ("," if len(shape) == 1 else ""))
    header += " " * (63 - (10 + len(header)) % 64) + "\n"
    fmt = {"<f8": "d", "<f4": "f"}[dtype]
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + struct.pack("<%d%s" % (len(values), fmt), *values)
os.makedirs(os.path.join(seeds, "amass"), exist_ok=True)
with zipfile.ZipFile(os.path.join(seeds, "amass", "walk.npz"), "w") as z:
    z.writestr("trans.npy", npy("<f8", [3, 3], [0, 0.9, 0, 0, 0.9, 0.02, 0, 0.9, 0.04]))
    z.writestr("poses.npy", npy("<f8", [3, 156], [0.1 * ((i * 7) % 5 - 2) for i in range(3 * 156)]))
    z.writestr("betas.npy", npy("<f8", [16], [0] * 16))
    z.writestr("mocap_framerate.npy", npy("<f8", [], [120]))

# --- weights: one-epoch networks of a few units, trained on two CMU clips ---
data = os.path.join(tmp, "data")
os.makedirs(data)
cmu = os.path.join(root, "..", "shared", "mocap", "cmu", "asfamc")
for name in ["16.asf", "16_15.amc", "08.asf", "08_01.amc"]:
    os.symlink(os.path.join(cmu, name), os.path.join(data, name))
common = ["--data", data, "--epochs", "1", "--validation-subjects", "08", "--test-subjects", "99"]
run("train", "tae", *common, "--out", os.path.join(tmp, "tae"), "--dim", "8", "--heads", "2", "--ff", "8",
    "--encoder-layers", "1", "--decoder-layers", "1", "--latent", "4")
run("train", "convae", *common, "--out", os.path.join(tmp, "convae"), "--channels", "4", "--kernel", "3")
run("train", "footsteps", *common, "--out", os.path.join(tmp, "footsteps"), "--hidden", "4", "--width1", "3", "--width2", "3")
for name in ["tae", "convae", "footsteps"]:
    put("weights", name + ".safetensors", open(os.path.join(tmp, name + ".safetensors"), "rb").read())
# A mapper's header with its tensors declared and no data: the mapper's own
# file is 1 MB, too big a seed; the fuzzer grows the rest.
b = open(os.path.join(root, "models", "tae_mapper.safetensors"), "rb").read()
n = struct.unpack("<Q", b[:8])[0]
head = json.loads(b[8:8 + n])
head["__metadata__"]["info"] = "{}"
text = json.dumps(head, separators=(",", ":")).encode()
put("weights", "mapper_header.safetensors", struct.pack("<Q", len(text)) + text)
put("safetensors", "convae.safetensors", open(os.path.join(tmp, "convae.safetensors"), "rb").read())
# --- pickles (core/pickle.h): MDM's results as numpy.save writes them, and plain data ---
import pickle
mdm = open(os.path.join(root, "scenes", "examples", "mdm_results.npy"), "rb").read()
put("joint_array", "mdm_results.npy", mdm)
data = {"text": ["a person walks", "a person runs"], "lengths": [79, 39], "fps": 20.0, "ok": True, "none": None,
        "pair": (1, b"\x00\x01"), "big": 2 ** 40}
for protocol in (2, 3, 4, 5):
    put("pickle", "data_protocol%d.pkl" % protocol, pickle.dumps(data, protocol=protocol))

# --- body .npz: strider's own body on its coarsest grid ---
run("body", "generate", "--cell", "0.05", "-o", os.path.join(tmp, "body.npz"))
put("body_npz", "coarse.npz", open(os.path.join(tmp, "body.npz"), "rb").read())
shutil.rmtree(tmp)
print("seeds written to", seeds)
