#pragma once
// A tree of named tensors with ivrl's own byte format: what state.pt holds. Nothing in it is code, so reading a
// hostile file runs only this file's parser, which bounds every size by the bytes that are there (LibTorch's
// archive format is a TorchScript module whose importer compiles source text and crashes on crafted input).
//
// Format (little-endian): "IVRLSTAT", u32 version (1), then the root archive:
//   archive := u32 count, count × entry (keys unique, at most 16 levels of nested archives)
//   entry   := u8 kind (1 tensor, 2 archive), u16 key length (1..255), key (printable ASCII, no space)
//   tensor  := u8 dtype, u8 rank (≤ 8), i64 sizes[rank] (≥ 0), u64 byte count (= numel × element size), bytes
// and nothing after the root archive.

#include <torch/types.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace ivrl::agents {

class Archive {
 public:
  /// Stores a contiguous CPU copy of `tensor` under `key`, replacing what was there. Throws CheckpointError
  /// for a key the format cannot hold or a dtype it does not know (an internal error).
  void write(const std::string& key, const torch::Tensor& tensor);
  /// The (new, empty) nested archive under `key`.
  Archive& add_child(const std::string& key);

  /// The tensor under `key` (on the CPU), or an undefined tensor when there is none.
  torch::Tensor find_tensor(const std::string& key) const;
  /// The tensor under `key`. Throws CheckpointError naming the key when there is none.
  const torch::Tensor& tensor(const std::string& key) const;
  /// The nested archive under `key`. Throws CheckpointError naming the key when there is none.
  const Archive& child(const std::string& key) const;
  bool has_child(const std::string& key) const { return children_.count(key) != 0; }

  /// The keys of the tensors, then of the nested archives, each sorted.
  std::vector<std::string> keys() const;

  /// The archive in the format above.
  std::string to_bytes() const;
  /// Parses what to_bytes wrote. Throws CheckpointError saying what is wrong and at which byte.
  static Archive from_bytes(std::string_view bytes);

 private:
  std::map<std::string, torch::Tensor> tensors_;
  std::map<std::string, Archive> children_;

  friend class ArchiveReader;
  friend class ArchiveWriter;
};

}  // namespace ivrl::agents
