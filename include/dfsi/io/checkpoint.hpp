#pragma once
// Checkpoints (DESIGN decision 6): a run's state as named blocks in one binary file, written
// through write_atomically (files.hpp) so that a run that dies keeps its last whole checkpoint,
// and a run restored from it takes the same steps as one that never stopped.
//
// A state is described once, by a function that visits it with an archive (the pattern of
// FractionalStep::checkpoint): CheckpointWriter saves what it is shown, CheckpointReader
// restores into it and checks that each block has the size it is read into, so a checkpoint of
// another grid or build stops with a message instead of a scrambled run.
//
// The file: the line "dfsi-checkpoint 2", then blocks (name length u32, name, element size u8,
// count u64, the elements as they lie in memory), then a block named "end" holding one u64, the
// FNV-1a hash of every byte between the first line and the end block. A file without the end
// block was cut short, one whose hash differs was damaged: both are refused. Native byte order: a
// checkpoint is for the machine that wrote it.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dfsi/core/error.hpp"
#include "dfsi/io/files.hpp"

namespace dfsi::io {

// A checkpoint that cannot be gone on from (of another run, cut short, damaged): a run stops on
// it, where a study would otherwise count it as one more failed case.
class CheckpointError : public Error {
 public:
  using Error::Error;
};

namespace checkpoint_format {
inline const std::string magic = "dfsi-checkpoint 2\n";
inline const std::string end_block = "end";

// FNV-1a, 64 bits: cheap, and any changed or lost byte changes it.
class Hash {
 public:
  void add(const char* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) value_ = (value_ ^ std::uint8_t(data[i])) * 0x100000001b3ull;
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 0xcbf29ce484222325ull;
};
}  // namespace checkpoint_format

class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::ostream& out) : out_(out) {
    out_.write(checkpoint_format::magic.data(), std::streamsize(checkpoint_format::magic.size()));
  }

  template <class T>
  void array(const std::string& name, const T* data, std::size_t count) {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint: blocks hold plain values");
    if (name == checkpoint_format::end_block) fail("checkpoint: '{}' is the name of the closing block", name);
    if (!names_.insert(name).second) fail("checkpoint: block '{}' written twice", name);
    header(name, sizeof(T), count);
    put(reinterpret_cast<const char*>(data), sizeof(T) * count);
  }
  template <class T>
  void value(const std::string& name, const T& v) {
    array(name, &v, 1);
  }
  // A value the restoring run must already have (the viscosity, the case): kept to be compared.
  template <class T>
  void same(const std::string& name, const T& v) {
    static_assert(!std::is_array<T>::value, "checkpoint: pass text as std::string");
    value(name, v);
  }
  void same(const std::string& name, const std::string& text) { array(name, text.data(), text.size()); }

  // Closes the checkpoint with the hash of what it holds; a file without this is refused on
  // reading.
  void finish() {
    const std::uint64_t sum = hash_.value();
    header(checkpoint_format::end_block, sizeof sum, 1);
    out_.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  }

 private:
  void header(const std::string& name, std::size_t element, std::uint64_t count) {
    const auto length = std::uint32_t(name.size());
    const auto size = std::uint8_t(element);
    put(reinterpret_cast<const char*>(&length), sizeof length);
    put(name.data(), length);
    put(reinterpret_cast<const char*>(&size), sizeof size);
    put(reinterpret_cast<const char*>(&count), sizeof count);
  }
  void put(const char* data, std::size_t n) {
    hash_.add(data, n);
    out_.write(data, std::streamsize(n));
  }

  std::ostream& out_;
  std::set<std::string> names_;
  checkpoint_format::Hash hash_;
};

