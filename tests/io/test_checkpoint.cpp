// Checkpoint archive and atomic write (include/sinkhole/io/checkpoint.hpp).
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <sinkhole/io/checkpoint.hpp>

namespace fs = std::filesystem;
using sinkhole::Error;
using namespace sinkhole::io;

namespace {

using Pair = std::array<double, 2>;

struct GrainRecord {  // a POD as a scene would store one
  std::uint64_t id;
  double x, y, z;
  std::int32_t tag;
  std::int32_t spare = 0;  // no padding: padding bytes are indeterminate and would differ
};

/// A fresh, empty directory removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "sinkhole-ckpt-XXXXXX").string();
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    REQUIRE(::mkdtemp(name.data()) != nullptr);
    path = name.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

ArchiveWriter sample_archive(std::mt19937_64& rng) {
  ArchiveWriter out;
  out.section("header");
  out.write(std::uint64_t{123456789});
  out.write(3.25);
  out.write(std::string("guo-run4"));
  out.section("grains");
  std::vector<double> xs{0.0, -1.5, 1e-300, 6.02e23};
  out.write(xs);
  std::vector<GrainRecord> grains{{1, 0.1, 0.2, 0.3, -1}, {2, 1.0, 2.0, 3.0, 7}};
  out.write(grains);
  out.write(std::vector<int>{});
  out.write(std::vector<bool>{true, false, true});
  out.write(std::array<float, 3>{1.f, 2.f, 3.f});
  out.section("random");
  out.write(rng);
  return out;
}

std::string message_of(const std::string& bytes) {
  try {
    ArchiveReader in(bytes, "f.bin");
    in.section("header");
    (void)in.read<std::uint64_t>();
    (void)in.read<double>();
    (void)in.read_string();
    in.section("grains");
    (void)in.read_vector<double>();
    (void)in.read_vector<GrainRecord>();
    (void)in.read_vector<int>();
    std::vector<bool> flags;
    in.read(flags);
    (void)in.read<std::array<float, 3>>();
    in.section("random");
    std::mt19937_64 rng;
    in.read(rng);
    in.expect_end();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("checkpoint_round_trips_pods_vectors_strings_and_random_state") {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 1000; ++i) (void)rng();
  std::mt19937_64 continued = rng;
  std::string bytes = sample_archive(rng).finish();

  ArchiveReader in(bytes, "mem");
  in.section("header");
  CHECK(in.read<std::uint64_t>() == 123456789u);
  CHECK(in.read<double>() == 3.25);
  CHECK(in.read_string() == "guo-run4");
  in.section("grains");
  auto xs = in.read_vector<double>();
  REQUIRE(xs.size() == 4);
  CHECK(xs[2] == 1e-300);
  CHECK(xs[3] == 6.02e23);
  auto grains = in.read_vector<GrainRecord>();
  REQUIRE(grains.size() == 2);
  CHECK(grains[1].id == 2);
  CHECK(grains[1].z == 3.0);
  CHECK(grains[0].tag == -1);
  CHECK(in.read_vector<int>().empty());
  std::vector<bool> flags;
  in.read(flags);
  CHECK(flags == std::vector<bool>{true, false, true});
  CHECK(in.read<std::array<float, 3>>()[2] == 3.f);
  in.section("random");
  std::mt19937_64 restored;
  in.read(restored);
  in.expect_end();
  // The restored engine continues the same stream.
  for (int i = 0; i < 100; ++i) CHECK(restored() == continued());
}

TEST_CASE("checkpoint_bytes_are_identical_for_identical_state") {
  std::mt19937_64 a(7), b(7);
  CHECK(sample_archive(a).finish() == sample_archive(b).finish());
}

TEST_CASE("checkpoint_header_has_magic_version_and_payload_size") {
  ArchiveWriter out;
  out.write(std::uint32_t{5});
  std::string bytes = out.finish();
  REQUIRE(bytes.size() == checkpoint_header_size + 4 + checkpoint_checksum_size);
  CHECK(bytes.substr(0, 7) == "SNKCKPT");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + 8, 4);
  CHECK(version == checkpoint_format_version);
  std::uint64_t payload;
  std::memcpy(&payload, bytes.data() + 16, 8);
  CHECK(payload == 4);
}

TEST_CASE("checkpoint_truncated_at_every_length_is_refused_with_a_message") {
  std::mt19937_64 rng(1);
  std::string bytes = sample_archive(rng).finish();
  REQUIRE(message_of(bytes).empty());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    std::string msg = message_of(bytes.substr(0, n));
    INFO("length ", n);
    REQUIRE(!msg.empty());
    CHECK(msg.find("f.bin") != std::string::npos);
    bool named = msg.find("truncated") != std::string::npos || msg.find("empty") != std::string::npos ||
                 msg.find("magic") != std::string::npos;
    CHECK(named);
  }
}

