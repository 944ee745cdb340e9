#pragma once
// The gradient of a loss that is a sum over chunks of a batch, computed on torch's threads without changing
// a bit: each chunk's gradient comes from one thread running torch on one intra-op thread, and the chunks'
// gradients are summed in chunk order, so the result is the same for any torch thread count. On few cores
// this also scales better than torch's own intra-op split of one pass (README, "Throughput").

#include <torch/types.h>

#include <functional>
#include <vector>

namespace ivrl::networks {

/// Sets each parameter's grad to the sum over c = 0 .. chunks − 1, in that order, of ∂loss_of(c)/∂param (a
/// parameter no chunk uses gets zeros). With chunks = 1 the one loss runs on the caller with torch's own
/// intra-op threads; otherwise loss_of runs once per chunk, concurrently on up to torch::get_num_threads()
/// threads of torch's pool, each with one torch thread and the caller's floating-point control, so it must
/// write only to its chunk's own slots. A chunk's exception is rethrown here, after every chunk has ended.
/// Throws std::invalid_argument for chunks < 1.
void compute_chunked_gradients(const std::vector<torch::Tensor>& params, int chunks,
                               const std::function<torch::Tensor(int chunk)>& loss_of);

}  // namespace ivrl::networks