class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) fail("checkpoint: cannot open {}", path.string());
    std::string magic(checkpoint_format::magic.size(), '\0');
    in_.read(magic.data(), std::streamsize(magic.size()));
    if (!in_ || magic != checkpoint_format::magic)
      fail("checkpoint: {} is not a dfsi checkpoint of this version (remove it to start afresh)", path.string());
    index();
    verify();
  }

  const std::filesystem::path& path() const { return path_; }
  bool has(const std::string& name) const { return blocks_.count(name) > 0; }

  template <class T>
  void array(const std::string& name, T* data, std::size_t count) {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint: blocks hold plain values");
    const Block& b = block(name, sizeof(T));
    if (b.count != count)
      fail("checkpoint {}: block '{}' has {} values, the run has {} (another grid or set-up?)", path_.string(), name, b.count,
           count);
    in_.seekg(b.offset);
    in_.read(reinterpret_cast<char*>(data), std::streamsize(sizeof(T) * count));
    if (!in_) fail("checkpoint {}: reading block '{}' failed", path_.string(), name);
  }
  template <class T>
  void value(const std::string& name, T& v) {
    array(name, &v, 1);
  }
  template <class T>
  void same(const std::string& name, const T& v) {
    static_assert(!std::is_array<T>::value, "checkpoint: pass text as std::string");
    T saved;
    value(name, saved);
    if (!(saved == v)) fail("checkpoint {}: '{}' differs from this run's; it is of another run", path_.string(), name);
  }
  void same(const std::string& name, const std::string& text) {
    std::string saved(block(name, 1).count, '\0');
    array(name, saved.data(), saved.size());
    if (saved != text) fail("checkpoint {}: it is of '{}', this run is '{}'", path_.string(), saved, text);
  }

 private:
  struct Block {
    std::streamoff offset;
    std::size_t element;
    std::uint64_t count;
  };

  const Block& block(const std::string& name, std::size_t element) const {
    const auto it = blocks_.find(name);
    if (it == blocks_.end()) fail("checkpoint {}: no block '{}'", path_.string(), name);
    if (it->second.element != element)
      fail("checkpoint {}: block '{}' holds {}-byte values, not {}-byte", path_.string(), name, it->second.element, element);
    return it->second;
  }

  // Reads the headers, skipping the data, up to the closing block.
  void index() {
    const auto file_size = std::filesystem::file_size(path_);
    const auto cut_short = [&] { fail("checkpoint {}: cut short (no closing block); it was not finished", path_.string()); };
    for (;;) {
      std::uint32_t length = 0;
      std::uint8_t element = 0;
      std::uint64_t count = 0;
      in_.read(reinterpret_cast<char*>(&length), sizeof length);
      if (!in_ || length > max_name_length) cut_short();
      std::string name(length, '\0');
      in_.read(name.data(), length);
      in_.read(reinterpret_cast<char*>(&element), sizeof element);
      in_.read(reinterpret_cast<char*>(&count), sizeof count);
      if (!in_) cut_short();
      if (name == checkpoint_format::end_block) {
        if (element != sizeof checksum_ || count != 1) cut_short();
        in_.read(reinterpret_cast<char*>(&checksum_), sizeof checksum_);
        if (!in_) cut_short();
        end_ = std::streamoff(in_.tellg()) -
               std::streamoff(sizeof length + length + sizeof element + sizeof count + sizeof checksum_);
        return;
      }
      const std::streamoff offset = in_.tellg();
      if (std::uintmax_t(offset) + std::uintmax_t(element) * count > file_size) cut_short();
      blocks_[name] = Block{offset, element, count};
      in_.seekg(offset + std::streamoff(element * count));
    }
  }

  // Hashes the file from its first line to the end block and compares with the stored hash.
  void verify() {
    checkpoint_format::Hash hash;
    in_.seekg(std::streamoff(checkpoint_format::magic.size()));
    std::vector<char> buffer(1 << 16);
    for (std::streamoff left = end_ - std::streamoff(checkpoint_format::magic.size()); left > 0;) {
      const auto n = std::min<std::streamoff>(left, std::streamoff(buffer.size()));
      in_.read(buffer.data(), n);
      if (!in_) break;
      hash.add(buffer.data(), std::size_t(n));
      left -= n;
    }
    if (!in_ || hash.value() != checksum_)
      fail("checkpoint {}: damaged (its checksum does not match what it holds); remove it to start afresh", path_.string());
  }

  static constexpr std::uint32_t max_name_length = 4096;  // longer: not a header, the file is damaged

  std::filesystem::path path_;
  std::ifstream in_;
  std::map<std::string, Block> blocks_;
  std::uint64_t checksum_ = 0;
  std::streamoff end_ = 0;  // where the end block starts
};

// A vector whose length is part of the state (a history that grows each step): the length as
// the block <name>_count, the values as <name>. Restoring resizes it.
template <class Archive, class T>
void checkpoint_vector(Archive& archive, const std::string& name, std::vector<T>& values) {
  auto count = values.size();
  archive.value(name + "_count", count);
  values.resize(count);
  archive.array(name, values.data(), count);
}

// Writes the state that visit(archive) visits to path: atomically, and closed.
template <class Visit>
void write_checkpoint(const std::filesystem::path& path, Visit&& visit) {
  write_atomically(
      path,
      [&](std::ostream& out) {
        CheckpointWriter w(out);
        visit(w);
        w.finish();
      },
      true);
}

// A time loop's checkpoint in one file: restored where the loop starts if the file is there,
// written every `seconds` of wall time, removed when the loop has ended. A run that dies goes on
// from its last checkpoint when started again; one that ended leaves nothing behind. visit(archive)
// visits the loop's state as above. The wall time of the runs before is kept with it, so that a
// resumed run can report the whole run's.
class CheckpointFile {
 public:
  CheckpointFile() = default;  // none: restore, save and remove do nothing
  CheckpointFile(std::filesystem::path path, double seconds) : path_(std::move(path)), seconds_(seconds) {}

  bool enabled() const { return !path_.empty(); }
  const std::filesystem::path& path() const { return path_; }
  // The wall time of the runs that wrote the restored checkpoint (0 without one).
  double earlier_seconds() const { return earlier_seconds_; }

  // Restores through visit if the file is there; returns whether it was.
  template <class Visit>
  bool restore(Visit&& visit) {
    if (!enabled() || !std::filesystem::exists(path_)) return false;
    CheckpointReader in(path_);
    visit(in);
    in.value("run.wall_seconds", earlier_seconds_);
    return true;
  }
  // Writes through visit once `seconds` have passed since the last write; elapsed is this
  // process's wall time in the loop.
  template <class Visit>
  void save_if_due(Visit&& visit, double elapsed) {
    if (elapsed - last_save_ >= seconds_) save(visit, elapsed);
  }
  // Writes through visit now.
  template <class Visit>
  void save(Visit&& visit, double elapsed) {
    if (!enabled()) return;
    write_checkpoint(path_, [&](CheckpointWriter& w) {
      visit(w);
      w.value("run.wall_seconds", earlier_seconds_ + elapsed);
    });
    last_save_ = elapsed;
  }
  void remove() const {
    if (enabled()) std::filesystem::remove(path_);
  }

 private:
  std::filesystem::path path_;
  double seconds_ = 0;
  double earlier_seconds_ = 0, last_save_ = 0;
};

}  // namespace dfsi::io