TEST_CASE("checkpoint_with_any_flipped_byte_is_refused") {
  std::mt19937_64 rng(2);
  std::string bytes = sample_archive(rng).finish();
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    INFO("byte ", i);
    CHECK(!message_of(bad).empty());
  }
  // Inside the payload the checksum is what catches it.
  std::string bad = bytes;
  bad[checkpoint_header_size + 3] ^= 1;
  CHECK(message_of(bad).find("checksum") != std::string::npos);
}

TEST_CASE("checkpoint_of_another_format_version_names_both_versions") {
  std::mt19937_64 rng(3);
  std::string bytes = sample_archive(rng).finish();
  std::uint32_t v = 99;
  std::memcpy(bytes.data() + 8, &v, 4);
  std::string msg = message_of(bytes);
  CHECK(msg.find("version 99") != std::string::npos);
  CHECK(msg.find("version " + std::to_string(checkpoint_format_version)) != std::string::npos);
}

TEST_CASE("checkpoint_rejects_foreign_files_and_extra_bytes") {
  CHECK(message_of("").find("empty") != std::string::npos);
  CHECK(message_of("hello world, this is not a checkpoint at all").find("not a sinkhole checkpoint") !=
        std::string::npos);
  std::mt19937_64 rng(4);
  std::string bytes = sample_archive(rng).finish();
  CHECK(message_of(bytes + "x").find("corrupt") != std::string::npos);
}

TEST_CASE("checkpoint_reading_a_different_layout_names_the_problem") {
  ArchiveWriter out;
  out.section("grains");
  out.write(1.0);
  std::string bytes = out.finish();
  {
    ArchiveReader in(bytes, "f.bin");
    CHECK_THROWS_WITH_AS(in.section("fluid"), doctest::Contains("expected section 'fluid' but found section 'grains'"),
                         Error);
  }
  {
    ArchiveReader in(bytes, "f.bin");
    in.section("grains");
    CHECK_THROWS_WITH_AS((void)in.read<Pair>("the grain velocity"),
                         doctest::Contains("ends early while reading the grain velocity"), Error);
  }
  {
    ArchiveReader in(bytes, "f.bin");
    in.section("grains");
    CHECK_THROWS_WITH_AS(in.expect_end(), doctest::Contains("8 payload bytes left unread"), Error);
  }
  {
    // A count larger than the bytes left is refused before any allocation.
    ArchiveWriter w;
    w.write(std::uint64_t{1} << 60);
    ArchiveReader in(w.finish(), "f.bin");
    CHECK_THROWS_WITH_AS((void)in.read_vector<double>("positions"), doctest::Contains("positions"), Error);
  }
  {
    ArchiveWriter w;
    w.write(std::string("not a random state"));
    ArchiveReader in(w.finish(), "f.bin");
    std::mt19937_64 rng;
    CHECK_THROWS_WITH_AS(in.read(rng), doctest::Contains("does not parse"), Error);
  }
}

