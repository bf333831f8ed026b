#!/usr/bin/python3
"""Cross-check strider's network stack against PyTorch (Debian's python3-torch).

  tools/torch_check.py check DIR   compare with tensors from `strider-bench nn-dump DIR`
  tools/torch_check.py bench       time PyTorch models equivalent to strider's defaults
  tools/torch_check.py onnx WEIGHTS DIR
                                   export a TransformerAE's forward (encode + decode) and
                                   decoder, one 240-frame window, to DIR/tae_forward.onnx and
                                   DIR/tae_decoder.onnx (for tools/ort_bench.js)

Exits 77 (the CTest skip code) when torch is not installed. Not a dependency
of strider: it only reads strider's safetensors files (own reader below, so
the Python `safetensors` package is not needed either).
"""
import json
import struct
import sys
import time

try:
    import numpy as np
    import torch
    import torch.nn.functional as F
except ImportError:
    print("python3-torch / python3-numpy not installed: skipping")
    sys.exit(77)

import os

# Same thread count as strider (all cores unless OMP_NUM_THREADS says otherwise).
torch.set_num_threads(int(os.environ.get("OMP_NUM_THREADS", os.cpu_count())))


def load_safetensors(path):
    with open(path, "rb") as f:
        raw = f.read()
    n = struct.unpack("<Q", raw[:8])[0]
    header = json.loads(raw[8:8 + n])
    meta = header.pop("__metadata__", {})
    data = raw[8 + n:]
    out = {}
    for name, e in header.items():
        assert e["dtype"] == "F32", name
        a, b = e["data_offsets"]
        out[name] = torch.from_numpy(np.frombuffer(data[a:b], dtype="<f4").reshape(e["shape"]).copy())
    return out, meta


# ---- models written from the definitions in src/nn and src/synth ----

