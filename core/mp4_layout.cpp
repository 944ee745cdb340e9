#include "core/mp4_layout.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <string_view>

#include "core/error.h"

namespace ivrl {

namespace {

std::uint64_t big_endian(const unsigned char* bytes, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8U) | bytes[i];
  return value;
}

class ReadOnlyFile {
 public:
  explicit ReadOnlyFile(const std::string& path) : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    if (fd_ < 0) fail("cannot open");
  }
  ~ReadOnlyFile() { ::close(fd_); }
  ReadOnlyFile(const ReadOnlyFile&) = delete;
  ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;

  std::uint64_t size() const {
    struct stat info {};
    if (::fstat(fd_, &info) != 0) fail("cannot stat");
    return static_cast<std::uint64_t>(info.st_size);
  }
  /// Reads up to `count` bytes at `offset` into `out`; returns how many there were.
  std::uint64_t read(std::uint64_t offset, void* out, std::uint64_t count) const {
    std::uint64_t done = 0;
    while (done < count) {
      const ssize_t got = ::pread(fd_, static_cast<char*>(out) + done, count - done, static_cast<off_t>(offset + done));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) fail("cannot read");
      if (got == 0) break;
      done += static_cast<std::uint64_t>(got);
    }
    return done;
  }

 private:
  [[noreturn]] void fail(const char* what) const {
    const int e = errno;
    throw IoError(fmt::format("{}: {} the video to check it: {}", path_, what, std::strerror(e)),
                  exit_code_for_errno(e));
  }
  std::string path_;
  int fd_;
};

// A box of the file: its type and where it and its contents lie (offsets from the start of the file).
struct Box {
  char type[4] = {};
  std::uint64_t content = 0;  // where its contents begin, after the header
  std::uint64_t end = 0;      // one past its last byte

  bool is(std::string_view name) const { return std::string_view(type, 4) == name; }
};

// The box whose header starts at `offset` within a parent that ends at `parent_end`; nullopt when its header
// or its size does not fit the parent (a file cut short).
std::optional<Box> box_at(const ReadOnlyFile& file, std::uint64_t offset, std::uint64_t parent_end) {
  unsigned char header[16];
  const std::uint64_t available =
      std::min<std::uint64_t>(file.read(offset, header, sizeof header), parent_end - offset);
  if (available < 8) return std::nullopt;
  Box box;
  std::memcpy(box.type, header + 4, 4);
  std::uint64_t size = big_endian(header, 4);
  std::uint64_t header_bytes = 8;
  if (size == 1) {  // a 64-bit size follows the type
    if (available < 16) return std::nullopt;
    size = big_endian(header + 8, 8);
    header_bytes = 16;
  } else if (size == 0) {  // the box runs to the end of its parent
    size = parent_end - offset;
  }
  if (size < header_bytes || size > parent_end - offset) return std::nullopt;
  box.content = offset + header_bytes;
  box.end = offset + size;
  return box;
}

// The first child of `parent` of type `type`; nullopt when there is none.
std::optional<Box> child(const ReadOnlyFile& file, const Box& parent, std::string_view type) {
  for (std::uint64_t offset = parent.content; offset < parent.end;) {
    const std::optional<Box> box = box_at(file, offset, parent.end);
    if (!box) return std::nullopt;
    if (box->is(type)) return box;
    offset = box->end;
  }
  return std::nullopt;
}

// The sample count of the first track that the movie box describes; nullopt when it has no sample size box.
std::optional<std::int64_t> first_track_samples(const ReadOnlyFile& file, const Box& movie) {
  std::optional<Box> box = movie;
  for (const std::string_view type : {"trak", "mdia", "minf", "stbl", "stsz"}) {
    box = child(file, *box, type);
    if (!box) return std::nullopt;
  }
  unsigned char contents[12];  // version and flags, sample_size, sample_count
  if (box->end - box->content < sizeof contents ||
      file.read(box->content, contents, sizeof contents) != sizeof contents) {
    return std::nullopt;
  }
  return static_cast<std::int64_t>(big_endian(contents + 8, 4));
}

}  // namespace

Mp4Layout read_mp4_layout(const std::string& path) {
  const ReadOnlyFile file(path);
  const std::uint64_t file_size = file.size();
  Mp4Layout layout;
  bool has_movie = false;
  std::uint64_t offset = 0;
  while (offset < file_size) {
    const std::optional<Box> box = box_at(file, offset, file_size);
    if (!box) return layout;  // cut short: incomplete
    if (box->is("moov") && !has_movie) {
      layout.samples = first_track_samples(file, *box);
      has_movie = true;
    }
    offset = box->end;
  }
  layout.complete = has_movie && offset == file_size;
  return layout;
}

}  // namespace ivrl
