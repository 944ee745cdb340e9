#include "agents/archive.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "core/error.h"

namespace ivrl::agents {

namespace {

constexpr std::string_view kMagic = "IVRLSTAT";
constexpr std::uint32_t kVersion = 1;
constexpr std::uint8_t kTensorEntry = 1;
constexpr std::uint8_t kArchiveEntry = 2;
constexpr std::size_t kMaxKey = 255;
constexpr int kMaxDepth = 16;
constexpr int kMaxRank = 8;
// Entries in a whole state file: each costs a few hundred bytes of memory when parsed whatever its size in the
// file (a checkpoint of 4,096 envs has about 25,000), so their number is bounded, not only the file's bytes.
constexpr std::uint64_t kMaxEntries = std::uint64_t{1} << 18U;

// The dtypes a state file may hold, by their code in the format.
struct DtypeCode {
  std::uint8_t code;
  torch::ScalarType type;
};
constexpr std::array<DtypeCode, 10> kDtypes = {{{1, torch::kFloat32},
                                                {2, torch::kFloat64},
                                                {3, torch::kInt64},
                                                {4, torch::kInt32},
                                                {5, torch::kInt16},
                                                {6, torch::kInt8},
                                                {7, torch::kUInt8},
                                                {8, torch::kBool},
                                                {9, torch::kFloat16},
                                                {10, torch::kBFloat16}}};

bool host_is_little_endian() {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void check_key(const std::string& key) {
  bool printable = !key.empty() && key.size() <= kMaxKey;
  for (const char c : key) printable = printable && c > ' ' && c < 0x7f;
  if (!printable) throw CheckpointError(fmt::format("state key '{}' cannot be stored (internal error)", key));
}

}  // namespace

// Appends an archive's bytes to a string.
class ArchiveWriter {
 public:
  explicit ArchiveWriter(std::string& out) : out_(out) {}

  /// The bytes archive(a) appends.
  static std::size_t size_of(const Archive& a) {
    std::size_t bytes = sizeof(std::uint32_t);
    for (const auto& [key, tensor] : a.tensors_) {
      bytes += 3 + key.size() + 2 + 8 * static_cast<std::size_t>(tensor.dim()) + 8 +
               static_cast<std::size_t>(tensor.numel()) * tensor.element_size();
    }
    for (const auto& [key, child] : a.children_) bytes += 3 + key.size() + size_of(child);
    return bytes;
  }

  void archive(const Archive& a) {
    put<std::uint32_t>(static_cast<std::uint32_t>(a.tensors_.size() + a.children_.size()));
    for (const auto& [key, tensor] : a.tensors_) {
      header(kTensorEntry, key);
      this->tensor(tensor);
    }
    for (const auto& [key, child] : a.children_) {
      header(kArchiveEntry, key);
      archive(child);
    }
  }

  template <class T>
  void put(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }

 private:
  void header(std::uint8_t kind, const std::string& key) {
    put<std::uint8_t>(kind);
    put<std::uint16_t>(static_cast<std::uint16_t>(key.size()));
    out_.append(key);
  }

  void tensor(const torch::Tensor& t) {
    std::uint8_t code = 0;
    for (const DtypeCode& d : kDtypes) {
      if (d.type == t.scalar_type()) code = d.code;
    }
    put<std::uint8_t>(code);
    put<std::uint8_t>(static_cast<std::uint8_t>(t.dim()));
    for (const std::int64_t size : t.sizes()) put<std::int64_t>(size);
    const auto bytes = static_cast<std::uint64_t>(t.numel()) * t.element_size();
    put<std::uint64_t>(bytes);
    out_.append(static_cast<const char*>(t.data_ptr()), bytes);
  }

  std::string& out_;
};

// Parses an archive from bytes, bounding every count and size by the bytes left.
class ArchiveReader {
 public:
  explicit ArchiveReader(std::string_view bytes) : bytes_(bytes) {}