TEST_CASE("write_atomically_replaces_the_file_and_leaves_no_temporary") {
  TempDir dir;
  fs::path file = dir.path / "checkpoint.bin";
  for (int generation = 0; generation < 3; ++generation) {
    ArchiveWriter out;
    out.write(generation);
    save_checkpoint(file, out);
    auto in = load_checkpoint(file);
    CHECK(in.read<int>() == generation);
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++entries;
  CHECK(entries == 1);
  CHECK((fs::status(file).permissions() & fs::perms::others_read) != fs::perms::none);
}

TEST_CASE("checkpoint_io_errors_name_the_path") {
  TempDir dir;
  CHECK_THROWS_WITH_AS(load_checkpoint(dir.path / "missing.bin"), doctest::Contains("missing.bin"), Error);
  CHECK_THROWS_WITH_AS(write_atomically(dir.path / "no-such-dir" / "c.bin", "x"), doctest::Contains("c.bin"), Error);
  std::ofstream(dir.path / "junk.bin") << "junk";
  CHECK_THROWS_WITH_AS(load_checkpoint(dir.path / "junk.bin"), doctest::Contains("junk.bin"), Error);
}

TEST_CASE("checkpoint_survives_a_kill_during_writing") {
  // The previous checkpoint holds a small, known state. A forked child then overwrites it with a
  // large one and is SIGKILLed as soon as its temporary file has bytes in it (mid-write or
  // mid-fsync, before the rename). The file must still load, with the previous state.
  TempDir dir;
  fs::path file = dir.path / "checkpoint.bin";
  ArchiveWriter previous;
  previous.section("state");
  previous.write(std::uint64_t{41});
  previous.write(std::vector<double>(1000, 2.5));
  save_checkpoint(file, previous);

  ArchiveWriter huge;
  huge.section("state");
  huge.write(std::uint64_t{42});
  huge.write(std::vector<double>(std::size_t{16} << 20, 3.5));  // 128 MiB
  const std::string huge_bytes = huge.finish();

  int killed_mid_write = 0, completed = 0;
  for (int attempt = 0; attempt < 10 && killed_mid_write < 2; ++attempt) {
    pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      try {
        write_atomically(file, huge_bytes);
      } catch (...) {
        ::_exit(3);
      }
      ::_exit(0);
    }
    bool saw_temporary = false;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline && !saw_temporary) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir.path, ec))
        if (e.path().filename().string().rfind("checkpoint.bin.tmp.", 0) == 0 && fs::file_size(e.path(), ec) > 0)
          saw_temporary = true;
      int status = 0;
      if (!saw_temporary && ::waitpid(child, &status, WNOHANG) == child) {
        child = -1;
        break;
      }
      if (!saw_temporary) std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    if (child > 0) {
      ::kill(child, SIGKILL);
      int status = 0;
      ::waitpid(child, &status, 0);
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ++killed_mid_write;
      else ++completed;
    } else {
      ++completed;
    }
    // Whatever happened, the file is a valid checkpoint: the old state, or the new one whole.
    auto in = load_checkpoint(file);
    in.section("state");
    auto step = in.read<std::uint64_t>();
    auto values = in.read_vector<double>();
    in.expect_end();
    if (step == 42) {  // the child got to rename before the kill: start the attempt again
      CHECK(values.size() == (std::size_t{16} << 20));
      save_checkpoint(file, previous);
      continue;
    }
    CHECK(step == 41);
    CHECK(values == std::vector<double>(1000, 2.5));
  }
  MESSAGE("kills landing before the rename: ", killed_mid_write, ", writes that completed first: ", completed);
  CHECK(killed_mid_write >= 1);
  // The killed writer left its temporary behind; it is removable and the checkpoint stays.
  CHECK(discard_stale_temporaries(file) >= 1);
  CHECK(fs::exists(file));
  auto in = load_checkpoint(file);
  in.section("state");
  CHECK(in.read<std::uint64_t>() == 41);
}
