// strider-bench nn: the network stack's speed (and the PyTorch comparison),
// and nn-dump: tensors for tools/torch_check.py's layer-by-layer cross-check.
#pragma once
#include <string>

namespace strider::bench {

// Forward ms per 240-frame window and GFLOP/s, training windows/s at `batch`,
// for the default TransformerAE and ConvAE; with python3-torch present, the
// same numbers for equivalent PyTorch models in the same run, and ratios.
int bench_nn(int batch, int repeat, bool torch);

// Writes layer and model inputs, outputs and gradients to DIR as safetensors.
int dump_nn(const std::string& dir);

}  // namespace strider::bench
