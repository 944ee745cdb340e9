#include "networks/chunked_gradients.h"

#include <ATen/Parallel.h>
#include <torch/csrc/autograd/autograd.h>

#if defined(_OPENMP)
#include <omp.h>
#endif

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <atomic>
#include <exception>
#include <stdexcept>

namespace ivrl::networks {
namespace {

#if defined(_OPENMP)
/// While it lives, the calling thread (one of torch's OpenMP threads) runs torch on one intra-op thread, with
/// the floating-point control (denormal flushing included) of the thread that asked for the chunks.
class ChunkThread {
 public:
  explicit ChunkThread(unsigned csr) {
    at::get_num_threads();  // torch's lazy per-thread initialisation first, so that it does not undo this
    threads_before_ = omp_get_max_threads();
    omp_set_num_threads(1);
#if defined(__SSE__)
    csr_before_ = _mm_getcsr();
    _mm_setcsr(csr);
#else
    static_cast<void>(csr);
#endif
  }
  ~ChunkThread() {
#if defined(__SSE__)
    _mm_setcsr(csr_before_);
#endif
    omp_set_num_threads(threads_before_);
  }
  ChunkThread(const ChunkThread&) = delete;
  ChunkThread& operator=(const ChunkThread&) = delete;

 private:
  int threads_before_ = 1;
  unsigned csr_before_ = 0;
};

unsigned float_control() {
#if defined(__SSE__)
  return _mm_getcsr();
#else
  return 0;
#endif
}
#endif

}  // namespace

void compute_chunked_gradients(const std::vector<torch::Tensor>& params, int chunks,
                               const std::function<torch::Tensor(int chunk)>& loss_of) {
  if (chunks < 1) throw std::invalid_argument("compute_chunked_gradients: chunks must be at least 1");
  const auto size = static_cast<std::size_t>(chunks);
  std::vector<std::vector<torch::Tensor>> grads(size);
  std::vector<std::exception_ptr> errors(size);
  const auto one_chunk = [&](int c) {
    try {
      grads[static_cast<std::size_t>(c)] =
          torch::autograd::grad({loss_of(c)}, params, {}, c10::nullopt, false, /*allow_unused=*/true);
    } catch (...) {
      errors[static_cast<std::size_t>(c)] = std::current_exception();
    }
  };
  if (chunks == 1) {
    one_chunk(0);
  } else {
#if defined(_OPENMP)
    // Torch's own threads take the chunks in turn (the one that is free takes the next): no thread of its
    // pool spins idle beside the work, and each chunk runs alike on whichever thread takes it.
    const unsigned csr = float_control();
    std::atomic<int> next{0};
    at::parallel_for(0, chunks, 1, [&](std::int64_t, std::int64_t) {
      const ChunkThread one_thread(csr);
      for (int c; (c = next.fetch_add(1)) < chunks;) one_chunk(c);
    });
#else
    // Built without OpenMP (at::parallel_for would run inline): the caller takes the chunks one by one.
    for (int c = 0; c < chunks; ++c) one_chunk(c);
#endif
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  for (std::size_t p = 0; p < params.size(); ++p) {
    torch::Tensor total;
    for (std::vector<torch::Tensor>& chunk : grads) {
      torch::Tensor& g = chunk[p];
      if (!g.defined()) continue;
      if (total.defined()) {
        total.add_(g);
      } else {
        total = std::move(g);
      }
    }
    torch::Tensor param = params[p];
    param.mutable_grad() = total.defined() ? total : torch::zeros_like(param);
  }
}

}  // namespace ivrl::networks