  void archive(Archive& a, int depth) {
    if (depth > kMaxDepth) fail(fmt::format("archives nested deeper than {}", kMaxDepth));
    const auto count = get<std::uint32_t>("entry count");
    for (std::uint32_t i = 0; i < count; ++i) {
      if (++entries_ > kMaxEntries) fail(fmt::format("more than {} entries", kMaxEntries));
      const auto kind = get<std::uint8_t>("entry kind");
      const std::string key = this->key();
      if (a.tensors_.count(key) != 0 || a.children_.count(key) != 0) fail(fmt::format("key '{}' twice", key));
      if (kind == kTensorEntry) {
        a.tensors_.emplace(key, tensor(key));
      } else if (kind == kArchiveEntry) {
        archive(a.children_[key], depth + 1);
      } else {
        fail(fmt::format("entry '{}' of unknown kind {}", key, kind));
      }
    }
  }

  void expect_magic() {
    if (bytes_.substr(0, kMagic.size()) != kMagic) {
      throw CheckpointError("not an ivrl state file (no IVRLSTAT header; written by another program or an older ivrl)");
    }
    pos_ = kMagic.size();
    const auto version = get<std::uint32_t>("version");
    if (version != kVersion) fail(fmt::format("format version {} (this ivrl reads {})", version, kVersion));
  }

  void expect_end() const {
    if (pos_ != bytes_.size()) fail(fmt::format("{} bytes after the end of the state", bytes_.size() - pos_));
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(fmt::format("malformed state at byte {}: {}", pos_, what));
  }

  std::string_view take(std::size_t n, const char* what) {
    if (n > bytes_.size() - pos_) fail(fmt::format("ends inside the {}", what));
    const std::string_view out = bytes_.substr(pos_, n);
    pos_ += n;
    return out;
  }

  template <class T>
  T get(const char* what) {
    T value;
    std::memcpy(&value, take(sizeof(T), what).data(), sizeof(T));
    return value;
  }

  std::string key() {
    const auto length = get<std::uint16_t>("key length");
    if (length == 0 || length > kMaxKey) fail(fmt::format("a key of {} bytes", length));
    std::string key(take(length, "key"));
    for (const char c : key) {
      if (c <= ' ' || c >= 0x7f) fail("a key with a space or a non-printable byte");
    }
    return key;
  }

  torch::ScalarType dtype(const std::string& key) {
    const auto code = get<std::uint8_t>("dtype");
    for (const DtypeCode& d : kDtypes) {
      if (d.code == code) return d.type;
    }
    fail(fmt::format("tensor '{}' of unknown dtype {}", key, code));
  }