def encoder_layer(p, prefix, x, batch, heads, attention=True):
    """Pre-LN: a = x + Attn(LN1(x)); y = a + FC2(GELU(FC1(LN2(a)))). x: (B*T, d)."""
    d = x.shape[1]
    a = x
    if attention:
        n1 = F.layer_norm(x, (d,), p[prefix + ".ln1.weight"], p[prefix + ".ln1.bias"], 1e-5)
        qkv = F.linear(n1, p[prefix + ".attn.qkv.weight"], p[prefix + ".attn.qkv.bias"])
        t = x.shape[0] // batch
        q, k, v = qkv.view(batch, t, 3, heads, d // heads).permute(2, 0, 3, 1, 4)
        s = q @ k.transpose(-1, -2) / (d // heads) ** 0.5
        o = (s.softmax(-1) @ v).permute(0, 2, 1, 3).reshape(batch * t, d)
        a = x + F.linear(o, p[prefix + ".attn.proj.weight"], p[prefix + ".attn.proj.bias"])
    n2 = F.layer_norm(a, (d,), p[prefix + ".ln2.weight"], p[prefix + ".ln2.bias"], 1e-5)
    h = F.gelu(F.linear(n2, p[prefix + ".fc1.weight"], p[prefix + ".fc1.bias"]))
    return a + F.linear(h, p[prefix + ".fc2.weight"], p[prefix + ".fc2.bias"])


def tae_forward(p, cfg, x, batch):
    def stack(name, h, layers, attention):
        h = F.linear(h, p[name + ".in.weight"], p[name + ".in.bias"])
        t = h.shape[0] // batch
        pos = p[name + ".pos"] if name + ".pos" in p else sinusoid(cfg["max_time"], h.shape[1])
        h = h + pos[:t].repeat(batch, 1)
        for i in range(layers):
            h = encoder_layer(p, f"{name}.layers.{i}", h, batch, cfg["heads"], attention)
        h = F.layer_norm(h, (h.shape[1],), p[name + ".norm.weight"], p[name + ".norm.bias"], 1e-5)
        return F.linear(h, p[name + ".out.weight"], p[name + ".out.bias"])
    z = stack("encoder", x, cfg["encoder_layers"], cfg.get("encoder_attention", True))
    return stack("decoder", z, cfg["decoder_layers"], True)


def sinusoid(t, d):
    pos = torch.arange(t, dtype=torch.float64)[:, None]
    i = torch.arange(d)
    freq = torch.pow(10000.0, -(i - i % 2).double() / d)
    ang = pos * freq
    return torch.where(i % 2 == 0, torch.sin(ang), torch.cos(ang)).float()


def convae_forward(p, cfg, x, batch):
    """Inference: ReLU(maxpool(conv(x))); decode = conv_transpose(unpool/2 - b)."""
    w, b = p["conv.weight"], p["conv.bias"]
    pad = (cfg["kernel"] - 1) // 2
    xt = x.view(batch, -1, x.shape[1]).transpose(1, 2)
    h = F.relu(F.max_pool1d(F.conv1d(xt, w, b, padding=pad), 2))
    u = h.repeat_interleave(2, dim=2) * 0.5 - b[None, :, None]
    y = F.conv_transpose1d(u, w, padding=pad)
    return y.transpose(1, 2).reshape(-1, x.shape[1])


def rel(a, b):
    return float((a - b).norm() / max(1e-12, float(a.norm() + b.norm())))


def check(folder):
    worst = 0.0
    rows = []
    p, meta = load_safetensors(f"{folder}/encoder_layer.safetensors")
    params = {k: v.clone().requires_grad_(True) for k, v in p.items() if k.startswith("layer.")}
    x = p["x"].clone().requires_grad_(True)
    y = encoder_layer(params, "layer", x, int(meta["batch"]), int(meta["heads"]))
    (y * p["dy"]).sum().backward()
    rows.append(("encoder layer: output", rel(y.detach(), p["y"])))
    rows.append(("encoder layer: input gradient", rel(x.grad, p["dx"])))
    for k, v in params.items():
        rows.append((f"encoder layer: grad {k}", rel(v.grad, p["grad." + k])))
    for kind in ("tae", "convae"):
        w, meta = load_safetensors(f"{folder}/{kind}.safetensors")
        cfg = json.loads(meta["config"])
        io, iometa = load_safetensors(f"{folder}/{kind}_io.safetensors")
        params = {k: v.clone().requires_grad_(True) for k, v in w.items() if not k.startswith("norm.")}
        fwd = tae_forward if kind == "tae" else convae_forward
        y = fwd(params, cfg, io["x"], 2)
        loss = F.mse_loss(y, io["x"])
        loss.backward()
        rows.append((f"{kind}: output", rel(y.detach(), io["y"])))
        rows.append((f"{kind}: loss", abs(float(loss) - float(iometa["loss"])) / float(loss)))
        g = max(rel(v.grad, io["grad." + k]) for k, v in params.items())
        rows.append((f"{kind}: worst parameter gradient ({len(params)} tensors)", g))
    for name, err in rows:
        worst = max(worst, err)
        print(f"{name:60s} relative error {err:.2e}")
    print(f"worst relative error {worst:.2e} (float32; pass below 1e-4)")
    return 0 if worst < 1e-4 else 1


def bench(batch, repeat):
    torch.manual_seed(0)
    cfg = {"dim": 128, "heads": 4, "ff": 256, "encoder_layers": 2, "decoder_layers": 2, "latent": 64, "max_time": 240}
    d, ff, lat = cfg["dim"], cfg["ff"], cfg["latent"]

    def lin(o, i):
        return [torch.randn(o, i) * 0.05, torch.zeros(o)]
    p = {}
    for name, fin, fout, layers in (("encoder", 73, lat, 2), ("decoder", lat, 73, 2)):
        p[name + ".in.weight"], p[name + ".in.bias"] = lin(d, fin)
        p[name + ".out.weight"], p[name + ".out.bias"] = lin(fout, d)
        p[name + ".pos"] = torch.randn(240, d) * 0.02
        p[name + ".norm.weight"], p[name + ".norm.bias"] = torch.ones(d), torch.zeros(d)
        for i in range(layers):
            q = f"{name}.layers.{i}"
            for ln in ("ln1", "ln2"):
                p[f"{q}.{ln}.weight"], p[f"{q}.{ln}.bias"] = torch.ones(d), torch.zeros(d)
            p[q + ".attn.qkv.weight"], p[q + ".attn.qkv.bias"] = lin(3 * d, d)
            p[q + ".attn.proj.weight"], p[q + ".attn.proj.bias"] = lin(d, d)
            p[q + ".fc1.weight"], p[q + ".fc1.bias"] = lin(ff, d)
            p[q + ".fc2.weight"], p[q + ".fc2.bias"] = lin(d, ff)
    pc = {"conv.weight": torch.randn(256, 73, 25) * 0.02, "conv.bias": torch.zeros(256)}
    out = []
    for kind, params, fwd, c in (("tae", p, tae_forward, cfg), ("convae", pc, convae_forward, {"kernel": 25})):
        x1 = torch.randn(240, 73)
        with torch.no_grad():
            fwd(params, c, x1, 1)
            times = []
            for _ in range(repeat * 3):
                t0 = time.perf_counter()
                fwd(params, c, x1, 1)
                times.append(time.perf_counter() - t0)
        fwd_ms = sorted(times)[len(times) // 2] * 1e3
        leaves = [v.requires_grad_(True) for v in params.values()]
        opt = torch.optim.Adam(leaves, lr=1e-4)
        xb = torch.randn(batch * 240, 73)
        times = []
        for r in range(max(2, repeat // 3) + 1):
            t0 = time.perf_counter()
            opt.zero_grad()
            F.mse_loss(fwd(params, c, xb, batch), xb).backward()
            opt.step()
            if r > 0:
                times.append(time.perf_counter() - t0)
        wps = batch / sorted(times)[len(times) // 2]
        out.append(f"{kind}_forward_ms={fwd_ms:.2f} {kind}_train_wps={wps:.2f}")
    print(f"PyTorch {torch.__version__}, {torch.get_num_threads()} threads: " + " ".join(out))
    return 0


def export_onnx(weights, folder):
    """The same functions as the cross-check, traced with the file's weights as constants."""
    p, meta = load_safetensors(weights)
    cfg = json.loads(meta["config"])
    if cfg.get("kind") != "tae":
        print(f"{weights}: not a TransformerAE (kind {cfg.get('kind')})")
        return 2
    p = {k: v for k, v in p.items() if not k.startswith("norm.")}
    t = 240

    class Forward(torch.nn.Module):
        def forward(self, x):
            return tae_forward(p, cfg, x, 1)

    class Decoder(torch.nn.Module):
        def forward(self, z):
            h = F.linear(z, p["decoder.in.weight"], p["decoder.in.bias"])
            pos = p["decoder.pos"] if "decoder.pos" in p else sinusoid(cfg["max_time"], h.shape[1])
            h = h + pos[:t]
            for i in range(cfg["decoder_layers"]):
                h = encoder_layer(p, f"decoder.layers.{i}", h, 1, cfg["heads"], True)
            h = F.layer_norm(h, (h.shape[1],), p["decoder.norm.weight"], p["decoder.norm.bias"], 1e-5)
            return F.linear(h, p["decoder.out.weight"], p["decoder.out.bias"])

    os.makedirs(folder, exist_ok=True)
    x = torch.randn(t, 73)
    z = torch.randn(t, cfg["latent"])
    with torch.no_grad():
        for name, module, arg in (("tae_forward", Forward(), x), ("tae_decoder", Decoder(), z)):
            path = f"{folder}/{name}.onnx"
            torch.onnx.export(module, (arg,), path + ".tmp", input_names=["x"], output_names=["y"], opset_version=17)
            os.replace(path + ".tmp", path)
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "onnx":
        sys.exit(export_onnx(sys.argv[2], sys.argv[3]))
    if len(sys.argv) >= 3 and sys.argv[1] == "check":
        sys.exit(check(sys.argv[2]))
    if len(sys.argv) >= 2 and sys.argv[1] == "bench":
        args = sys.argv[2:]
        b = int(args[args.index("--batch") + 1]) if "--batch" in args else 32
        rep = int(args[args.index("--repeat") + 1]) if "--repeat" in args else 9
        sys.exit(bench(b, rep))
    print(__doc__)
    sys.exit(2)
