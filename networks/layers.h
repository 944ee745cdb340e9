#pragma once
// Running a torch::nn::Sequential of layers, with the single-row case of its Linear layers made cheap.

#include <torch/torch.h>

namespace ivrl::networks {

/// Runs `layers` on `input` as Sequential::forward does, except that a Linear layer applied without
/// gradients to one row ([1, in], the acting forward pass of one env) is computed as a matrix-vector
/// product: OpenBLAS computes a one-row GEMM by first packing the whole weight matrix, which costs five times
/// the product itself (3136x512 on one thread: 580 us vs 110 us).
torch::Tensor run_layers(torch::nn::Sequential& layers, torch::Tensor input);

/// One Linear layer as run_layers applies it.
torch::Tensor run_linear(const torch::nn::LinearImpl& linear, const torch::Tensor& input);

}  // namespace ivrl::networks