  torch::Tensor tensor(const std::string& key) {
    const torch::ScalarType type = dtype(key);
    const auto rank = get<std::uint8_t>("rank");
    if (rank > kMaxRank) fail(fmt::format("tensor '{}' of rank {} (at most {})", key, rank, kMaxRank));
    std::vector<std::int64_t> sizes(rank);
    const std::uint64_t element = c10::elementSize(type);
    std::uint64_t numel = 1;
    std::uint64_t nonzero = 1;  // the product of the sizes other than 0
    for (std::int64_t& size : sizes) {
      size = get<std::int64_t>("sizes");
      const std::uint64_t limit = (bytes_.size() - pos_) / element;  // what the rest of the input could hold
      if (size < 0) fail(fmt::format("tensor '{}' with a negative size", key));
      if (size != 0 && numel > limit / static_cast<std::uint64_t>(size)) {
        fail(fmt::format("tensor '{}' larger than the file", key));
      }
      numel *= static_cast<std::uint64_t>(size);
      // The sizes other than 0 too: with a size 0 the product stays 0 whatever the others are, and torch's
      // strides of sizes like [0, 2^62, 2^62] overflow. An empty tensor's other sizes are a network's or a
      // frame's (at most 2^40 in all).
      if (size != 0 && nonzero > (std::uint64_t{1} << 40) / static_cast<std::uint64_t>(size)) {
        fail(fmt::format("tensor '{}' with sizes beyond any network's", key));
      }
      if (size != 0) nonzero *= static_cast<std::uint64_t>(size);
    }
    const auto byte_count = get<std::uint64_t>("byte count");
    if (byte_count != numel * element) {
      fail(fmt::format("tensor '{}' has {} bytes for {} elements of {} bytes", key, byte_count, numel, element));
    }
    const std::string_view data = take(static_cast<std::size_t>(byte_count), "tensor data");
    if (type == torch::kBool) {
      for (const char c : data) {
        if (c != 0 && c != 1) fail(fmt::format("bool tensor '{}' holds a value other than 0 and 1", key));
      }
    }
    torch::Tensor t = torch::empty(sizes, torch::TensorOptions().dtype(type));
    if (byte_count > 0) std::memcpy(t.data_ptr(), data.data(), data.size());
    return t;
  }

  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::uint64_t entries_ = 0;  // entries read so far, children's included
};

void Archive::write(const std::string& key, const torch::Tensor& tensor) {
  check_key(key);
  if (children_.count(key) != 0) throw CheckpointError(fmt::format("state key '{}' used twice (internal error)", key));
  const bool known =
      std::any_of(kDtypes.begin(), kDtypes.end(), [&](const DtypeCode& d) { return d.type == tensor.scalar_type(); });
  if (!known || tensor.dim() > kMaxRank) {
    throw CheckpointError(fmt::format("tensor '{}' cannot be stored (internal error)", key));
  }
  // One copy, contiguous and on the host, whatever the source (a replay buffer's frames can be gigabytes).
  torch::Tensor copy = torch::empty(tensor.sizes(), tensor.options().device(torch::kCPU).requires_grad(false));
  copy.copy_(tensor.detach());
  tensors_[key] = std::move(copy);
}

Archive& Archive::add_child(const std::string& key) {
  check_key(key);
  if (tensors_.count(key) != 0 || children_.count(key) != 0) {
    throw CheckpointError(fmt::format("state key '{}' used twice (internal error)", key));
  }
  return children_[key];
}

torch::Tensor Archive::find_tensor(const std::string& key) const {
  const auto found = tensors_.find(key);
  return found == tensors_.end() ? torch::Tensor() : found->second;
}

const torch::Tensor& Archive::tensor(const std::string& key) const {
  const auto found = tensors_.find(key);
  if (found == tensors_.end()) throw CheckpointError(fmt::format("checkpoint has no '{}'", key));
  return found->second;
}

const Archive& Archive::child(const std::string& key) const {
  const auto found = children_.find(key);
  if (found == children_.end()) throw CheckpointError(fmt::format("checkpoint has no '{}'", key));
  return found->second;
}

std::vector<std::string> Archive::keys() const {
  std::vector<std::string> keys;
  for (const auto& item : tensors_) keys.push_back(item.first);
  for (const auto& item : children_) keys.push_back(item.first);
  return keys;
}

std::string Archive::to_bytes() const {
  if (!host_is_little_endian()) throw CheckpointError("ivrl state files are little-endian; this host is not");
  std::string out;
  out.reserve(kMagic.size() + sizeof(kVersion) + ArchiveWriter::size_of(*this));  // no reallocation
  out.append(kMagic);
  ArchiveWriter writer(out);
  writer.put<std::uint32_t>(kVersion);
  writer.archive(*this);
  return out;
}

Archive Archive::from_bytes(std::string_view bytes) {
  if (!host_is_little_endian()) throw CheckpointError("ivrl state files are little-endian; this host is not");
  ArchiveReader reader(bytes);
  reader.expect_magic();
  Archive root;
  reader.archive(root, 0);
  reader.expect_end();
  return root;
}

}  // namespace ivrl::agents
