// Data-parallel ranks on c10d (TCPStore + ProcessGroupGloo) on 127.0.0.1: the world read from torchrun's
// variables, broadcast parameters, averaged gradients equal to one process's on the whole batch, parameters
// bit-identical on every rank after several updates, and failures (a rendezvous that never completes, a rank
// that dies) that end the others within the timeout with exit code 1. Each rank is a forked process.

#include "agents/distributed.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <functional>
#include <map>
#include <string>

#include "agents/actor_critic.h"
#include "agents/dqn.h"
#include "core/error.h"
#include "core/rank_launcher.h"
#include "envs/cartpole.h"
#include "tests/agents/ranks.h"

namespace ivrl::agents {
namespace {

using ivrl::testing::place_of;
using ivrl::testing::run_ranks;

TEST(WorldPlace, ReadsTorchrunsVariablesAndRejectsMalformedOnes) {
  auto with = [](std::map<std::string, std::string> vars) {
    return world_place_from([vars](const char* name) {
      const auto it = vars.find(name);
      return it == vars.end() ? nullptr : it->second.c_str();
    });
  };
  const WorldPlace alone = with({});
  EXPECT_EQ(alone.rank, 0);
  EXPECT_EQ(alone.world_size, 1);
  const WorldPlace second = with(
      {{"RANK", "3"}, {"WORLD_SIZE", "4"}, {"LOCAL_RANK", "1"}, {"MASTER_ADDR", "node-7"}, {"MASTER_PORT", "29511"}});
  EXPECT_EQ(second.rank, 3);
  EXPECT_EQ(second.world_size, 4);
  EXPECT_EQ(second.local_rank, 1);
  EXPECT_EQ(second.master_addr, "node-7");
  EXPECT_EQ(second.master_port, 29511);
  EXPECT_EQ(second.local_world_size, 1);  // unset: one rank on this machine
  EXPECT_EQ(with({{"RANK", "1"}, {"WORLD_SIZE", "4"}, {"LOCAL_WORLD_SIZE", "2"}}).local_world_size, 2);
  auto error_of = [&](std::map<std::string, std::string> vars) {
    try {
      with(std::move(vars));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of({{"RANK", "2"}, {"WORLD_SIZE", "2"}}),
            "environment variable RANK='2' is not an integer in [0, 1]; set it as torchrun does");
  EXPECT_NE(error_of({{"RANK", "0"}}).find("RANK is set but WORLD_SIZE is not"), std::string::npos);
  // A single process does not read the rendezvous variables; --nproc reads MASTER_PORT itself.
  EXPECT_EQ(error_of({{"MASTER_PORT", "abc"}, {"MASTER_ADDR", "[::1]"}}), "");
  EXPECT_EQ(master_port_from("23456"), 23456);
  EXPECT_THROW(master_port_from("abc"), ConfigError);
  EXPECT_NE(error_of({{"WORLD_SIZE", "2"}}).find("RANK is not set"), std::string::npos);
  EXPECT_NE(error_of({{"WORLD_SIZE", "two"}}).find("WORLD_SIZE='two' is not an integer in [1, 4096]"),
            std::string::npos);
  EXPECT_NE(error_of({{"RANK", "0"}, {"WORLD_SIZE", "1"}, {"MASTER_PORT", "70000"}}).find("MASTER_PORT='70000'"),
            std::string::npos);
  EXPECT_NE(error_of({{"RANK", "0"}, {"WORLD_SIZE", "1"}, {"MASTER_ADDR", "a b;rm"}}).find("MASTER_ADDR='a b;rm'"),
            std::string::npos);
  EXPECT_NE(error_of({{"RANK", " 1"}, {"WORLD_SIZE", "2"}}).find("RANK=' 1'"), std::string::npos);
  EXPECT_NE(error_of({{"RANK", "+1"}, {"WORLD_SIZE", "2"}}).find("RANK='+1'"), std::string::npos);
  EXPECT_EQ(error_of({{"RANK", "0"}, {"WORLD_SIZE", "2"}, {"LOCAL_WORLD_SIZE", "3"}}),
            "environment variable LOCAL_WORLD_SIZE='3' is not an integer in [1, 2]; set it as torchrun does");
}

// A small regression model and a fixed batch of 2·B samples; rank r trains on half r.
struct Problem {
  torch::nn::Sequential net{nullptr};
  torch::Tensor x;
  torch::Tensor y;

  explicit Problem(int init_seed, int data_seed) {
    torch::manual_seed(static_cast<std::uint64_t>(init_seed));
    net = torch::nn::Sequential(torch::nn::Linear(6, 8), torch::nn::Tanh(), torch::nn::Linear(8, 3));
    torch::manual_seed(static_cast<std::uint64_t>(data_seed));
    x = torch::randn({32, 6});
    y = torch::randn({32, 3});
  }
  torch::Tensor loss(std::int64_t begin, std::int64_t count) {
    return torch::mse_loss(net->forward(x.narrow(0, begin, count)), y.narrow(0, begin, count));
  }
};

// 0 when every rank holds rank 0's values of `params`, bit for bit.
int same_as_rank_zero(ProcessGroup& group, const std::vector<torch::Tensor>& params) {
  for (const torch::Tensor& p : params) {
    torch::Tensor rank0 = p.detach().clone();
    group.broadcast({rank0}, 0);
    if (!torch::equal(rank0, p.detach())) return 5;
  }
  return 0;
}

TEST(ProcessGroup, TwoRanksAverageGradientsAndStayBitIdentical) {
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    ProcessGroupOptions options;
    options.timeout = std::chrono::seconds(30);
    options.bucket_bytes = 64;  // several buckets, including one tensor larger than a bucket
    ProcessGroup group(place_of(rank, 2, port), options);
    Problem problem(/*init_seed=*/10 + rank, /*data_seed=*/5);
    std::vector<torch::Tensor> params = problem.net->parameters();
    group.broadcast(params, 0);
    Problem reference(/*init_seed=*/10, /*data_seed=*/5);  // rank 0's start, and the whole batch
    const std::vector<torch::Tensor> reference_params = reference.net->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (!torch::equal(params[i], reference_params[i])) return 3;  // the broadcast gave rank 0's values
    }
    // One update of 2 ranks x 16 samples = one process on the 32 (gradients of equal-size half-batch means).
    problem.loss(16 * rank, 16).backward();
    group.average_gradients(params);
    reference.loss(0, 32).backward();
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (!torch::allclose(params[i].grad(), reference_params[i].grad(), 1e-5, 1e-7)) return 4;
    }
    // Several Adam steps on each rank's own half: the parameters stay bit-identical across ranks.
    torch::optim::Adam adam(params, torch::optim::AdamOptions(1e-2));
    for (int step = 0; step < 5; ++step) {
      adam.zero_grad();
      problem.loss(16 * rank, 16).backward();
      group.average_gradients(params);
      adam.step();
    }
    const int code = same_as_rank_zero(group, params);
    group.barrier();
    return code;
  });
  EXPECT_EQ(codes, (std::vector<int>{0, 0}));
}

