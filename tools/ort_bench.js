#!/usr/bin/env node
// Times ONNX Runtime's CPU forward of .onnx models from tools/torch_check.py
// onnx, as an outside anchor for strider's own kernels (issue 12).
//   node tools/ort_bench.js [--threads N] [--repeat N] MODEL.onnx ...
// Prints, per model, NAME_ms=MEDIAN (ms per call, one 240-frame window) and
// the ORT version. Exits 77 (CTest's skip code) when onnxruntime-node is not
// installed: npm install --prefix build/ort --ignore-scripts onnxruntime-node
// (NODE_PATH=build/ort/node_modules). Not a dependency of strider.
"use strict";
let ort;
try {
  ort = require("onnxruntime-node");
} catch (e) {
  console.log("onnxruntime-node not installed: skipping");
  process.exit(77);
}
const path = require("path");

async function main() {
  const args = process.argv.slice(2);
  let threads = 0, repeat = 30;
  const models = [];
  for (let i = 0; i < args.length; ++i) {
    if (args[i] === "--threads") threads = parseInt(args[++i], 10);
    else if (args[i] === "--repeat") repeat = parseInt(args[++i], 10);
    else models.push(args[i]);
  }
  if (!models.length || !(repeat > 0) || !(threads >= 0)) {
    console.error("usage: ort_bench.js [--threads N] [--repeat N] MODEL.onnx ...");
    process.exit(2);
  }
  const out = [];
  for (const file of models) {
    const options = { graphOptimizationLevel: "all", executionMode: "sequential" };
    if (threads > 0) { options.intraOpNumThreads = threads; options.interOpNumThreads = 1; }
    const session = await ort.InferenceSession.create(file, options);
    const input = session.inputNames[0];
    // The exporter writes fixed shapes; the first input's dims say them.
    const meta = session.inputMetadata ? session.inputMetadata[0] : null;
    const dims = meta && meta.shape ? meta.shape.map(Number) : null;
    if (!dims || dims.some((d) => !(d > 0))) throw new Error(file + ": input shape is not fixed");
    const size = dims.reduce((a, b) => a * b, 1);
    const data = new Float32Array(size);
    for (let i = 0; i < size; ++i) data[i] = Math.sin(i * 0.37);
    const feeds = { [input]: new ort.Tensor("float32", data, dims) };
    for (let i = 0; i < 5; ++i) await session.run(feeds);  // warm up
    const ms = [];
    for (let i = 0; i < repeat; ++i) {
      const t0 = process.hrtime.bigint();
      await session.run(feeds);
      ms.push(Number(process.hrtime.bigint() - t0) / 1e6);
    }
    ms.sort((a, b) => a - b);
    out.push(`${path.basename(file, ".onnx")}_ms=${ms[Math.floor(ms.length / 2)].toFixed(3)}`);
  }
  const version = require("onnxruntime-node/package.json").version;
  console.log(`ONNX Runtime ${version}, ${threads || "default"} threads: ${out.join(" ")}`);
}
main().catch((e) => {
  console.error("ort_bench: " + e.message);
  process.exit(1);
});
