#include "core/tfevents.h"

#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>

#include "core/crc32c.h"
#include "core/error.h"
#include "core/files.h"
#include "core/host_name.h"

namespace ivrl {

namespace {

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void put_varint(std::string& out, std::uint64_t value) {
  while (value >= 0x80U) {
    out.push_back(static_cast<char>((value & 0x7FU) | 0x80U));
    value >>= 7U;
  }
  out.push_back(static_cast<char>(value));
}

template <class T>
void put_fixed(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // little-endian hosts only, as TensorBoard's format is
  out.append(bytes, sizeof(T));
}

void put_bytes(std::string& out, int field, const std::string& bytes) {
  put_varint(out, static_cast<std::uint64_t>(field) << 3U | 2U);
  put_varint(out, bytes.size());
  out += bytes;
}

// A cursor over protobuf bytes; every read checks bounds.
struct Reader {
  const std::string& bytes;
  std::size_t pos;
  std::size_t end;
  const std::string& where;

  [[noreturn]] void fail(const char* what) const {
    throw IoError(fmt::format("{}: malformed event ({}); the file is damaged", where, what));
  }
  bool done() const { return pos >= end; }
  std::uint64_t varint() {
    std::uint64_t value = 0;
    for (unsigned shift = 0; shift < 64; shift += 7) {
      if (pos >= end) fail("truncated varint");
      const auto byte = static_cast<unsigned char>(bytes[pos++]);
      value |= static_cast<std::uint64_t>(byte & 0x7FU) << shift;
      if ((byte & 0x80U) == 0) return value;
    }
    fail("varint too long");
  }
  template <class T>
  T fixed() {
    if (end - pos < sizeof(T)) fail("truncated fixed field");
    T value;
    std::memcpy(&value, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
    return value;
  }
  Reader sub() {
    const std::uint64_t size = varint();
    if (size > end - pos) fail("length past the end");
    Reader inner{bytes, pos, pos + static_cast<std::size_t>(size), where};
    pos += static_cast<std::size_t>(size);
    return inner;
  }
  void skip(unsigned wire) {
    switch (wire) {
      case 0:
        varint();
        break;
      case 1:
        fixed<std::uint64_t>();
        break;
      case 2:
        sub();
        break;
      case 5:
        fixed<std::uint32_t>();
        break;
      default:
        fail("unknown wire type");
    }
  }
};

std::pair<std::string, float> decode_value(Reader r) {
  std::pair<std::string, float> value;
  while (!r.done()) {
    const std::uint64_t key = r.varint();
    if (key == (1U << 3U | 2U)) {
      const Reader s = r.sub();
      value.first = r.bytes.substr(s.pos, s.end - s.pos);
    } else if (key == (2U << 3U | 5U)) {
      value.second = r.fixed<float>();
    } else {
      r.skip(static_cast<unsigned>(key & 7U));
    }
  }
  return value;
}

TfEvent decode_event(Reader r) {
  TfEvent event;
  while (!r.done()) {
    const std::uint64_t key = r.varint();
    if (key == (1U << 3U | 1U)) {
      event.wall_time = r.fixed<double>();
    } else if (key == (2U << 3U | 0U)) {
      event.step = static_cast<std::int64_t>(r.varint());
    } else if (key == (3U << 3U | 2U)) {
      const Reader s = r.sub();
      event.file_version = r.bytes.substr(s.pos, s.end - s.pos);
    } else if (key == (5U << 3U | 2U)) {
      Reader summary = r.sub();
      while (!summary.done()) {
        const std::uint64_t skey = summary.varint();
        if (skey == (1U << 3U | 2U)) {
          event.scalars.push_back(decode_value(summary.sub()));
        } else {
          summary.skip(static_cast<unsigned>(skey & 7U));
        }
      }
    } else {
      r.skip(static_cast<unsigned>(key & 7U));
    }
  }
  return event;
}

}  // namespace

std::string encode_tf_event(const TfEvent& event) {
  std::string out;
  put_varint(out, 1U << 3U | 1U);
  put_fixed(out, event.wall_time);
  put_varint(out, 2U << 3U | 0U);
  put_varint(out, static_cast<std::uint64_t>(event.step));
  if (!event.file_version.empty()) put_bytes(out, 3, event.file_version);
  if (!event.scalars.empty()) {
    std::string summary;
    for (const auto& [tag, value] : event.scalars) {
      std::string v;
      put_bytes(v, 1, tag);
      put_varint(v, 2U << 3U | 5U);
      put_fixed(v, value);
      put_bytes(summary, 1, v);
    }
    put_bytes(out, 5, summary);
  }
  return out;
}

std::string tf_record(const std::string& payload) {
  std::string out;
  const auto length = static_cast<std::uint64_t>(payload.size());
  put_fixed(out, length);
  put_fixed(out, mask_crc(crc32c(out.data(), sizeof(length))));
  out += payload;
  put_fixed(out, mask_crc(crc32c(payload)));
  return out;
}

std::vector<TfEvent> read_tf_events(const std::string& path) {
  const std::string bytes = read_file(path);
  std::vector<TfEvent> events;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::string where = fmt::format("{} (record at byte {})", path, pos);
    if (bytes.size() - pos < 12) throw IoError(fmt::format("{}: truncated record header", where));
    std::uint64_t length;
    std::uint32_t length_crc;
    std::memcpy(&length, bytes.data() + pos, 8);
    std::memcpy(&length_crc, bytes.data() + pos + 8, 4);
    if (mask_crc(crc32c(bytes.data() + pos, 8)) != length_crc) {
      throw IoError(fmt::format("{}: length CRC mismatch; the file is damaged", where));
    }
    if (length > bytes.size() - pos - 12 || bytes.size() - pos - 12 - length < 4) {
      throw IoError(fmt::format("{}: truncated record", where));
    }
    std::uint32_t data_crc;
    std::memcpy(&data_crc, bytes.data() + pos + 12 + length, 4);
    if (mask_crc(crc32c(bytes.data() + pos + 12, length)) != data_crc) {
      throw IoError(fmt::format("{}: data CRC mismatch; the file is damaged", where));
    }
    events.push_back(decode_event(Reader{bytes, pos + 12, pos + 12 + static_cast<std::size_t>(length), where}));
    pos += 12 + static_cast<std::size_t>(length) + 4;
  }
  return events;
}

TfEventWriter::TfEventWriter(const std::string& dir) {
  path_ = fmt::format("{}/events.out.tfevents.{}.{}", dir, static_cast<long long>(std::time(nullptr)), host_name());
  file_ = open_for_appending(path_, /*binary=*/true);
  TfEvent first;
  first.wall_time = unix_seconds();
  first.file_version = "brain.Event:2";
  write_event(first);
}

TfEventWriter::~TfEventWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TfEventWriter::write_scalars(std::int64_t step, const std::vector<std::pair<std::string, float>>& scalars) {
  TfEvent event;
  event.wall_time = unix_seconds();
  event.step = step;
  event.scalars = scalars;
  write_event(event);
}

void TfEventWriter::write_event(const TfEvent& event) {
  const std::string record = tf_record(encode_tf_event(event));
  if (std::fwrite(record.data(), 1, record.size(), file_) != record.size() || std::fflush(file_) != 0) {
    const int error = errno;
    throw IoError(fmt::format("{}: cannot write: {}{}", path_, std::strerror(error),
                              write_failure_fix(error, /*resumable=*/false)),
                  exit_code_for_errno(error));
  }
}

}  // namespace ivrl