// The agents call the reducer between backward and step: DQN agents started from other seeds and fed other
// batches hold one set of parameters once rank 0's are broadcast.
TEST(ProcessGroup, DqnAgentsOnTwoRanksKeepOneSetOfParameters) {
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    ProcessGroup group(place_of(rank, 2, port));
    DqnConfig config;
    config.mlp_hidden = {16};
    config.hidden = 0;
    DqnAgent agent(envs::CartPole().spec(), config, torch::kCPU, /*seed=*/1 + static_cast<std::uint64_t>(rank));
    group.broadcast(agent.network().parameters(), 0);
    agent.update_target(1.0);
    agent.set_gradient_reducer(&group);
    torch::manual_seed(100 + static_cast<std::uint64_t>(rank));
    for (int update = 0; update < 5; ++update) {
      ReplayBatch batch;
      batch.obs = torch::randn({8, 4});
      batch.next_obs = torch::randn({8, 4});
      batch.actions = torch::randint(0, 2, {8}, torch::kInt64);
      batch.returns = torch::randn({8});
      batch.discount = torch::full({8}, 0.9F);
      agent.update(batch);
    }
    return same_as_rank_zero(group, agent.network().parameters());
  });
  EXPECT_EQ(codes, (std::vector<int>{0, 0}));
}

