#pragma once
// TensorBoard event files written and read here, without TensorFlow or protoc: TFRecord framing (length,
// masked CRC-32C of the length, payload, masked CRC-32C of the payload) around tensorflow.Event messages
// encoded by hand with the few fields scalars need:
//   Event   { double wall_time = 1; int64 step = 2; string file_version = 3; Summary summary = 5; }
//   Summary { repeated Value value = 1; }   Value { string tag = 1; float simple_value = 2; }
// TensorBoard reads the files as written (`tensorboard --logdir RUN_DIR`).

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace ivrl {

struct TfEvent {
  double wall_time = 0;
  std::int64_t step = 0;
  std::string file_version;                            ///< set on a file's first event only
  std::vector<std::pair<std::string, float>> scalars;  ///< (tag, simple_value)
};

class TfEventWriter {
 public:
  /// Creates DIR/events.out.tfevents.<unix seconds>.<host> and writes the file-version event.
  explicit TfEventWriter(const std::string& dir);
  ~TfEventWriter();
  TfEventWriter(const TfEventWriter&) = delete;
  TfEventWriter& operator=(const TfEventWriter&) = delete;

  /// Writes one event holding `scalars` at `step` and flushes it. Throws IoError if the disk refuses it.
  void write_scalars(std::int64_t step, const std::vector<std::pair<std::string, float>>& scalars);
  const std::string& path() const { return path_; }

 private:
  void write_event(const TfEvent& event);

  std::string path_;
  std::FILE* file_ = nullptr;
};

/// The protobuf bytes of `event`.
std::string encode_tf_event(const TfEvent& event);
/// Frames `payload` as one TFRecord.
std::string tf_record(const std::string& payload);
/// Reads every event of a file, checking both CRCs of every record. Throws IoError naming the file and
/// the record's offset on a bad CRC, a truncated record or a malformed message.
std::vector<TfEvent> read_tf_events(const std::string& path);

}  // namespace ivrl
