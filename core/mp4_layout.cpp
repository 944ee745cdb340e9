#include "core/mp4_layout.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <string_view>

#include "core/error.h"

namespace ivrl {

namespace {

constexpr std::int64_t kMaxMovieBoxBytes = std::int64_t{64} << 20U;

std::uint64_t big_endian(const unsigned char* bytes, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8U) | bytes[i];
  return value;
}

// A box's type and where its contents lie, relative to the start of what was searched.
struct Box {
  std::string_view type;
  std::uint64_t content_offset = 0;
  std::uint64_t size = 0;  // the whole box, header included
};

// The box starting at `offset` of a region of `region_size` bytes whose header bytes are `header` (at least 16
// where available); nullopt when its header or its size does not fit the region.
std::optional<Box> parse_box(const unsigned char* header, std::uint64_t available, std::uint64_t offset,
                             std::uint64_t region_size) {
  if (available < 8) return std::nullopt;
  Box box;
  box.type = std::string_view(reinterpret_cast<const char*>(header + 4), 4);
  box.size = big_endian(header, 4);
  std::uint64_t header_bytes = 8;
  if (box.size == 1) {  // a 64-bit size follows the type
    if (available < 16) return std::nullopt;
    box.size = big_endian(header + 8, 8);
    header_bytes = 16;
  } else if (box.size == 0) {  // the box runs to the end of the region
    box.size = region_size - offset;
  }
  if (box.size < header_bytes || box.size > region_size - offset) return std::nullopt;
  box.content_offset = offset + header_bytes;
  return box;
}

// The contents of the first child box of type `type` within `contents`; empty when there is none.
std::string_view child(std::string_view contents, std::string_view type) {
  std::uint64_t offset = 0;
  while (offset < contents.size()) {
    const auto* header = reinterpret_cast<const unsigned char*>(contents.data() + offset);
    const std::optional<Box> box = parse_box(header, contents.size() - offset, offset, contents.size());
    if (!box) return {};
    if (box->type == type) return contents.substr(box->content_offset, box->size - (box->content_offset - offset));
    offset += box->size;
  }
  return {};
}

// The sample count of the first track described by the movie box's contents; -1 when it has none.
std::int64_t first_track_samples(std::string_view movie) {
  std::string_view box = movie;
  for (const std::string_view type : {"trak", "mdia", "minf", "stbl", "stsz"}) box = child(box, type);
  if (box.size() < 12) return -1;  // version and flags, sample_size, sample_count
  return static_cast<std::int64_t>(big_endian(reinterpret_cast<const unsigned char*>(box.data()) + 8, 4));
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

}  // namespace

Mp4Layout read_mp4_layout(const std::string& path) {
  const ReadOnlyFile file(path);
  const std::uint64_t file_size = file.size();
  Mp4Layout layout;
  bool has_movie = false;
  std::uint64_t offset = 0;
  while (offset < file_size) {
    unsigned char header[16];
    const std::uint64_t got = file.read(offset, header, sizeof header);
    const std::optional<Box> box = parse_box(header, got, offset, file_size);
    if (!box) return layout;  // cut short: incomplete
    if (box->type == "moov" && !has_movie) {
      const std::uint64_t content_size = box->size - (box->content_offset - offset);
      if (content_size > static_cast<std::uint64_t>(kMaxMovieBoxBytes)) return layout;
      std::string movie(content_size, '\0');
      if (file.read(box->content_offset, movie.data(), content_size) != content_size) return layout;
      layout.samples = first_track_samples(movie);
      has_movie = true;
    }
    offset += box->size;
  }
  layout.complete = has_movie && offset == file_size;
  return layout;
}

}  // namespace ivrl