// The same for A2C and IV-PPO agents on rollouts of their own (random observations, actions and rewards).
TEST(ProcessGroup, ActorCriticAgentsOnTwoRanksKeepOneSetOfParameters) {
  for (const auto& [method, innate] : {std::pair<std::string, bool>{"a2c", false}, {"ppo", true}}) {
    const int port = free_local_port();
    const std::vector<int> codes = run_ranks(2, [&, m = method, iv = innate](int rank) {
      ProcessGroup group(place_of(rank, 2, port));
      AcConfig config;
      config.method = m;
      config.innate = iv;
      config.hidden = 0;
      config.mlp_hidden = {8};
      const envs::EnvSpec spec = envs::CartPole().spec();
      ActorCriticAgent agent(spec, config, torch::kCPU, /*seed=*/1 + static_cast<std::uint64_t>(rank));
      group.broadcast(agent.network().parameters(), 0);
      agent.set_gradient_reducer(&group);
      torch::manual_seed(200 + static_cast<std::uint64_t>(rank));
      const int v = agent.value_outputs();
      const int k = static_cast<int>(spec.utilities.size());
      RolloutBufferOptions options;
      options.steps = 8;
      options.num_envs = 2;
      options.obs_shape = {4};
      options.num_utilities = v;
      options.num_weights = iv ? k : 0;
      RolloutBuffer buffer(options);
      for (int t = 0; t < options.steps; ++t) {
        const AcAction acted = agent.act(torch::randn({2, 4}));
        const std::vector<std::int64_t> actions(acted.actions.begin(), acted.actions.end());
        buffer.record_action(t, torch::randn({2, 4}), torch::tensor(actions), acted.log_probs, acted.values,
                             iv ? acted.weights : torch::Tensor());
        buffer.record_outcome(t, torch::randn({2, v}), torch::zeros({2}), torch::zeros({2}), torch::zeros({2, v}));
      }
      buffer.compute(torch::zeros({2, v}), 0.99, 0.95);
      for (int update = 0; update < 3; ++update) agent.update(buffer, 0.1 * update);
      return same_as_rank_zero(group, agent.network().parameters());
    });
    EXPECT_EQ(codes, (std::vector<int>{0, 0})) << method;
  }
}

// Ranks whose gradients differ (another network, or a head with no gradient on one) get one clear error,
// not a hang or mixed-up buckets.
TEST(ProcessGroup, ControlCollectivesSumAgreeAndMoveBytes) {
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(3, [&](int rank) {
    ProcessGroup group(place_of(rank, 3, port));
    std::vector<double> values = {1.0 + rank, 0.5 * rank};
    group.sum(values);
    if (values != std::vector<double>{6.0, 1.5}) return 10;
    if (!group.any(rank == 2) || group.any(false)) return 11;
    std::string text = rank == 1 ? std::string("from one\0with a zero", 20) : std::string("ignored");
    group.broadcast_bytes(text, 1);
    if (text != std::string("from one\0with a zero", 20)) return 12;
    // Rank r sends r copies of 'a'+r (rank 0 none); rank 0 hands rank r "to r" back, keeps its own.
    const std::vector<std::string> gathered = group.gather_bytes(std::string(rank, static_cast<char>('a' + rank)));
    if (rank == 0 && gathered != std::vector<std::string>{"", "b", "cc"}) return 13;
    if (rank != 0 && !gathered.empty()) return 14;
    const std::string mine = group.scatter_bytes({"own", "", "to 2"});
    if (mine != std::vector<std::string>{"own", "", "to 2"}[static_cast<std::size_t>(rank)]) return 15;
    return 0;
  });
  EXPECT_EQ(codes, (std::vector<int>{0, 0, 0}));
}

TEST(ProcessGroup, BackendsAreChosenByNameAndNcclOnlyWhereCompiled) {
  EXPECT_EQ(choose_backend("gloo", false), DistBackend::kGloo);
  EXPECT_EQ(choose_backend("auto", false), DistBackend::kGloo);
  EXPECT_EQ(choose_backend("auto", true), nccl_compiled() ? DistBackend::kNccl : DistBackend::kGloo);
  EXPECT_THROW(choose_backend("mpi", false), ConfigError);
  EXPECT_THROW(choose_backend("nccl", false), ConfigError);
  if (!nccl_compiled()) {
    try {
      choose_backend("nccl", true);
      ADD_FAILURE() << "nccl accepted without NCCL";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("built without CUDA and NCCL; use --dist-backend gloo"), std::string::npos);
    }
  }
}

// NCCL needs CUDA and a LibTorch built with NCCL; elsewhere this skips.
TEST(ProcessGroup, TwoNcclRanksAverageCudaGradients_CUDA) {
  if (!nccl_compiled() || !torch::cuda::is_available() || torch::cuda::device_count() < 1) {
    GTEST_SKIP() << "needs CUDA and a LibTorch with NCCL";
  }
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    ProcessGroupOptions options;
    options.backend = DistBackend::kNccl;
    ProcessGroup group(place_of(rank, 2, port), options);
    const torch::Device device(torch::kCUDA, rank % static_cast<int>(torch::cuda::device_count()));
    torch::Tensor w = torch::zeros({4}, torch::TensorOptions().device(device).requires_grad(true));
    (w * static_cast<double>(rank + 1)).sum().backward();
    group.average_gradients({w});
    return torch::allclose(w.grad().cpu(), torch::full({4}, 1.5)) ? 0 : 10;
  });
  EXPECT_EQ(codes, (std::vector<int>{0, 0}));
}

TEST(ProcessGroup, RanksWithDifferentGradientsAreRefused) {
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    ProcessGroup group(place_of(rank, 2, port));
    torch::nn::Linear layer(4, rank == 0 ? 3 : 2);
    layer->forward(torch::randn({2, 4})).sum().backward();
    group.average_gradients(layer->parameters());
    return 0;
  });
  EXPECT_EQ(codes, (std::vector<int>{kExitFailure, kExitFailure}));
}

TEST(ProcessGroup, ARendezvousThatNeverCompletesFailsWithinTheTimeout) {
  const int port = free_local_port();
  ProcessGroupOptions options;
  options.timeout = std::chrono::milliseconds(1500);
  const auto start = std::chrono::steady_clock::now();
  try {
    ProcessGroup group(place_of(0, 2, port), options);  // rank 1 never comes
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), kExitFailure);
    EXPECT_NE(
        std::string(e.what()).find(fmt::format("rank 0 of 2: the rendezvous at 127.0.0.1:{} did not complete", port)),
        std::string::npos)
        << e.what();
  }
  // Within the timeout, not twice it (the store's wait, then Gloo's: 3.56 s before).
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(3000));
}

// Ranks launched with different WORLD_SIZE values: the one that differs from rank 0 says so (exit 2) before
// it counts itself in; rank 0 then waits for a rank that never comes and ends at its timeout (exit 1).
TEST(ProcessGroup, ARankWithAnotherWorldSizeIsRefusedNamingBoth) {
  const int port = free_local_port();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    ProcessGroupOptions options;
    options.timeout = std::chrono::seconds(3);
    try {
      ProcessGroup group(place_of(rank, rank == 0 ? 2 : 3, port), options);
    } catch (const ConfigError& e) {
      const bool named = std::string(e.what()) ==
                         "rank 1: environment variable WORLD_SIZE=3 where rank 0 has 2; "
                         "launch every rank with the same WORLD_SIZE";
      return named ? kExitBadInput : 10;
    }
    return 0;
  });
  EXPECT_EQ(codes, (std::vector<int>{kExitFailure, kExitBadInput}));
}

TEST(ProcessGroup, AnInterfaceThatDoesNotExistIsNamedAsTheVariableThatChoseIt) {
  ::setenv("GLOO_SOCKET_IFNAME", "nosuchif0", 1);
  try {
    ProcessGroup group(place_of(0, 1, free_local_port()), ProcessGroupOptions{});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("environment variable GLOO_SOCKET_IFNAME='nosuchif0': ", 0), 0U) << e.what();
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
  ::unsetenv("GLOO_SOCKET_IFNAME");
}

TEST(ProcessGroup, ARankThatDiesEndsTheOtherWithinTheTimeout) {
  const int port = free_local_port();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int> codes = run_ranks(2, [&](int rank) {
    ProcessGroupOptions options;
    options.timeout = std::chrono::seconds(3);
    ProcessGroup group(place_of(rank, 2, port), options);
    if (rank == 1) ::_exit(0);  // dies before the update
    Problem problem(1, 2);
    problem.loss(0, 16).backward();
    group.average_gradients(problem.net->parameters());
    return 0;  // not reached: the all-reduce throws
  });
  EXPECT_EQ(codes[0], kExitFailure);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  // Rank 0 ran in this process: a write to the dead peer's socket is an error there, not a SIGPIPE death
  // (1 run in 15 died of it).
  struct sigaction on_pipe {};
  ASSERT_EQ(::sigaction(SIGPIPE, nullptr, &on_pipe), 0);
  EXPECT_EQ(on_pipe.sa_handler, SIG_IGN);
}

}  // namespace
}  // namespace ivrl::agents
